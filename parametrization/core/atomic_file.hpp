/// \file atomic_file.hpp
/// \brief Atomic file output: write to "<path>.tmp.<pid>", flush, then rename over <path>.
///
/// A reader (or a resumed run) never sees a half-written file: either the old content or the new.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace hf {

/// Writes the file by calling write(os) on a temporary file in the same directory, then renames
/// it over `path`. Creates missing parent directories. Throws hf::Error on I/O failure (the
/// temporary is removed and `path` is left untouched).
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

/// Convenience overload for a ready string.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

}  // namespace hf

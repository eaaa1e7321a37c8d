/// \file append_file.hpp
/// \brief Append-only record files (history.csv, evaluations.jsonl: docs/conventions.md 7): each
/// record is written with one write() and fsync'd, so a crash loses at most the record under way,
/// and a resumed run drops that torn last line before it appends.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace hf {

/// Appends `text` (one or more complete lines) to `path` (created if missing) with O_APPEND, then
/// fsync. Throws hf::Error on failure.
void AppendDurably(const std::filesystem::path& path, const std::string& text);

/// Removes an incomplete last line from `path`: text after the last newline (a write cut short), or
/// a last complete line for which `valid(line)` is false. Returns the removed text ("" when the file
/// was intact or does not exist). Throws hf::Error when the file cannot be truncated.
std::string DropTornLastLine(const std::filesystem::path& path, const std::function<bool(const std::string&)>& valid);

}  // namespace hf

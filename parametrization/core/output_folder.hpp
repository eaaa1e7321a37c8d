/// \file output_folder.hpp
/// \brief Whether a run can write into an output folder, decided before anything is computed or
/// written (an unusable --out is an input error, exit 2: docs/conventions.md 8).
#pragma once

#include <filesystem>
#include <string>

namespace hf {

/// Longest output-folder path accepted [characters]: PATH_MAX (4096) less room for the longest
/// file name a run writes inside it with its temporary suffix.
constexpr std::size_t kMaxOutputPathLength = 3800;

/// "" when `dir` can be used as a run folder, else why not: a path too long (over
/// kMaxOutputPathLength, or a component over NAME_MAX = 255), an existing non-folder (regular file,
/// device such as /dev/null), a component of the path that is a file, or a folder in which nothing
/// can be created (read-only file system, no permission, /proc). Writability is probed by creating
/// and at once removing a hidden entry `.hydroflex-probe-<pid>` in `dir` or in its deepest existing
/// ancestor, so nothing is left behind and `dir` is not created.
std::string OutputFolderProblem(const std::filesystem::path& dir);

}  // namespace hf

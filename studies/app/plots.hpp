/// \file plots.hpp
/// \brief PNG plots of a run, made from its CSV files by the matplotlib scripts in scripts/plots/
/// with Debian's /usr/bin/python3 (python3-matplotlib), or the interpreter named by the environment
/// variable HF_PYTHON. A missing interpreter or package is a warning on the report, never a failed
/// run: the CSV files hold the same tables.
///
/// The script runs without a shell (posix_spawn with an argument vector, parametrization/core/
/// process.hpp): a case name or a path with quotes or shell metacharacters reaches the script as
/// one verbatim argument. Its output and error go to `plots.log` in the run folder.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace hf {

/// Name of the log file of the plot scripts in the run folder.
inline constexpr const char* kPlotLog = "plots.log";

/// The Python interpreter of the plot scripts: $HF_PYTHON when set and not empty, else /usr/bin/python3.
std::string PlotPython();

/// Runs scripts/plots/<script> with the arguments `args` (one element per argument, unquoted),
/// appending its standard output and error to <out_dir>/plots.log. On failure prints a warning
/// naming `what`, how the script ended (exit code, signal, interpreter not found) and the log to
/// `out`, and returns false.
bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, const std::filesystem::path& out_dir,
                   const std::string& what, std::ostream& out);

}  // namespace hf

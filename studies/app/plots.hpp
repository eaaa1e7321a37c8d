/// \file plots.hpp
/// \brief PNG plots of a run, made from its CSV files by the matplotlib scripts in scripts/plots/
/// with Debian's /usr/bin/python3 (python3-matplotlib). A missing interpreter or package is a
/// warning on the report, never a failed run: the CSV files hold the same tables.
#pragma once

#include <ostream>
#include <string>

namespace hf {

/// Runs scripts/plots/<script> with `args` (already quoted); on failure prints a warning naming
/// `what` to `out` and returns false.
bool RunPlotScript(const std::string& script, const std::string& args, const std::string& what, std::ostream& out);

}  // namespace hf

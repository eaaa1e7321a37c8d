#include "studies/app/plots.hpp"

#include <cstdlib>
#include <fstream>

#include "hf/config.hpp"
#include "parametrization/core/process.hpp"

namespace hf {

std::string PlotPython() {
  const char* env = std::getenv("HF_PYTHON");
  return env && *env ? std::string(env) : std::string("/usr/bin/python3");
}

bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, const std::filesystem::path& out_dir,
                   const std::string& what, std::ostream& out) {
  const std::string python = PlotPython();
  std::vector<std::string> argv = {python, std::string(HF_SOURCE_DIR) + "/scripts/plots/" + script};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::filesystem::path log = out_dir / kPlotLog;
  {
    std::ofstream head(log, std::ios::app);
    head << "$";
    for (const std::string& a : argv) head << " [" << a << "]";
    head << "\n";
  }
  const ProcessResult r = RunProcess(argv, log);
  if (r.ok()) return true;
  out << "  warning     : " << what << " could not be made: " << python << " " << script << " " << r.Describe();
  if (r.kind == ProcessResult::Kind::kNotStarted)
    out << " (needs " << python << " with python3-matplotlib; set HF_PYTHON to use another interpreter)";
  out << "; see " << log.string() << "\n";
  return false;
}

}  // namespace hf

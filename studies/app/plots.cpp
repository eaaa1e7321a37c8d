#include "studies/app/plots.hpp"

#include <cstdlib>

#include "hf/config.hpp"

namespace hf {

bool RunPlotScript(const std::string& script, const std::string& args, const std::string& what, std::ostream& out) {
  const std::string path = std::string(HF_SOURCE_DIR) + "/scripts/plots/" + script;
  const std::string cmd = "/usr/bin/python3 '" + path + "' " + args + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0) return true;
  out << "  warning     : " << what << " could not be made (needs /usr/bin/python3 with python3-matplotlib)\n";
  return false;
}

}  // namespace hf

#include "optimizer/core/optimize.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "optimizer/core/ipopt_driver.hpp"
#include "optimizer/core/nlopt_driver.hpp"
#include "parametrization/core/error.hpp"

namespace hf {

namespace {
std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

std::vector<std::string> DriverNames() {
  return {"nlopt:LD_SLSQP", "nlopt:LD_MMA", "nlopt:LD_CCSAQ", "nlopt:LN_COBYLA", "nlopt:LN_BOBYQA", "ipopt"};
}

std::unique_ptr<Driver> MakeDriver(const std::string& name) {
  const std::string key = Lower(name);
  using A = NloptDriver::Algorithm;
  if (key == "nlopt:ld_slsqp") return std::make_unique<NloptDriver>(A::kSlsqp);
  if (key == "nlopt:ld_mma") return std::make_unique<NloptDriver>(A::kMma);
  if (key == "nlopt:ld_ccsaq") return std::make_unique<NloptDriver>(A::kCcsaq);
  if (key == "nlopt:ln_cobyla") return std::make_unique<NloptDriver>(A::kCobyla);
  if (key == "nlopt:ln_bobyqa") return std::make_unique<NloptDriver>(A::kBobyqa);
  if (key == "ipopt") return std::make_unique<IpoptDriver>();
  std::ostringstream os;
  os << "unknown optimisation driver '" << name << "'; valid names:";
  const std::vector<std::string> names = DriverNames();
  for (size_t i = 0; i < names.size(); ++i) os << (i ? ", " : " ") << names[i];
  throw InputError("optimizer.driver", os.str());
}

DriverResult Optimize(Problem& problem, const std::string& driver, const DriverOptions& options) {
  return MakeDriver(driver)->Minimize(problem, options);
}

}  // namespace hf

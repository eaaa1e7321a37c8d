#include "parametrization/core/format.hpp"

#include <iomanip>
#include <sstream>

namespace hf {

std::string Fmt(double v, int digits) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

std::string Signed(double v, int digits) { return (v >= 0 ? "+" : "") + Fmt(v, digits); }

}  // namespace hf

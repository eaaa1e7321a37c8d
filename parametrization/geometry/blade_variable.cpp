#include "parametrization/geometry/blade_variable.hpp"

#include <cmath>

#include "parametrization/core/error.hpp"

namespace hf {

BladeQuantity ParseBladeQuantity(const std::string& n, const std::string& key) {
  return ParseName<BladeQuantity>(n, key, "blade quantity");
}

std::string ToString(BladeQuantity q) { return ToName(q); }

RadialDistribution& Distribution(PropellerParams& p, BladeQuantity q) {
  switch (q) {
    case BladeQuantity::kChord: return p.chord;
    case BladeQuantity::kPitch: return p.pitch;
    case BladeQuantity::kSkew: return p.skew_deg;
    case BladeQuantity::kRake: return p.rake;
    case BladeQuantity::kCamber: return p.camber;
    case BladeQuantity::kThickness: return p.thickness;
  }
  return p.pitch;
}

const RadialDistribution& Distribution(const PropellerParams& p, BladeQuantity q) {
  return Distribution(const_cast<PropellerParams&>(p), q);
}

void CheckVariableBounds(const std::string& name, double lower, double upper, bool scale, const std::string& key) {
  const double start = scale ? 1.0 : 0.0;
  HF_INPUT_CHECK(std::isfinite(lower) && std::isfinite(upper), key + ".lower", "bounds of '" << name << "' must be finite numbers");
  HF_INPUT_CHECK(lower <= upper, key + ".lower", "bounds of '" << name << "': lower = " << lower << " is above upper = " << upper);
  HF_INPUT_CHECK(lower <= start && start <= upper, key + ".lower",
                 "bounds of '" << name << "' [" << lower << ", " << upper << "] must contain the baseline value " << start << " ("
                               << (scale ? "scale factors start at 1" : "offsets start at 0") << ")");
}

void CheckBladeVariable(const BladeVariable& v, const PropellerParams& p, const std::string& key) {
  CheckVariableBounds(v.name, v.lower, v.upper, v.mode == BladeVariable::Mode::kScale, key);
  const int n = static_cast<int>(Distribution(p, v.quantity).values().size());
  HF_INPUT_CHECK(v.index >= -1 && v.index < n, key + ".index",
                 "control index " << v.index << " of '" << v.name << "' is outside [-1, " << n - 1 << "] (the " << n
                                  << " stations of " << ToString(v.quantity) << "; -1 = all)");
}

void ApplyBladeVariable(const BladeVariable& v, double x, PropellerParams* p) {
  RadialDistribution& d = Distribution(*p, v.quantity);
  std::vector<double> vals = d.values();
  const std::vector<double>& r = d.abscissae();
  for (int k = 0; k < static_cast<int>(vals.size()); ++k) {
    if (v.index != -1 && v.index != k) continue;
    switch (v.mode) {
      case BladeVariable::Mode::kOffset: vals[k] += x; break;
      case BladeVariable::Mode::kScale: vals[k] *= x; break;
      case BladeVariable::Mode::kLinear: vals[k] += x * (r[k] - r.front()) / (r.back() - r.front()); break;
    }
  }
  d.set_values(std::move(vals));
}

}  // namespace hf

// Loader: the checks of optimize.* and its design variables (loader.hpp).
#include <cmath>
#include <sstream>

#include "parametrization/geometry/blade_variable.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {

/// The checks of optimize.* that tie keys together (the schema has checked each value), and the
/// design variables.
void Loader::CheckOptimize(RunConfig& cfg) const {
  OptimizeConfig& o = cfg.optimize;
  const FrequencyWindowSetup& w = o.problem.windows;
  const double rpm = cfg.flow.rpm;
  const double lo = w.rpm_min > 0 ? w.rpm_min : rpm, hi = w.rpm_max > 0 ? w.rpm_max : rpm;
  if (o.problem.frequencies && !(lo <= rpm && rpm <= hi)) {
    std::ostringstream os;
    os << "the operating range [" << lo << ", " << hi << "] rev/min must contain flow.rpm = " << rpm;
    throw FailKey(Has("optimize.frequencies.rpm_min") ? "optimize.frequencies.rpm_min" : "optimize.frequencies.rpm_max", os.str());
  }
  o.problem.design.variables = BuildVariables(cfg);
  const bool needs_force = o.problem.objective == DesignFunctional::kForceHarmonic || o.problem.force_max_ratio > 0;
  if (cfg.analysis == "optimize") {
    if (o.problem.design.variables.empty()) throw Missing("optimize.variables");
    if (needs_force && !o.problem.design.force.enabled)
      throw FailKey("optimize.force_harmonic.enabled",
                    "the force-harmonic functional needs optimize.force_harmonic.enabled: true (and flow.wake_file)");
  }
}

/// optimize.variables, each checked against the blade (CheckVariableAgainstBlade). Phase 1 has
/// checked every field's form (CheckVariableField).
std::vector<PropellerVariable> Loader::BuildVariables(const RunConfig& cfg) const {
  std::vector<PropellerVariable> out;
  if (!Has("optimize.variables")) return out;
  const YAML::Node& list = values_.at("optimize.variables");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string at = "optimize.variables[" + std::to_string(i) + "]";
    const std::string name = item["name"].Scalar();
    const double lower = *ParseDoubleText(item["lower"].Scalar()), upper = *ParseDoubleText(item["upper"].Scalar());
    PropellerVariable v;
    if (item["quantity"].Scalar() == "youngs_modulus") {
      if (item["mode"] && *FromName<BladeVariable::Mode>(item["mode"].Scalar()) != BladeVariable::Mode::kScale)
        throw Fail(item["mode"], at + ".mode", "youngs_modulus is a scale factor on E: use mode: scale");
      v = YoungsModulusVariable(name, lower, upper);
    } else {
      const int index = item["index"] ? static_cast<int>(*ParseIntText(item["index"].Scalar())) : -1;
      const BladeVariable::Mode mode =
          item["mode"] ? *FromName<BladeVariable::Mode>(item["mode"].Scalar()) : BladeVariable::Mode::kOffset;
      v = BladeDesignVariable(name, *FromName<BladeQuantity>(item["quantity"].Scalar()), index, mode, lower, upper);
    }
    CheckVariableAgainstBlade(v, item, at, cfg);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace hf::config_detail

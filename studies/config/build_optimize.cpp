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
  o.variables = BuildVariables(cfg);
  const bool needs_force = o.problem.objective == DesignFunctional::kForceHarmonic || o.problem.force_max_ratio > 0;
  if (cfg.analysis == "optimize") {
    if (o.variables.empty()) throw Missing("optimize.variables");
    if (needs_force && !o.problem.design.force.enabled)
      throw FailKey("optimize.force_harmonic.enabled",
                    "the force-harmonic functional needs optimize.force_harmonic.enabled: true (and flow.wake_file)");
  }
}

/// optimize.variables, each checked against the blade (CheckVariableAgainstBlade).
std::vector<OptimizeVariableConfig> Loader::BuildVariables(const RunConfig& cfg) const {
  std::vector<OptimizeVariableConfig> out;
  if (!Has("optimize.variables")) return out;
  const YAML::Node& list = values_.at("optimize.variables");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    OptimizeVariableConfig v;
    v.name = item["name"].Scalar();
    v.quantity = item["quantity"].Scalar();
    v.index = item["index"] ? static_cast<int>(*ParseIntText(item["index"].Scalar())) : -1;
    v.mode = item["mode"] ? item["mode"].Scalar()
                          : ToName(v.quantity == "youngs_modulus" ? BladeVariable::Mode::kScale : BladeVariable::Mode::kOffset);
    v.lower = *ParseDoubleText(item["lower"].Scalar());
    v.upper = *ParseDoubleText(item["upper"].Scalar());
    CheckVariableAgainstBlade(v, item, "optimize.variables[" + std::to_string(i) + "]", cfg);
    out.push_back(v);
  }
  return out;
}

}  // namespace hf::config_detail

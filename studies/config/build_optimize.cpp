// Loader: optimize.* (loader.hpp).
#include <cmath>
#include <sstream>

#include "parametrization/geometry/blade_variable.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {

/// The optimize.* keys (analysis: optimize), after the schema checks.
OptimizeConfig Loader::BuildOptimize(const RunConfig& cfg) const {
  OptimizeConfig o;
  o.driver = Str("optimize.driver");
  o.compare_driver = Str("optimize.compare_driver") == "none" ? "" : Str("optimize.compare_driver");
  o.objective = Str("optimize.objective");
  o.stress = Str("optimize.stress");
  o.ks_rho = Double("optimize.ks_rho");
  o.max_evaluations = Int("optimize.max_evaluations");
  o.ftol_rel = Double("optimize.ftol_rel");
  o.xtol_rel = Double("optimize.xtol_rel");
  o.ipopt_tol = Double("optimize.ipopt_tol");
  o.constraint_tolerance = Double("optimize.constraint_tolerance");
  o.gradient_scheme = Str("optimize.gradient.scheme");
  o.gradient_step = Double("optimize.gradient.step");
  o.analytic_frequencies = Bool("optimize.gradient.analytic_frequencies");
  o.threads = Int("optimize.gradient.threads");
  o.kt_mode = Str("optimize.kt.mode");
  o.kt_tolerance = Double("optimize.kt.tolerance");
  o.kt_target = Double("optimize.kt.target");
  o.ks_max_ratio = Double("optimize.ks_stress.max_ratio");
  o.mass_max_ratio = Double("optimize.mass.max_ratio");
  o.force_enabled = Bool("optimize.force_harmonic.enabled");
  o.force_order = Int("optimize.force_harmonic.order");
  o.force_component = Str("optimize.force_harmonic.component");
  o.force_bearing = Bool("optimize.force_harmonic.bearing");
  o.force_max_ratio = Double("optimize.force_harmonic.max_ratio");
  o.frequencies = Bool("optimize.frequencies.enabled");
  o.margin = Double("optimize.frequencies.margin");
  o.rpm_min = Double("optimize.frequencies.rpm_min");
  o.rpm_max = Double("optimize.frequencies.rpm_max");
  o.modes = IntList("optimize.frequencies.modes");
  o.shaft_orders = IntList("optimize.frequencies.shaft_orders");
  o.blade_orders = IntList("optimize.frequencies.blade_orders");
  const double rpm = cfg.flow.rpm;
  const double lo = o.rpm_min > 0 ? o.rpm_min : rpm, hi = o.rpm_max > 0 ? o.rpm_max : rpm;
  if (o.frequencies && !(lo <= rpm && rpm <= hi)) {
    std::ostringstream os;
    os << "the operating range [" << lo << ", " << hi << "] rev/min must contain flow.rpm = " << rpm;
    throw FailKey(Has("optimize.frequencies.rpm_min") ? "optimize.frequencies.rpm_min" : "optimize.frequencies.rpm_max", os.str());
  }
  o.variables = BuildVariables(cfg);
  const bool needs_force = o.objective == "force_harmonic" || o.force_max_ratio > 0;
  if (cfg.analysis == "optimize") {
    if (o.variables.empty()) throw Missing("optimize.variables");
    if (needs_force && !o.force_enabled)
      throw FailKey("optimize.force_harmonic.enabled",
                    "the force-harmonic functional needs optimize.force_harmonic.enabled: true (and flow.wake_file)");
  }
  return o;
}

/// A list of whole numbers (optimize.frequencies.modes and the orders).
std::vector<int> Loader::IntList(const std::string& key) const {
  std::vector<int> out;
  const std::vector<double> v = DoubleList(key);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != std::round(v[i])) {
      if (Has(key)) throw FailValue(key, static_cast<int>(i), "expected a whole number, got " + FormatNumber(v[i]));
    }
    out.push_back(static_cast<int>(std::lround(v[i])));
  }
  return out;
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

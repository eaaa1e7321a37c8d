#include "studies/app/optimize_setup.hpp"

#include "parametrization/geometry/blade_variable.hpp"
#include "studies/app/solver_options.hpp"
#include "studies/config/enum_names.hpp"

namespace hf {

PropellerProblemSetup MakeProblemSetup(const RunConfig& c) {
  const OptimizeConfig& o = c.optimize;
  PropellerProblemSetup s;
  PropellerDesignSetup& d = s.design;
  d.baseline = *c.propeller;
  d.mesh = c.mesh;
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    // The loader has checked the names, modes and bounds against the blade.
    const OptimizeVariableConfig& v = o.variables[i];
    if (v.quantity == "youngs_modulus") {
      d.variables.push_back(YoungsModulusVariable(v.name, v.lower, v.upper));
    } else {
      const BladeVariable::Mode mode = *FromName<BladeVariable::Mode>(v.mode);
      d.variables.push_back(BladeDesignVariable(
          v.name, ParseBladeQuantity(v.quantity, "optimize.variables[" + std::to_string(i) + "].quantity"), v.index, mode, v.lower, v.upper));
    }
  }
  d.youngs_modulus = c.material.youngs_modulus;
  d.poisson_ratio = c.material.poisson_ratio;
  d.density = c.material.density;
  d.rpm = c.flow.rpm;
  d.advance_ratio = c.flow.advance_ratio;
  d.bem = SteadyBemOptions(c);
  d.spin_softening = c.fem.spin_softening;
  d.stress_stiffening = c.fem.stress_stiffening;
  d.modes = c.fem.modes;
  d.stress = o.stress == "max_principal" ? StressMeasure::kMaxPrincipal : StressMeasure::kVonMises;
  d.ks_rho = o.ks_rho;
  d.force.enabled = o.force_enabled;
  d.force.bearing = o.force_bearing;
  d.force.component = FromName(kForceComponentNames, o.force_component).value_or(0);
  d.force.order = o.force_order;
  d.force.unsteady = UnsteadyBemOptions(c);
  d.force.wake = c.flow.wake;
  s.objective = ParseDesignFunctional(o.objective, "optimize.objective");
  using TM = ThrustConstraint::Mode;
  s.kt.mode = o.kt_mode == "band" ? TM::kBand : o.kt_mode == "minimum" ? TM::kMinimum : o.kt_mode == "equal" ? TM::kEqual : TM::kOff;
  s.kt.tolerance = o.kt_tolerance;
  s.kt.target = o.kt_target;
  s.ks_max_ratio = o.ks_max_ratio;
  s.mass_max_ratio = o.mass_max_ratio;
  s.force_max_ratio = o.force_max_ratio;
  s.frequencies = o.frequencies;
  s.windows.shaft_orders = o.shaft_orders;
  s.windows.blade_orders = o.blade_orders;
  s.windows.margin = o.margin;
  s.windows.rpm = c.flow.rpm;
  s.windows.rpm_min = o.rpm_min > 0 ? o.rpm_min : c.flow.rpm;
  s.windows.rpm_max = o.rpm_max > 0 ? o.rpm_max : c.flow.rpm;
  s.windows.tracked_modes = o.modes;
  s.windows.blades = c.propeller->blades;
  s.gradient.central = o.gradient_scheme == "central";
  s.gradient.step = o.gradient_step;
  s.gradient.analytic_frequencies = o.analytic_frequencies;
  s.gradient.threads = o.threads;
  s.constraint_guard = o.constraint_tolerance;
  return s;
}

DriverOptions MakeDriverOptions(const OptimizeConfig& o, const std::atomic<bool>* interrupt) {
  DriverOptions dopt;
  dopt.ftol_rel = o.ftol_rel;
  dopt.xtol_rel = o.xtol_rel;
  dopt.max_evaluations = o.max_evaluations;
  dopt.max_iterations = o.max_evaluations;
  dopt.ipopt_tol = o.ipopt_tol;
  dopt.constraint_tolerance = o.constraint_tolerance;
  dopt.interrupt = interrupt;
  return dopt;
}

const CaseKeys& ProblemCaseKeys() {
  static const CaseKeys k{"optimize",
                          {{"design.variables", "optimize.variables"},
                           {"design.rpm", "flow.rpm"},
                           {"design.modes", "fem.modes"},
                           {"design.ks_rho", "optimize.ks_rho"},
                           {"design.stress_reference", "optimize", false},  // the start's, not a key
                           {"design.force", "optimize.force_harmonic"},
                           // Not checked by the constructor (EvaluateDesign reports them as a status):
                           {"design", "optimize", false},
                           {"objective", "optimize.objective"},
                           {"ks_max_ratio", "optimize.ks_stress.max_ratio"},
                           {"mass_max_ratio", "optimize.mass.max_ratio"},
                           {"force_max_ratio", "optimize.force_harmonic.max_ratio"},
                           {"frequencies", "optimize.frequencies.enabled"},
                           {"constraint_guard", "optimize.constraint_tolerance"},
                           {"gradient.central", "optimize.gradient.scheme"},
                           {"gradient", "optimize.gradient"},
                           {"windows.tracked_modes", "optimize.frequencies.modes"},
                           {"windows", "optimize.frequencies"}}};
  return k;
}

CaseKeys DriverCaseKeys(const OptimizeConfig& o, const std::string& driver) {
  const bool compare = driver != o.driver && driver == o.compare_driver;
  return {"optimize",
          {{"optimizer.driver", compare ? "optimize.compare_driver" : "optimize.driver", false},
           {"optimizer", "optimize", false},
           {"design_variables", "optimize.variables", false},
           {"constraints", "optimize", false}}};
}

}  // namespace hf

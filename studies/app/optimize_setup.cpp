#include "studies/app/optimize_setup.hpp"

#include "parametrization/geometry/blade_variable.hpp"

namespace hf {

PropellerProblemSetup MakeProblemSetup(const RunConfig& c) {
  PropellerProblemSetup s = c.optimize.problem;  // optimize.*: functionals, constraints, windows, gradient
  PropellerDesignSetup& d = s.design;
  d.baseline = *c.propeller;
  d.mesh = c.mesh;
  for (std::size_t i = 0; i < c.optimize.variables.size(); ++i) {
    // The loader has checked the names, modes and bounds against the blade.
    const OptimizeVariableConfig& v = c.optimize.variables[i];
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
  d.bem = c.evaluation.bem;
  d.spin_softening = c.evaluation.spin_softening;
  d.stress_stiffening = c.evaluation.stress_stiffening;
  d.modes = c.evaluation.modal.num_modes;
  d.force.unsteady = c.evaluation.unsteady;
  d.force.wake = c.flow.wake;
  s.windows.rpm = c.flow.rpm;
  if (s.windows.rpm_min <= 0) s.windows.rpm_min = c.flow.rpm;  // 0 = the design rpm
  if (s.windows.rpm_max <= 0) s.windows.rpm_max = c.flow.rpm;
  s.windows.blades = c.propeller->blades;
  s.constraint_guard = c.optimize.driver_options.constraint_tolerance;
  return s;
}

DriverOptions MakeDriverOptions(const OptimizeConfig& o, const std::atomic<bool>* interrupt) {
  DriverOptions dopt = o.driver_options;
  dopt.max_iterations = o.driver_options.max_evaluations;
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

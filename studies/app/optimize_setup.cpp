#include "studies/app/optimize_setup.hpp"


namespace hf {

PropellerProblemSetup MakeProblemSetup(const RunConfig& c) {
  // optimize.*: design variables, functionals, constraints, windows, gradient (checked by the loader).
  PropellerProblemSetup s = c.optimize.problem;
  PropellerDesignSetup& d = s.design;
  d.baseline = *c.propeller;
  d.mesh = c.mesh;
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

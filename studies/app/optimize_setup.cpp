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

}  // namespace hf

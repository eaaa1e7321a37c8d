#include "studies/app/solver_options.hpp"

namespace hf {

SteadyOptions SteadyBemOptions(const RunConfig& c) {
  SteadyOptions o;
  o.kutta = c.bem.kutta == KuttaKind::kMorino ? KuttaCondition::kMorino : KuttaCondition::kPressure;
  o.kutta_tolerance = c.bem.kutta_tolerance;
  o.kutta_max_iterations = c.bem.kutta_max_iterations;
  o.friction_coefficient = c.bem.friction_coefficient;
  o.rho = c.flow.density;
  return o;
}

UnsteadyOptions UnsteadyBemOptions(const RunConfig& c) {
  UnsteadyOptions o;
  o.step_deg = c.unsteady.step_deg;
  o.min_revolutions = c.unsteady.min_revolutions;
  o.max_revolutions = c.unsteady.max_revolutions;
  o.periodic_tolerance = c.unsteady.periodic_tolerance;
  o.bem = SteadyBemOptions(c);
  return o;
}

LiftingHydroOptions HydroOptions(const RunConfig& c) {
  LiftingHydroOptions o;
  o.wake = c.coupling.elastic_wake == "morino_kutta" ? ElasticWake::kMorinoKutta : ElasticWake::kFrozen;
  o.damping = c.coupling.damping;
  o.velocity = c.coupling.damping_velocity == "inflow" ? DampingVelocity::kInflow : DampingVelocity::kTotal;
  return o;
}

}  // namespace hf

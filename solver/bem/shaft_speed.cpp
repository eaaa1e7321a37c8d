#include "solver/bem/shaft_speed.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

namespace {
/// (n / n_s)^2, the force ratio at a fixed advance ratio.
double ForceRatio(double rps) { return (rps / kSolverRps) * (rps / kSolverRps); }
}  // namespace

std::vector<Vec3> SteadyPanelForces(const SteadyFlow& flow, double rps) {
  HF_VERIFY(flow.panel_force_pressure.size() == flow.panel_force_friction.size(),
            "SteadyPanelForces: " << flow.panel_force_pressure.size() << " pressure and "
                                  << flow.panel_force_friction.size() << " friction forces");
  const double scale = ForceRatio(rps);
  std::vector<Vec3> f(flow.panel_force_pressure.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = scale * (flow.panel_force_pressure[i] + flow.panel_force_friction[i]);
  return f;
}

SteadyFlow SteadyFlowAtShaftSpeed(const SteadyFlow& flow, double rps) {
  SteadyFlow out = flow;
  for (Vec3& q : out.velocity) q *= rps / kSolverRps;
  return out;
}

Eigen::VectorXd CirculationOverND2(const SteadyFlow& flow, double diameter) {
  Eigen::VectorXd g(flow.delta_phi.size());
  for (Eigen::Index m = 0; m < g.size(); ++m) g[m] = flow.delta_phi[m] / (kSolverRps * diameter * diameter);
  return g;
}

std::vector<Vec3> UnsteadyPanelForces(const UnsteadyResult& result, int step, double rps) {
  HF_VERIFY(step >= 0 && step < static_cast<int>(result.panel_force.size()),
            "UnsteadyPanelForces: step " << step << " of " << result.panel_force.size()
                                         << " kept (solve with keep_fields)");
  const double scale = ForceRatio(rps);
  std::vector<Vec3> f = result.panel_force[static_cast<std::size_t>(step)];
  for (Vec3& v : f) v *= scale;
  return f;
}

}  // namespace hf

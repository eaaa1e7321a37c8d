/// \file shaft_speed.hpp
/// \brief The steady and unsteady propeller solvers in the caller's units.
///
/// SteadyPropellerSolver and UnsteadyPropellerSolver solve at one internal shaft speed, kSolverRps,
/// at the advance ratio J they are given: their coefficients (K_T, K_Q, C_p, K_F, G) do not depend on
/// it. At a fixed J the flow is similar at any shaft speed n (inviscid flow; the friction coefficient
/// C_f is held fixed, i.e. the Reynolds number is not rescaled): velocities and the potential scale
/// with n, pressures and forces with n^2 (docs/theory.md 0, "Units"). These functions give the dimensional
/// quantities at the caller's n; no code outside solver/bem needs the internal speed.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "solver/bem/steady_solver.hpp"
#include "solver/bem/unsteady_solver.hpp"

namespace hf {

/// The shaft speed at which the propeller solvers return dimensional fields [rev/s].
inline constexpr double kSolverRps = 10.0;

/// Per unknown, the key blade's panel force (pressure + friction) at shaft speed `rps` [N]:
/// (n / n_s)^2 (F_p + F_f).
std::vector<Vec3> SteadyPanelForces(const SteadyFlow& flow, double rps);

/// The steady solution with its surface velocities at shaft speed `rps` [m/s] (q n / n_s); the
/// other fields are left as solved.
SteadyFlow SteadyFlowAtShaftSpeed(const SteadyFlow& flow, double rps);

/// Per wake strip, the potential jump over n D^2: Delta phi / (n D^2) [-] (independent of n).
Eigen::VectorXd CirculationOverND2(const SteadyFlow& flow, double diameter);

/// The key blade's panel forces of step s of a result kept with `keep_fields`, at shaft speed
/// `rps` [N, blade frame].
std::vector<Vec3> UnsteadyPanelForces(const UnsteadyResult& result, int step, double rps);

}  // namespace hf

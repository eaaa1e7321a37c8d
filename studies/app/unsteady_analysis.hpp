/// \file unsteady_analysis.hpp
/// \brief `analysis: unsteady` of `hydroflex run`: the rigid propeller in the effective
/// wake flow.wake_file (uniform when absent) at flow.advance_ratio, by the unsteady key-blade BEM
/// (solver/bem/unsteady_solver.hpp) with unsteady.step_deg blade-angle steps, run until the key
/// blade's K_T repeats to unsteady.periodic_tolerance. Writes
/// - summary.json: "points" [{J, KT, KQ, eta (revolution means, all blades, friction-corrected)}],
///   "unsteady" {step_deg, steps_per_revolution, revolutions, periodic_change, status},
///   "harmonics" {"blade": {K_Fx: [amplitude k = 0..K], ...}, "total": {...}} (k = 0 is the mean);
/// - unsteady_forces.csv: per blade angle the key blade's and the propeller's six coefficients
///   (ship-fixed frame), K_T and K_Q, and the TE pressure residual; harmonics.csv;
/// - unsteady_forces.png (scripts/plots/unsteady_forces.py): K_T and K_Q vs angle, harmonic bars;
/// - panels_NNN.vtu (C_p and phi on the key blade, every unsteady.vtu_every steps) and panels.pvd.
#pragma once

#include "parametrization/core/status.hpp"
#include "studies/app/commands.hpp"

namespace hf {

Status UnsteadyAnalysis(AnalysisContext& ctx);

}  // namespace hf

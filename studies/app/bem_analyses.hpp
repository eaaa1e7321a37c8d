/// \file bem_analyses.hpp
/// \brief The hydrodynamic analyses of `hydroflex run`: open_water.
///
/// open_water: the steady key-blade Morino BEM (solver/bem/steady_solver.hpp) of the case's propeller
/// panel mesh (wake re-panelled when bem.repanel_wake) at every flow.advance_ratios J, with one
/// influence assembly and one LU for the whole sweep. Writes
/// - summary.json "points": [{J, KT, KQ, eta (friction-corrected with bem.friction_coefficient),
///   KT_inviscid, KQ_inviscid, eta_inviscid, kutta_iterations, kutta_residual, status, message}];
///   a value that could not be computed is null, never NaN. A point whose pressure Kutta iteration
///   did not converge keeps its last iterate, flagged status "not_converged", and the run's status
///   is not_converged (exit code 3);
/// - open_water.csv: J, KT, 10KQ, eta, KT_inviscid, 10KQ_inviscid, eta_inviscid, kutta_iterations,
///   status (empty cells for values not computed);
/// - circulation.csv: per J and wake strip, r/R at the strip's mid-span, Delta phi at the TE
///   (back minus face) in m^2/s at the shaft speed flow.rpm (10 rev/s when flow.rpm is 0),
///   Delta phi/(n D^2) and G = Delta phi/(2 pi R V_A) (= Gamma/(pi D V_A)), both independent of n;
/// - cp_chordwise.csv: per J and output.cp_radii radius, at the strip nearest that radius: x/c of the
///   panel centroids and C_p on back and face, on n^2 D^2 (the solver's) and on the local section
///   inflow V_A^2 + (omega r)^2;
/// - panels.vtu with cell fields cp, phi and delta_phi at the J nearest 0.833 (the DTMB 4119 design
///   point): cp/phi of a body panel are those of the key-blade panel it folds onto, delta_phi of a
///   wake or blade panel is its strip's TE jump (0 on caps and hub; wake cp = 0);
/// - open_water.png (scripts/plots/open_water.py; K_T, 10 K_Q, eta vs J, inviscid dashed, the
///   output.reference_csv curve overlaid when given). A failed plot is only a warning.
#pragma once

#include "parametrization/core/status.hpp"
#include "studies/app/commands.hpp"

namespace hf {

Status OpenWaterAnalysis(AnalysisContext& ctx);

}  // namespace hf

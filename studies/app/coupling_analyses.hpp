/// \file coupling_analyses.hpp
/// \brief The coupled analyses of `hydroflex run`: hydroelastic (steady).
///
/// hydroelastic: solver/coupling/propeller_evaluation.hpp (EvaluatePropeller) at flow.advance_ratio and flow.rpm:
/// rigid-blade BEM, lumped added mass and damping, static response to the BEM pressure and friction
/// (moved to the corner nodes) plus the centrifugal load, the deformed-blade iteration
/// (coupling.deformed_iteration, until |Delta K_T| < coupling.kt_tolerance), and dry, wet (lumped)
/// and consistent wet modes at the final prestressed state. Writes
/// - summary.json: operating point; K_T, K_Q rigid and deformed and their change; P/D at 0.7R
///   rigid and deformed; iterations; modes (dry, wet with wet/dry ratios and the lumping error);
///   added mass and damping totals; max von Mises and principal stress and max displacement with
///   their locations; the trailing-edge tip displacement; timings;
/// - modes.csv, iterations.csv;
/// - solid.vtu (displacement, von_mises, principal_max/min, dry and wet mode shapes) and panels.vtu
///   (the deformed blade with cp, and the added-mass diagonal is in solid.vtu as added_mass).
#pragma once

#include "parametrization/core/status.hpp"
#include "studies/app/commands.hpp"

namespace hf {

Status HydroelasticAnalysis(AnalysisContext& ctx);

}  // namespace hf

/// \file optimize_analysis.hpp
/// \brief `analysis: optimize`: the YAML-defined design optimisation of a propeller blade.
///
/// The case's optimize.* keys define the design variables, the objective, the constraints and the
/// driver (optimizer/propeller/propeller_problem.hpp). A run leaves, besides config.resolved.yaml and
/// summary.json (docs/conventions.md 7.7):
///   history.csv         one row per evaluation as it happens (x, f, max violation, gradient norm,
///                       K_T, mass, KS, tracked frequencies, wall time);
///   evaluations.jsonl   the same, lossless (gradients included): what `--resume` replays;
///   best_design.yaml    the best feasible design as a runnable case (analysis: hydroelastic);
///   campbell.csv, distributions.csv, stress_start.csv, stress_final.csv, solid_start.vtu,
///   solid_final.vtu and the PNG plots convergence, campbell_before_after, distributions,
///   stress_before_after (scripts/plots/optimization.py).
/// Ctrl-C stops after the evaluation under way, with everything written so far kept and the best
/// design written; `hydroflex run CASE --resume` continues the run (same output folder).
#pragma once

#include "parametrization/core/status.hpp"
#include "studies/app/commands.hpp"

namespace hf {

Status OptimizeAnalysis(AnalysisContext& ctx);

}  // namespace hf

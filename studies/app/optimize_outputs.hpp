/// \file optimize_outputs.hpp
/// \brief The files an optimisation run leaves for its plots and for the next run
/// (optimize_analysis.hpp): campbell.csv, distributions.csv, stress_start.csv, stress_final.csv,
/// solid_start.vtu, solid_final.vtu, best_design.yaml, and the PNG plots of
/// scripts/plots/optimization.py drawn from them.
#pragma once

#include <nlohmann/json.hpp>

#include "optimizer/propeller/propeller_problem.hpp"
#include "studies/app/commands.hpp"

namespace hf {

/// Writes the files above into ctx.out_dir for the start design of `problem` and the final design
/// `fin` at `x_final` (the Campbell diagram evaluates both, wet and rotating, at 0.25 .. 1.2 x
/// rpm_max and the design rpm), best_design.yaml with `note` in its header, then runs the plot
/// script. Returns true when the plots were drawn.
bool WriteOptimizationFiles(const AnalysisContext& ctx, const PropellerProblem& problem, const DesignPoint& fin,
                            const Eigen::VectorXd& x_final, const nlohmann::ordered_json& note);

}  // namespace hf

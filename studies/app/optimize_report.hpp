/// \file optimize_report.hpp
/// \brief What an optimisation run reports (optimize_analysis.hpp): the "optimize" object of
/// summary.json (the problem, each driver run, the final design and how it differs from the
/// start, the separation of every mode from the excitation orders, the time per stage) and the
/// lines of the console report.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "optimizer/core/optimize.hpp"
#include "optimizer/propeller/propeller_problem.hpp"
#include "optimizer/core/replay_problem.hpp"
#include "studies/app/commands.hpp"

namespace hf {

/// The design a run ends with: its variables, which point of which driver run it is, and its
/// evaluation (modes and meshes kept).
struct FinalDesign {
  Eigen::VectorXd x;
  std::string which;
  DesignPoint point;
};

/// The problem: objective, variables, constraints, frequency windows and the start point.
nlohmann::ordered_json ProblemJson(const RunConfig& c, const PropellerProblem& problem, const ProblemDefinition& def);

/// The console lines of the start: problem size, start point, frequency windows.
void ReportStart(std::ostream& out, const RunConfig& c, const PropellerProblem& problem, const ProblemDefinition& def);

/// One driver run: its result, the replayed evaluations of a resumed run and its wall time.
nlohmann::ordered_json RunJson(const std::string& driver, const DriverResult& r, const ReplayProblem& replay,
                               double seconds);

/// How closely the best feasible points of two driver runs agree.
nlohmann::ordered_json DriverAgreementJson(const DriverResult& a, const DriverResult& b, const ProblemDefinition& def);

/// Adds the final design to `o`: final_design, final, change, variable_changes (with the first-order
/// share of each variable in the objective change, from the start's gradient in `jsonl` of `driver`),
/// the separations (frequency windows on), the time per stage.
void AddFinalJson(nlohmann::ordered_json& o, const PropellerProblem& problem, const ProblemDefinition& def,
                  const FinalDesign& fin, const std::filesystem::path& jsonl, const std::string& driver);

/// The console line of the time per stage (from o["stage_share_of_design_evaluation"]).
void ReportStages(std::ostream& out, const nlohmann::ordered_json& o);

/// The console lines of the result: the change of the objective, K_T, stress and mass, each tracked
/// mode's separation, the drivers' agreement, the plots, best_design.yaml and how to resume.
void ReportResult(const AnalysisContext& ctx, const PropellerProblem& problem, const FinalDesign& fin,
                  const nlohmann::ordered_json& o, bool plotted, const Status& status);

}  // namespace hf

/// \file optimize_history.hpp
/// \brief The record of an optimisation run (optimize_analysis.hpp): history.csv and
/// evaluations.jsonl appended as each evaluation ends, read back by `--resume`, and the
/// JSON forms of vectors and matrices they use.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optimizer/propeller/propeller_problem.hpp"
#include "optimizer/core/replay_problem.hpp"

namespace hf {

/// A vector as a JSON array; a value that was not computed (NaN: a failed evaluation, an untracked
/// mode) is null, so summary.json and evaluations.jsonl never hold a non-finite number.
nlohmann::ordered_json VectorJson(const Eigen::VectorXd& v);

/// The two history files of a run in its output folder, and what their columns need.
struct HistoryFiles {
  std::filesystem::path csv, jsonl;
  std::vector<std::string> variables, inequalities, equalities;
  int tracked = 0;
  std::vector<int> tracked_modes;
  double tolerance = 1e-5;

  /// The comment lines and the header of history.csv, when the file does not exist yet.
  void WriteHeaderIfNew(const std::string& case_name) const;
  /// One evaluation: a line of evaluations.jsonl (lossless, gradients included) and of history.csv,
  /// each appended durably.
  void Append(const RecordedEvaluation& r, const PropellerEvaluationRecord& p, const ProblemDefinition& def) const;
  /// Before a resumed run appends: drops an incomplete last line of evaluations.jsonl (not a
  /// parseable JSON object, or no newline) and of history.csv (not a comment and not as many cells
  /// as its header, or no newline), and says so on `out`.
  void DropTornLines(std::ostream& out) const;
};

/// The objective gradient of the first evaluation with gradients of `run` (the start), or empty.
Eigen::VectorXd FirstGradient(const std::filesystem::path& jsonl, const std::string& run);

/// Records of a previous run (evaluations.jsonl), by driver run. A torn last line is skipped.
std::map<std::string, std::vector<RecordedEvaluation>> ReadRecords(const std::filesystem::path& path, const ProblemDefinition& def,
                                                                   int* count);

/// The share of each stage in the base evaluations of evaluations.jsonl, their count and mean
/// time, for summary.json.
nlohmann::ordered_json StageShareJson(const std::filesystem::path& jsonl);

}  // namespace hf

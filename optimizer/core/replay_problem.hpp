/// \file replay_problem.hpp
/// \brief Resumable runs: a Problem wrapper that records every evaluation as it happens and, on a
/// resumed run, answers the evaluations already recorded instead of computing them again.
///
/// The drivers are deterministic: from the same start with the same options they ask for the same
/// sequence of points. A resumed run therefore replays the recorded sequence (point by point,
/// bitwise equal x and the same gradient request) until it reaches the first point that was not
/// recorded, and computes from there on. A point that differs from the record (the case or the
/// options changed) ends the replay: everything after it is computed, and `diverged()` says so.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "optimizer/core/problem.hpp"

namespace hf {

/// One recorded evaluation.
struct RecordedEvaluation {
  std::string run;          ///< the driver run it belongs to (e.g. "nlopt:LD_SLSQP")
  int index = 0;            ///< 0-based position in that run's sequence
  Eigen::VectorXd x;
  bool with_gradients = false;
  Status status;
  Evaluation values;
  double seconds = 0;       ///< wall time of the evaluation
};

class ReplayProblem final : public Problem {
 public:
  /// \param inner not owned. \param recorded this run's recorded evaluations in order (may be empty).
  /// \param sink called after each evaluation computed here (not for replayed ones).
  ReplayProblem(Problem& inner, std::string run, std::vector<RecordedEvaluation> recorded,
                std::function<void(const RecordedEvaluation&)> sink);

  std::vector<DesignVariable> Variables() const override { return inner_.Variables(); }
  std::vector<std::string> InequalityNames() const override { return inner_.InequalityNames(); }
  std::vector<std::string> EqualityNames() const override { return inner_.EqualityNames(); }
  Status Evaluate(const Eigen::VectorXd& x, bool with_gradients, Evaluation* out) override;

  int replayed() const { return replayed_; }
  int computed() const { return computed_; }
  bool diverged() const { return diverged_; }
  /// Every evaluation of this run so far (replayed and computed), in order.
  const std::vector<RecordedEvaluation>& sequence() const { return sequence_; }

 private:
  Problem& inner_;
  std::string run_;
  std::vector<RecordedEvaluation> recorded_, sequence_;
  std::function<void(const RecordedEvaluation&)> sink_;
  int replayed_ = 0, computed_ = 0;
  bool diverged_ = false;
};

}  // namespace hf

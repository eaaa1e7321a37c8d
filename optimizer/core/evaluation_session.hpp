/// \file evaluation_session.hpp
/// \brief Guarded evaluation of a ReducedProblem for the driver callbacks (driver.hpp): exceptions
/// caught, failed evaluations turned into rejected points, stop requests, history of the run.
/// Used by the driver implementations; a problem author does not need it.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "optimizer/core/driver.hpp"
#include "optimizer/core/problem.hpp"
#include "optimizer/core/reduced_problem.hpp"

namespace hf {

class EvaluationSession {
 public:
  /// One evaluated point of the run (values only).
  struct Entry {
    Eigen::VectorXd z;  ///< driver (scaled, reduced) variables
    Status status;
    double f = std::numeric_limits<double>::quiet_NaN();
    Eigen::VectorXd g, h;  ///< constraints (empty if failed)
    double violation = std::numeric_limits<double>::infinity();  ///< max(0, g_i, |h_j|); inf if failed
  };

  /// \param reduced, options not owned, must outlive this.
  EvaluationSession(ReducedProblem& reduced, const DriverOptions& options);

  /// The evaluation at z (size num_free()), or nullptr when the point is rejected (failed
  /// evaluation) or the run is stopping (stop_requested()). Never throws: an exception from the
  /// problem requests a stop with kFailure and its message. Counts consecutive failures and
  /// requests a stop after options.max_consecutive_failures.
  const Evaluation* Evaluate(const double* z, bool with_gradients) noexcept;

  /// Asks the run to end with `why` (the first request wins).
  void RequestStop(Status why) noexcept;
  bool stop_requested() const { return stop_requested_; }
  const Status& stop_status() const { return stop_status_; }

  /// Values for a rejected point (driver.hpp): worse than every accepted point.
  double RejectedObjective() const;
  void RejectedInequalities(double* g) const;  ///< m values
  void RejectedEqualities(double* h) const;    ///< p values
  /// Derivatives of the last successful evaluation with gradients (zeros if none): n, m x n, p x n.
  const Eigen::VectorXd& LastGradient() const { return last_grad_f_; }
  const Eigen::MatrixXd& LastInequalityJacobian() const { return last_jac_g_; }
  const Eigen::MatrixXd& LastEqualityJacobian() const { return last_jac_h_; }

  int num_free() const { return reduced_.num_free(); }
  int num_inequalities() const { return reduced_.original().m(); }
  int num_equalities() const { return reduced_.original().p(); }
  /// Driver bounds and start (scaled, reduced).
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& start() const { return z0_; }

  const ReducedProblem& reduced() const { return reduced_; }
  EvaluationCache& cache() { return cache_; }
  const DriverOptions& options() const { return options_; }
  const std::vector<Entry>& history() const { return history_; }
  /// The history entry at exactly z (the latest), or nullptr.
  const Entry* Find(const Eigen::VectorXd& z) const;
  /// Index in history() of the feasible entry with the lowest f (-1 if none), and of the
  /// successful entry with the smallest violation (-1 if none).
  int best_feasible() const { return best_feasible_; }
  int least_infeasible() const { return least_infeasible_; }
  int failures() const { return failures_; }

 private:
  ReducedProblem& reduced_;
  const DriverOptions& options_;
  EvaluationCache cache_;
  Eigen::VectorXd lower_, upper_, z0_, z_scratch_;
  bool stop_requested_ = false;
  Status stop_status_;
  int consecutive_failures_ = 0, failures_ = 0;
  bool have_success_ = false;
  double f_worst_ = 0.0;
  Eigen::VectorXd g_worst_, h_worst_;
  Eigen::VectorXd last_grad_f_;
  Eigen::MatrixXd last_jac_g_, last_jac_h_;
  std::vector<Entry> history_;
  int best_feasible_ = -1, least_infeasible_ = -1;
};

/// "[a, b, c]" with up to 8 entries (then ", ...").
std::string FormatVector(const Eigen::VectorXd& v);

}  // namespace hf

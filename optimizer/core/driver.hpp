/// \file driver.hpp
/// \brief The driver interface shared by the NLopt and Ipopt wrappers: options, result, and the
/// steps every run takes (docs/theory.md 9, "Optimisers"; docs/conventions.md 9.2-9.4).
///
/// Driver::Minimize
///  1. validates the options and the problem (hf::InputError, before any evaluation);
///  2. builds the ReducedProblem (fixed variables removed, the others scaled to O(1)) that the
///     algorithm sees, and projects the start onto the bounds (a warning per moved value);
///  3. evaluates the start point (a failed or throwing start ends the run with that status);
///  4. runs the algorithm; every evaluation goes through an EvaluationSession, which catches every
///     exception (none crosses the C / Fortran callbacks of NLopt and Ipopt), turns failed
///     evaluations into rejected points and stops the run after `max_consecutive_failures` of them;
///  5. maps the library's result code to an hf::Status with a message;
///  6. checks feasibility itself at the returned point (max violation of g_i <= 0, h_j = 0 and the
///     bounds, against `constraint_tolerance`): SLSQP and Ipopt are known to report success, or
///     failure, wrongly near the boundary.
///
/// Rejected points (a non-ok Problem::Evaluate status). NLopt has no "reject" answer, so the
/// session returns values worse than every accepted point of the run, of the problem's own scale:
/// f = f_worst + max(1, |f_worst|), g_i = max(g_i,worst, 0) + 1, h_j = max |h_j| + 1 (f_worst,
/// g_i,worst: the largest values of the successful evaluations so far), and the derivatives of the
/// last successful evaluation. A line search (SLSQP) then shortens the step, and CCSA (MMA, CCSAQ)
/// finds its approximation non-conservative and increases its penalty, shrinking the step;
/// COBYLA and BOBYQA see a bad point. Finite values are used rather than HUGE_VAL because CCSA's
/// penalty update (rho += (f - approximation) / w) would become infinite. Ipopt has a native
/// answer: the callback returns false and Ipopt cuts the step back. A failing region acts as a
/// wall: COBYLA in particular can stop in front of one and report convergence (measured), so a run
/// with failed evaluations carries a warning. After `max_consecutive_failures` failures in a row
/// the run is stopped (NLopt forced stop, Ipopt user stop) with the status of the last failure.
/// A point returned by the driver that failed is replaced by the best evaluated point (with a
/// warning).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "optimizer/core/driver_options.hpp"
#include "optimizer/core/problem.hpp"
#include "parametrization/core/status.hpp"

namespace hf {

class EvaluationSession;

/// Outcome of a driver run. `status` is ok only when the driver reported convergence and hydroflex
/// found the final point feasible; otherwise its message says which of the two failed.
struct DriverResult {
  Status status;
  std::string driver;                 ///< "nlopt:LD_SLSQP", ..., "ipopt"
  Eigen::VectorXd x;                  ///< final point in original variables (fixed ones included)
  double f = std::numeric_limits<double>::quiet_NaN();  ///< objective at x
  Eigen::VectorXd g, h;               ///< constraints at x
  double max_violation = std::numeric_limits<double>::quiet_NaN();  ///< max(0, g_i, |h_j|, bound excess)
  std::string worst_constraint;       ///< name of the constraint (or bound) with max_violation, "" if none
  bool feasible = false;              ///< max_violation <= constraint_tolerance (checked by hydroflex)
  int evaluations = 0;                ///< distinct points evaluated (start and final check included)
  int gradient_evaluations = 0;       ///< evaluations with gradients
  int failed_evaluations = 0;         ///< evaluations with a non-ok status (rejected points)
  int iterations = -1;                ///< driver iterations; -1 when the driver does not say (NLopt)
  std::string driver_code;            ///< the library's code, e.g. "NLOPT_XTOL_REACHED", "Solve_Succeeded"
  std::string driver_message;         ///< the library's outcome in words (mapped status message)
  std::vector<std::string> warnings;  ///< start moved onto a bound, final point replaced, ...
  /// Best feasible point evaluated during the run (lowest f with violation <= tolerance), if any.
  bool has_best_feasible = false;
  Eigen::VectorXd best_feasible_x;
  double best_feasible_f = std::numeric_limits<double>::quiet_NaN();

  /// One line: driver, status, f, max violation, evaluations.
  std::string BriefReport() const;
};

/// What an algorithm wrapper returns to Driver::Minimize (scaled, reduced variables).
struct DriverOutcome {
  Status status;             ///< the library's result mapped to a status
  Eigen::VectorXd z;         ///< the point the library returned (empty if none)
  int iterations = -1;
  std::string code;          ///< the library's result code name
};

/// An optimisation algorithm. Subclasses implement Run on the reduced problem.
class Driver {
 public:
  virtual ~Driver() = default;
  /// The name MakeDriver accepts ("nlopt:LD_SLSQP", ..., "ipopt").
  virtual std::string name() const = 0;
  /// True when the algorithm asks for derivatives.
  virtual bool uses_gradients() const = 0;

  /// Minimises `problem` (not owned). Throws hf::InputError for invalid options or an invalid or
  /// unsupported problem (e.g. equality constraints for MMA) before any evaluation; after that it
  /// never throws: failures and exceptions of the evaluations come back in the result's status.
  DriverResult Minimize(Problem& problem, const DriverOptions& options = {});

 protected:
  /// Throws hf::InputError if the algorithm cannot handle the problem's constraints.
  virtual void CheckSupported(const ProblemDefinition& definition) const = 0;
  /// Runs the algorithm from session.start() (bounds, sizes and evaluations through `session`).
  /// May throw; Minimize catches everything.
  virtual DriverOutcome Run(EvaluationSession& session, const DriverOptions& options) = 0;
};

}  // namespace hf

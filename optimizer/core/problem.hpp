/// \file problem.hpp
/// \brief The optimisation problem seen by hydroflex's drivers (docs/theory.md 9):
/// \f[ \min_x f(x) \quad \text{s.t.}\quad g_i(x) \le 0\ (i < m),\quad h_j(x) = 0\ (j < p),\quad
///     l \le x \le u, \f]
/// with the values and (optionally) the derivatives of f, g and h computed together by one
/// Problem::Evaluate per design point, and an EvaluationCache that memoises the last point so that
/// a driver asking for f and then for g at the same x costs one analysis.
///
/// Error channels (docs/conventions.md 9.2): a failed evaluation (no convergence, a singular
/// matrix, a NaN) is a non-ok hf::Status returned by Evaluate, never an exception; the drivers
/// treat it as a rejected point (driver.hpp). Bad problem definitions (a lower bound above the
/// upper one, NaN bounds, duplicate names) are hf::InputError from ValidateProblem.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "parametrization/core/status.hpp"

namespace hf {

/// One design variable. An unbounded side is +-infinity.
struct DesignVariable {
  std::string name;  ///< unique; "" = "x[i]"
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double start = 0.0;  ///< x0; projected onto [lower, upper] by the drivers (with a warning)
  /// Typical magnitude used to scale a variable that lacks two finite bounds (x_s = x / scale);
  /// 0 = max(1, |start|). Ignored when both bounds are finite (x_s = (x - lower) / (upper - lower)).
  double scale = 0.0;
  bool fixed() const { return lower == upper; }
};

/// Values at one design point, and derivatives when they were asked for.
/// Sizes: n variables, m inequality and p equality constraints.
struct Evaluation {
  double f = 0.0;           ///< objective
  Eigen::VectorXd g;        ///< [m] inequality constraints, feasible when g_i <= 0
  Eigen::VectorXd h;        ///< [p] equality constraints, feasible when h_j = 0
  Eigen::VectorXd grad_f;   ///< [n] df/dx (empty without gradients)
  Eigen::MatrixXd jac_g;    ///< [m x n] dg_i/dx_k (empty without gradients)
  Eigen::MatrixXd jac_h;    ///< [p x n] dh_j/dx_k (empty without gradients)
  bool has_gradients = false;
};

/// The interface a design problem implements. Constraints should be scaled to O(1) by the problem
/// (docs/theory.md 9): hydroflex's feasibility tolerance is absolute on g and h.
class Problem {
 public:
  virtual ~Problem() = default;

  /// The design variables: names, bounds, start point (n = size). Called once per driver run.
  virtual std::vector<DesignVariable> Variables() const = 0;
  /// Names of the inequality constraints g_i <= 0 (m = size); "" = "g[i]".
  virtual std::vector<std::string> InequalityNames() const { return {}; }
  /// Names of the equality constraints h_j = 0 (p = size); "" = "h[j]".
  virtual std::vector<std::string> EqualityNames() const { return {}; }

  /// Evaluates f, g, h at x (size n), and grad_f, jac_g, jac_h when `with_gradients`.
  /// On entry `out` is sized (g: m, h: p; with gradients grad_f: n, jac_g: m x n, jac_h: p x n),
  /// filled with zeros, and out->has_gradients == with_gradients; the callee fills the values.
  /// \return ok, or a non-ok status with a message for a failed evaluation (the point is then
  /// rejected by the driver). Exceptions are caught by the drivers and stop the run with a status.
  virtual Status Evaluate(const Eigen::VectorXd& x, bool with_gradients, Evaluation* out) = 0;
};

/// Sizes and zeroes `e` as Problem::Evaluate expects it on entry.
void PrepareEvaluation(int n, int m, int p, bool with_gradients, Evaluation* e);

/// A problem's definition after validation, with the default names filled in.
struct ProblemDefinition {
  std::vector<DesignVariable> variables;
  std::vector<std::string> inequality_names;
  std::vector<std::string> equality_names;
  int n() const { return static_cast<int>(variables.size()); }
  int m() const { return static_cast<int>(inequality_names.size()); }
  int p() const { return static_cast<int>(equality_names.size()); }
};

/// Reads and checks the definition of `problem`. Throws hf::InputError (key
/// "design_variables.<name>", or "constraints.<name>") for: no variables; a NaN bound or start; a
/// lower bound above the upper one (naming the variable and both values); an infinite start;
/// a duplicate variable or constraint name.
ProblemDefinition ValidateProblem(const Problem& problem);

/// Memoises the evaluation at the last x (bitwise comparison), so that a driver asking for f, g and
/// their gradients separately at one point calls Problem::Evaluate once. A request with gradients at
/// the cached x whose evaluation has none evaluates again with gradients (counted as a gradient
/// evaluation, not as a new point). Exceptions from Problem::Evaluate propagate (the cache is then
/// empty). Not thread-safe.
class EvaluationCache {
 public:
  /// \param problem not owned, must outlive this. Validates it (see ValidateProblem).
  explicit EvaluationCache(Problem& problem);
  /// With a definition already validated (and possibly without variables: a reduced problem whose
  /// variables are all fixed).
  EvaluationCache(Problem& problem, ProblemDefinition definition);

  /// Called after every Problem::Evaluate (not on cache hits): x, the result and its status.
  using Observer = std::function<void(const Eigen::VectorXd& x, const Evaluation& e, const Status& s)>;
  void SetObserver(Observer observer) { observer_ = std::move(observer); }

  /// The evaluation at x, computing it if x differs from the cached point or gradients are missing.
  /// \param status receives the evaluation's status (that of the cached evaluation on a hit).
  /// Values of a failed evaluation are unspecified. The reference is valid until the next Get.
  /// An ok evaluation with a NaN or infinite value (or derivative) is turned into kNumericalError
  /// naming the offending output; a wrong output size is an hf::Error (a bug of the problem).
  const Evaluation& Get(const Eigen::VectorXd& x, bool with_gradients, Status* status);

  /// Empties the cache (the next Get evaluates).
  void Clear() { valid_ = false; }

  const ProblemDefinition& definition() const { return definition_; }
  int evaluations() const { return evaluations_; }                ///< distinct points evaluated
  int gradient_evaluations() const { return gradient_evaluations_; }  ///< Evaluate calls with gradients
  int calls() const { return calls_; }            ///< Problem::Evaluate calls (points + gradient re-evaluations)
  int hits() const { return hits_; }              ///< Get calls served from the cache
  int failures() const { return failures_; }      ///< Evaluate calls with a non-ok status

 private:
  Problem& problem_;
  ProblemDefinition definition_;
  Observer observer_;
  Eigen::VectorXd x_;
  Evaluation eval_;
  Status status_;
  bool valid_ = false;
  int evaluations_ = 0, gradient_evaluations_ = 0, calls_ = 0, hits_ = 0, failures_ = 0;
};

/// Constraint violation of an evaluation: max(0, max_i g_i, max_j |h_j|) and the name of the worst
/// constraint ("" when none is violated).
struct Violation {
  double max = 0.0;
  std::string worst;
};
Violation ConstraintViolation(const Evaluation& e, const ProblemDefinition& definition);

}  // namespace hf

/// \file reduced_problem.hpp
/// \brief The problem the drivers see: fixed variables removed, the others scaled to O(1).
///
/// For the free variables (lower < upper) of the original problem, the driver variable is
/// \f[ z = \frac{x - l}{u - l} \in [0, 1] \f] when both bounds are finite, and otherwise
/// \f$ z = x / s \f$ with s = DesignVariable::scale, or max(1, |x_0|) when that is 0
/// (docs/theory.md 9: everything scaled to O(1)). Variables with lower == upper are removed and
/// held at that value.
/// Derivatives follow by the chain rule, \f$\partial f/\partial z_k = (\partial f/\partial x_i)\,
/// dx_i/dz_k\f$. The constraints are passed through unchanged (the problem scales them).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/core/problem.hpp"

namespace hf {

class ReducedProblem final : public Problem {
 public:
  /// \param original not owned, must outlive this. Throws hf::InputError for an invalid
  /// definition (ValidateProblem).
  explicit ReducedProblem(Problem& original);

  /// The free variables in driver (scaled) units: the original names, bounds [0, 1] (or the
  /// scaled bounds), start = scaled projected start.
  std::vector<DesignVariable> Variables() const override;
  std::vector<std::string> InequalityNames() const override { return definition_.inequality_names; }
  std::vector<std::string> EqualityNames() const override { return definition_.equality_names; }
  /// Evaluates the original problem at ToOriginal(z) and maps the derivatives to z.
  Status Evaluate(const Eigen::VectorXd& z, bool with_gradients, Evaluation* out) override;

  /// The validated original definition.
  const ProblemDefinition& original() const { return definition_; }
  int num_free() const { return static_cast<int>(free_.size()); }
  /// Indices of the free variables in the original vector (ascending).
  const std::vector<int>& free_indices() const { return free_; }
  /// x (original size) from z; fixed variables at their value. The result is clamped to the bounds
  /// (an interior-point driver may step up to its bound relaxation outside them), so the original
  /// problem is never evaluated outside its bounds.
  Eigen::VectorXd ToOriginal(const Eigen::VectorXd& z) const;
  /// z (num_free) from x (original size).
  Eigen::VectorXd ToReduced(const Eigen::VectorXd& x) const;
  /// dx_i/dz_k of each free variable (the scale factors).
  const Eigen::VectorXd& dx_dz() const { return dx_dz_; }
  /// The start point in original units after projection onto the bounds.
  const Eigen::VectorXd& start() const { return x0_; }
  /// One line per start value that was moved onto a bound.
  const std::vector<std::string>& start_warnings() const { return start_warnings_; }

 private:
  Problem& original_problem_;
  ProblemDefinition definition_;
  std::vector<int> free_;
  Eigen::VectorXd offset_, dx_dz_;  ///< x_free = offset + dx_dz z (both-finite: (1 - z) l + z u)
  Eigen::VectorXd x0_;
  std::vector<std::string> start_warnings_;
  Evaluation full_;  ///< scratch for the original problem's evaluation
};

}  // namespace hf

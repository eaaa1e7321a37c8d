/// \file static_solver.hpp
/// \brief Linear static solution K u = f with CHOLMOD (docs/theory.md 5, 6).
#pragma once

#include <Eigen/Core>

#include "parametrization/core/status.hpp"
#include "solver/fem/cholmod_llt.hpp"

namespace hf {

struct StaticOptions {
  /// Smallest accepted CHOLMOD rcond = (min diag L / max diag L)^2; below it the stiffness is
  /// reported as singular (a floating or under-constrained model factorises with round-off pivots).
  double min_rcond = 1e-14;
};

/// Result of a static solve. `u` is over the free DOFs [m].
struct StaticResult {
  Status status;
  Eigen::VectorXd u;
  double relative_residual = 0.0;  ///< ||K u - f|| / ||f||
  double rcond = 0.0;              ///< CHOLMOD's reciprocal condition estimate
};

/// Solves K u = f (K symmetric, lower triangle used). Never throws on numerical failure: a K that
/// is not positive definite or numerically singular gives kNotPositiveDefinite / kSingular with a
/// message naming the likely cause (unclamped or under-constrained model, zero-energy modes).
StaticResult SolveStatic(const SparseMatrix& K, const Eigen::VectorXd& f, const StaticOptions& options = {});

}  // namespace hf

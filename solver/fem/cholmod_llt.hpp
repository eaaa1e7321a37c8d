/// \file cholmod_llt.hpp
/// \brief Thin wrapper around CHOLMOD's sparse Cholesky factorisation A = L L^T
/// (docs/conventions.md 9.4): every CHOLMOD status is translated into an hf::Status, CHOLMOD's own
/// printing is silenced, the symbolic analysis is done once per pattern and reused for new values.
#pragma once

#include <Eigen/SparseCore>
#include <memory>

#include "parametrization/core/status.hpp"

namespace hf {

/// Column-major sparse matrix of the FE solver.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Fill-reducing ordering of the symbolic analysis. kAmd is the default: on the one-layer solid
/// meshes it gives the factor within ~10 % of METIS/NESDIS flops at a fraction of their analysis
/// time (tests/benchmarks/bench_fem_modal.cpp).
enum class CholmodOrdering { kAmd, kMetis, kNesdis, kNatural, kCholmodDefault };

/// Supernodal (or simplicial, CHOLMOD's choice) LL^T of a symmetric positive definite matrix; only
/// the lower triangle of A is read. With the fill-reducing permutation P, P A P^T = L L^T. Solve
/// workspace is allocated once and reused (Solve is not thread-safe on one object). Not copyable;
/// movable.
class CholmodLlt {
 public:
  CholmodLlt();
  explicit CholmodLlt(CholmodOrdering ordering);
  ~CholmodLlt();
  CholmodLlt(const CholmodLlt&) = delete;
  CholmodLlt& operator=(const CholmodLlt&) = delete;
  CholmodLlt(CholmodLlt&&) noexcept;
  CholmodLlt& operator=(CholmodLlt&&) noexcept;

  /// Symbolic analysis (fill-reducing ordering) of the pattern of A (square, compressed).
  Status Analyze(const SparseMatrix& A);
  /// Numeric factorisation of A (same pattern as the last Analyze; analyses first if none).
  /// kNotPositiveDefinite when a pivot is not positive, with the failing column in the message;
  /// kSingular when CHOLMOD's rcond = (min diag(L) / max diag(L))^2 < `min_rcond` (numerically
  /// singular).
  Status Factorize(const SparseMatrix& A, double min_rcond = 1e-12);
  /// Analyze + Factorize.
  Status Compute(const SparseMatrix& A, double min_rcond = 1e-12) {
    Status s = Analyze(A);
    return s.ok() ? Factorize(A, min_rcond) : s;
  }
  /// Solves A x = b with the current factor (x and b of length n; may not alias).
  void Solve(const double* b, double* x) const;
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const;
  /// Half solves of the factor (symmetric standard-form transformations):
  /// ForwardSolve y = L^{-1} P x, BackSolve y = P^T L^{-T} x, so that A^{-1} = BackSolve o ForwardSolve
  /// (x and y of length n; may not alias).
  void ForwardSolve(const double* x, double* y) const;
  void BackSolve(const double* x, double* y) const;
  /// BackSolve of every column of X (n x k), one multi-right-hand-side CHOLMOD solve.
  Eigen::MatrixXd BackSolve(const Eigen::MatrixXd& X) const;

  /// Nonzeros of L and flop count of the factorisation (from the last Analyze/Factorize).
  double factor_nonzeros() const;
  double factor_flops() const;
  bool factorized() const;
  int rows() const { return n_; }
  /// CHOLMOD's reciprocal condition estimate (min diag(L) / max diag(L))^2 of the last
  /// factorisation (squared for L L^T).
  double rcond() const { return rcond_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
  double rcond_ = 0.0;
};

}  // namespace hf

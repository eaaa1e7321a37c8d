/// \file dense_lu.hpp
/// \brief LU of the small (Ns x Ns, one row per wake strip) Kutta systems, with full or partial
/// pivoting, and the regularity test of a partial-pivoting LU (docs/theory.md 2.5, 3.5).
///
/// Both pivotings solve the same system; they differ in round-off only. The choice is kept per
/// solver because the results downstream of a Kutta iteration amplify round-off: the Jacobian of
/// the pressure Kutta condition is a forward difference with h ~ 1e-7 |Delta phi|, so a change of
/// the iterate in the last bit moves the Jacobian by ~1e-9 relative, and the converged TE pressure
/// residual and the round-off-level bearing-force harmonics of the shipped cases moved by up to
/// 1e-4 and 7e-9 relative when one solver's pivoting was swapped for the other's. The steady solver
/// uses full pivoting, the unsteady one partial pivoting.
/// Singular: full pivoting by Eigen's rank test (FullPivLU::isInvertible), partial pivoting when a
/// pivot is not finite or below 1e-12 times the largest one (LuIsRegular).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace hf {

/// True when every pivot of `lu` is finite and above 1e-12 times the largest one.
bool LuIsRegular(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu);

enum class Pivoting { kPartial, kFull };

class DenseLu {
 public:
  explicit DenseLu(Pivoting pivoting = Pivoting::kPartial) : pivoting_(pivoting) {}
  /// Factors a; false when it is singular (see the file comment).
  bool Compute(const Eigen::MatrixXd& a);
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const {
    return pivoting_ == Pivoting::kFull ? Eigen::VectorXd(full_.solve(b)) : Eigen::VectorXd(partial_.solve(b));
  }

 private:
  Pivoting pivoting_;
  Eigen::PartialPivLU<Eigen::MatrixXd> partial_;
  Eigen::FullPivLU<Eigen::MatrixXd> full_;
};

}  // namespace hf

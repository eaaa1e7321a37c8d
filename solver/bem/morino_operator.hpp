/// \file morino_operator.hpp
/// \brief The two factored operators of the key-blade Morino problem, shared by the steady and
/// the unsteady solver (docs/theory.md 2.1, 2.5, 3.3, 3.5).
///
/// - The integral-equation operator A = 2 pi I - D (paper (Young 2007) eq. 21, the left-hand side
///   of the discrete eq. 20 with D the dipole influence of the key blade's own panels), factored
///   once per geometry by a single-threaded partial-pivoting LU (docs/conventions.md 9.7).
/// - The Morino Kutta condition (paper eq. 15): with phi = phi0 + C Delta phi, C = A^-1 W the
///   potential per unit jump of each wake strip [m^2/s per m^2/s], the jump of strip m is the
///   difference of its trailing-edge panels' potentials, Delta phi_m = phi(back TE) - phi(face TE)
///   =: (K phi)_m, i.e. the Ns x Ns system (I - K C) Delta phi = K phi0, factored once per C.
/// A is factored by a partial-pivoting LU (a pivot below 1e-12 times the largest one is kSingular),
/// I - K C by the pivoting its solver chose (dense_lu.hpp: full for the steady solver, partial for
/// the unsteady one).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/bem/dense_lu.hpp"
#include "solver/bem/propeller_influence.hpp"

namespace hf {

/// Factors A = 2 pi I - dipole (paper eq. 21) into *lu on one Eigen thread. Returns kSingular
/// ("key-blade matrix 2 pi I - D is singular") when LuIsRegular fails.
Status FactorMorinoOperator(const Eigen::MatrixXd& dipole, Eigen::PartialPivLU<Eigen::MatrixXd>* lu);

/// Morino Kutta condition (paper eq. 15) for the wake response C (N x Ns) of a layout.
class MorinoKutta {
 public:
  explicit MorinoKutta(Pivoting pivoting) : lu_(pivoting) {}
  /// Factors I - K C. `layout` and `wake_response` are referenced: they must outlive this.
  /// Returns kSingular ("Morino Kutta system I - K C is singular") when it is singular (dense_lu.hpp).
  Status Factor(const KeyBladeLayout& layout, const Eigen::MatrixXd& wake_response);
  /// (K phi)_m = phi(back TE panel of strip m) - phi(face TE panel of strip m) [m^2/s].
  Eigen::VectorXd TeDifference(const Eigen::VectorXd& phi) const;
  /// The wake-strip jumps Delta phi = (I - K C)^-1 K phi0 [m^2/s] for the potential phi0 of the
  /// explicit right-hand side (zero current jump).
  Eigen::VectorXd Solve(const Eigen::VectorXd& phi0) const { return lu_.Solve(TeDifference(phi0)); }

 private:
  const KeyBladeLayout* layout_ = nullptr;
  DenseLu lu_;
};

}  // namespace hf

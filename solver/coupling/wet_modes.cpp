#include "solver/coupling/wet_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "parametrization/core/types.hpp"

namespace hf {

SparseMatrix WetMass(const SparseMatrix& M, const DofMap& dofs, const Eigen::VectorXd& lumped) {
  HF_VERIFY(lumped.size() == dofs.num_total(), "lumped added mass has " << lumped.size() << " entries for "
                                                                          << dofs.num_total() << " DOFs");
  HF_VERIFY(M.rows() == dofs.num_free(), "M has " << M.rows() << " rows for " << dofs.num_free() << " free DOFs");
  SparseMatrix W = M;
  for (int g = 0; g < dofs.num_total(); ++g) {
    const int e = dofs.Equation(g);
    if (e >= 0 && lumped[g] != 0.0) W.coeffRef(e, e) += lumped[g];
  }
  return W;
}

ModalResult SolveWetModesLumped(const SparseMatrix& K, const SparseMatrix& M, const DofMap& dofs,
                                const Eigen::VectorXd& lumped, const ModalOptions& options) {
  for (Eigen::Index g = 0; g < lumped.size(); ++g)
    if (!(lumped[g] >= 0.0) || !std::isfinite(lumped[g])) {
      ModalResult r;
      std::ostringstream os;
      os << "wet eigenproblem: the added mass of DOF " << g << " (node " << g / 3 << ", direction " << "xyz"[g % 3]
         << ") is " << lumped[g] << " kg: M + M^h would not be positive definite";
      r.status = Status::Make(StatusCode::kNotPositiveDefinite, os.str());
      return r;
    }
  return SolveModal(K, WetMass(M, dofs, lumped), options);
}

Eigen::MatrixXd PanelNormalShapes(const WettedSurface& surface, const DofMap& dofs, const Eigen::MatrixXd& free_shapes) {
  Eigen::MatrixXd X(surface.size(), free_shapes.cols());
  for (Eigen::Index c = 0; c < free_shapes.cols(); ++c)
    X.col(c) = PanelNormalVelocity(surface, dofs.Expand(free_shapes.col(c)));
  return X;
}

ReducedWetModes SolveWetModesConsistent(const SparseMatrix& K, const SparseMatrix& M, const DofMap& dofs,
                                        const HydroelasticMatrices& h, const Eigen::MatrixXd& basis,
                                        int num_modes) {
  ReducedWetModes r;
  const int m = static_cast<int>(basis.cols());
  r.basis = m;
  if (m < 1 || num_modes < 1 || num_modes > m) {
    r.status = Status::Make(StatusCode::kInvalidInput, "consistent wet modes: need 1 <= num_modes <= basis size");
    return r;
  }
  HF_VERIFY(basis.rows() == K.rows(), "basis has " << basis.rows() << " rows for " << K.rows() << " DOFs");
  const Eigen::MatrixXd kr0 = basis.transpose() * (K * basis);
  const Eigen::MatrixXd mr0 = basis.transpose() * (M * basis) +
                              ReducedAddedMass(h, PanelNormalShapes(h.surface, dofs, basis));
  const Eigen::MatrixXd kr = 0.5 * (kr0 + kr0.transpose()), mr = 0.5 * (mr0 + mr0.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> me(mr, Eigen::EigenvaluesOnly);
  const double lo = me.eigenvalues().minCoeff(), hi = me.eigenvalues().maxCoeff();
  r.mass_conditioning = hi > 0 ? lo / hi : 0.0;
  if (!(lo > 1e-14 * hi)) {
    std::ostringstream os;
    os << "wet eigenproblem: the consistent wet mass M + M^h reduced to " << m
       << " structural shapes is not positive definite (eigenvalues from " << lo << " to " << hi
       << " kg): check the sign of the added mass and the fluid density";
    r.status = Status::Make(StatusCode::kNotPositiveDefinite, os.str());
    return r;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ge(kr, mr);
  if (ge.info() != Eigen::Success || !(ge.eigenvalues()[0] > 0)) {
    r.status = Status::Make(StatusCode::kNumericalError, "wet eigenproblem: reduced eigen-solution failed");
    return r;
  }
  r.eigenvalues = ge.eigenvalues().head(num_modes);
  r.frequencies_hz = r.eigenvalues.cwiseSqrt() / (2 * kPi);
  r.modes = basis * ge.eigenvectors().leftCols(num_modes);  // y^T M_r y = 1
  return r;
}

}  // namespace hf

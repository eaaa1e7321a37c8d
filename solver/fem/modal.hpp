/// \file modal.hpp
/// \brief Natural frequencies and modes \f$K\psi = \lambda M\psi\f$, \f$\lambda = \omega^2\f$
/// (docs/theory.md 7.3), shift-and-invert Lanczos (Spectra) with a CHOLMOD factor of K - sigma M.
/// The shift must lie below the lowest eigenvalue so that K - sigma M is SPD.
///
/// SolveModal runs the shift-invert iteration in the symmetric standard form of the factor,
/// P (K - sigma M) P^T = L L^T: C = L^{-1} P M P^T L^{-T}, mu = 1 / (lambda - sigma), psi = P^T L^{-T} phi.
/// Its Krylov space is that of Spectra's SymGEigsShiftSolver ((K - sigma M)^{-1} M), but the Lanczos
/// vectors are orthonormal in the Euclidean product: Spectra's generalised solver spends 4-6 M
/// mat-vecs per step on M-inner products, this form spends one (measured 3x faster on 15k-60k DOF
/// blade meshes, eigenvalues equal to 1e-14). CholmodShiftInvertOp remains for use with
/// Spectra::SymGEigsShiftSolver.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/fem/cholmod_llt.hpp"
#include "solver/fem/modal_options.hpp"

namespace hf {

/// Spectra operator y = (K - sigma M)^{-1} x with a CHOLMOD LL^T factor. The symbolic analysis is
/// done once (the pattern of K - sigma M is the union of both patterns, independent of sigma);
/// each new shift only refactorises. set_shift() cannot return a status (Spectra's interface): call
/// Factor() first and check it; set_shift with the same sigma then reuses the factor.
class CholmodShiftInvertOp {
 public:
  using Scalar = double;
  /// \param K, M symmetric (full storage), same size; not owned, must outlive this.
  CholmodShiftInvertOp(const SparseMatrix& K, const SparseMatrix& M);
  /// Factorises K - sigma M; kNotPositiveDefinite if it is not SPD (sigma >= lambda_1, or an
  /// unconstrained model with sigma = 0).
  Status Factor(double sigma);
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(const Scalar& sigma);
  void perform_op(const Scalar* x_in, Scalar* y_out) const;
  const Status& status() const { return status_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  SparseMatrix A_;
  CholmodLlt llt_;
  bool analysed_ = false;
  bool have_shift_ = false;
  double sigma_ = 0.0;
  Status status_;
};

/// Wall times of the phases of SolveModal [s] and the size of the factor.
struct ModalTimings {
  double factor_s = 0.0;       ///< K - sigma M, CHOLMOD analyse + factorise
  double analyse_s = 0.0;      ///< of which the symbolic analysis (ordering)
  double eigen_s = 0.0;        ///< Lanczos iterations (solves, M mat-vecs, orthogonalisation, restarts)
  double postprocess_s = 0.0;  ///< modes from the Ritz vectors, mass normalisation, residuals
  double factor_nonzeros = 0.0;
  double factor_flops = 0.0;
};

struct ModalResult {
  Status status;
  Eigen::VectorXd eigenvalues;     ///< lambda = omega^2 [rad^2/s^2], ascending
  Eigen::VectorXd frequencies_hz;  ///< f = sqrt(lambda) / (2 pi) [Hz]
  Eigen::MatrixXd modes;           ///< free DOFs x nev, mass-normalised psi^T M psi = 1
  Eigen::VectorXd residuals;       ///< ||K psi - lambda M psi|| / ||K psi|| per mode
  int iterations = 0;
  int operations = 0;              ///< number of operator applications
  ModalTimings timings;
};

/// Lowest `num_modes` eigenpairs above the shift. Never throws on a numerical failure: a K - sigma M
/// that is not SPD or a Spectra non-convergence gives a non-ok status with a message.
ModalResult SolveModal(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& options = {});

/// Modal assurance criterion MAC_ij = (a_i^T b_j)^2 / ((a_i^T a_i)(b_j^T b_j)) (columns are modes).
Eigen::MatrixXd Mac(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

/// Mode-type label of a blade/beam mode.
enum class ModeType { kBending, kTorsion, kEdgewise, kAxial };
std::string ToString(ModeType t);

/// Energies of the classification (sums of squares of nodal displacement parts, see ClassifyMode).
struct ModeShapeShares {
  double bending = 0, torsion = 0, edgewise = 0, axial = 0;
};

/// Classifies a mode from its nodal displacement pattern. Axes: span e_s, thickness (flap) e_t
/// (made orthogonal to e_s), chord e_c = e_s x e_t. The nodes are binned into 20 equal slices along
/// the span; in each slice the flap displacement w = u.e_t is fitted by least squares as
/// w = w0 + theta (c - c_mean) over the chord coordinate c = x.e_c. Then
/// bending = sum w0^2, torsion = sum (theta (c - c_mean))^2, edgewise = sum (u.e_c)^2,
/// axial = sum (u.e_s)^2 over the nodes, and the label is the largest of the four.
/// \param u_full full nodal displacement (3 n_nodes).
ModeType ClassifyMode(const SolidMesh& mesh, const Eigen::VectorXd& u_full, const Eigen::Vector3d& span_axis,
                      const Eigen::Vector3d& thickness_axis, ModeShapeShares* shares = nullptr);

}  // namespace hf

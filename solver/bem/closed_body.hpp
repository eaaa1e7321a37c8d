/// \file closed_body.hpp
/// \brief Morino (potential-based) BEM for a closed, non-lifting body with a known normal
/// derivative sigma = dphi/dn on every panel (FORMULATION.md 2.1 without the wake):
/// \f[ \sum_j (2\pi\delta_{ij} - D_{ij})\,\phi_j = -\sum_j S_{ij}\,\sigma_j \f]
/// with D_ii the principal value of the own panel (0 when flat), collocation at the panels'
/// corner averages, n into the fluid. phi is the perturbation potential [m^2/s]; for a body in a
/// uniform stream U, sigma = -U.n; for a body translating/rotating with unit rigid velocity mode j,
/// sigma = N_j (generalised normal).
///
/// The matrix is dense and non-symmetric (2nd-kind, well conditioned); it is factored once by a
/// single-threaded partial-pivoting LU (DESIGN.md: Eigen's parallel LU was 5-40x slower on two
/// cores) and reused for any number of right-hand sides. Numerical failures (singular matrix,
/// NaN/Inf) are returned as a Status, never thrown.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/influence.hpp"

namespace hf {

/// Factored Morino system of a closed body.
class ClosedBodySolver {
 public:
  /// Builds the panel data of all panels of `mesh`, the influence matrices (OpenMP) and the LU.
  /// Bad input (non-finite nodes, a zero-area panel) or a singular/non-finite matrix leaves
  /// status() not ok; Solve then returns that status. `method` selects the kernel (default: the
  /// automatic near/far-field switch of kernels.hpp; kExact for reference solutions).
  explicit ClosedBodySolver(const PanelMesh& mesh, KernelMethod method = KernelMethod::kAuto);

  const Status& status() const { return status_; }
  int size() const { return static_cast<int>(panels_.size()); }
  const std::vector<PanelGeometry>& panels() const { return panels_; }
  const InfluenceMatrices& influence() const { return influence_; }
  /// Reciprocal condition estimate of 2 pi I - D (LU estimate, 1-norm).
  double rcond() const { return rcond_; }

  /// Solves for phi (N x m) given sigma (N x m, one column per right-hand side).
  Status Solve(const Eigen::MatrixXd& sigma, Eigen::MatrixXd* phi) const;

  /// Perturbation potential at points P in the fluid from Green's identity,
  /// 4 pi phi(P) = sum_j D_j(P) phi_j - S_j(P) sigma_j (FORMULATION section 0).
  Eigen::VectorXd PotentialAt(const std::vector<Vec3>& points, const Eigen::VectorXd& phi,
                              const Eigen::VectorXd& sigma) const;

 private:
  KernelMethod method_ = KernelMethod::kAuto;
  std::vector<PanelGeometry> panels_;
  InfluenceMatrices influence_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 0.0;
  Status status_;
};

/// Generalised normals of the rigid-body modes at the panel control points, N x 6:
/// columns 0-2 = n, columns 3-5 = (x - ref) x n.
Eigen::MatrixXd RigidBodyNormals(const std::vector<PanelGeometry>& panels, const Vec3& ref);

/// Added-mass matrix of the rigid body (FORMULATION 1.6 item 7, generalised to 6 modes):
/// \f$ m_{ij} = -\rho \sum_k \phi^{(j)}_k N_{i,k} S_k \f$ with sigma^(j) = N_j (unit velocity
/// of mode j; the body moves, the fluid is at rest at infinity). Sign checked on the sphere:
/// m_11 = +0.5 rho V. Translations [kg], coupling [kg m], rotations [kg m^2]. Moments about `ref`.
/// \param rho fluid density [kg/m^3]
Status AddedMassMatrix(const ClosedBodySolver& solver, double rho, const Vec3& ref,
                       Eigen::Matrix<double, 6, 6>* added_mass);

/// Tangential surface gradient of a panel-wise constant field phi (one value per panel of
/// `mesh`) at the control points: on each panel a weighted least-squares quadratic
/// phi_j - phi_i = g.t + t^T H t / 2 in the panel's tangent plane, t = projection of c_j - c_i,
/// weights 1/|t|, over all panels sharing a node with panel i (a linear fit when fewer than 6
/// neighbours). Second-order accurate on smooth, regular meshes; neighbours are found through
/// shared node ids, so the mesh must be connected through its nodes (watertight meshes are).
std::vector<Vec3> SurfaceGradient(const PanelMesh& mesh, const Eigen::VectorXd& phi);

}  // namespace hf

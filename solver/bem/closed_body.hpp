/// \file closed_body.hpp
/// \brief Morino (potential-based) BEM for a closed, non-lifting body with a known normal
/// derivative sigma = dphi/dn on every panel (docs/theory.md 2.1 without the wake; paper eq. 13
/// without its wake integral, discretised as in eqs. 20-21):
/// \f[ \sum_j (2\pi\delta_{ij} - D_{ij})\,\phi_j = -\sum_j S_{ij}\,\sigma_j \f]
/// with D_ii the principal value of the own panel (0 when flat), collocation at the panels'
/// corner averages, n into the fluid. phi is the perturbation potential [m^2/s]; for a body in a
/// uniform stream U, sigma = -U.n; for a body translating/rotating with unit rigid velocity mode j,
/// sigma = N_j (generalised normal).
///
/// Symmetry plane (optional third constructor argument): a rigid wall with dphi/dn = 0, by the
/// method of images (influence.hpp SymmetryPlane). The mesh is then the real body only, on the
/// fluid side of the plane, and may be open at the plane (a half body whose other half is its
/// image, e.g. a hemisphere on the wall or a foil root in the plane: no panels on the wall). The
/// system becomes \f[ \sum_j (2\pi\delta_{ij} - D_{ij} - D_j(R P_i))\,\phi_j
/// = -\sum_j (S_{ij} + S_j(R P_i))\,\sigma_j \f] with R the reflection and P_i the control points,
/// i.e. body + image carry the mirrored strengths (phi(R q) = phi(q), sigma(R q) = sigma(q)).
///
/// The matrix is dense and non-symmetric (2nd-kind, well conditioned); it is factored once by a
/// single-threaded partial-pivoting LU (docs/conventions.md 9.7: Eigen's parallel LU was 5-40x
/// slower on two cores) and reused for any number of right-hand sides. Numerical failures
/// (singular matrix, NaN/Inf) are returned as a Status, never thrown.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <optional>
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
  /// automatic near/far-field switch of kernels.hpp; kExact for reference solutions); the image
  /// terms use the same method.
  /// With a `wall`, the image influences D_j(R P_i), S_j(R P_i) are added to D and S. Input
  /// checks (status kInvalidInput): the wall normal must be non-zero and finite, the point finite,
  /// and every control point must lie on the fluid side, signed distance >= -1e-12 L (L = bounding
  /// box diagonal of the nodes); the message names the first offending panel. Only control points
  /// are checked: a panel that crosses the plane with its control point in front of it is
  /// accepted, but its image then overlaps the body and the result is meaningless.
  explicit ClosedBodySolver(const PanelMesh& mesh, KernelMethod method = KernelMethod::kAuto,
                            std::optional<SymmetryPlane> wall = std::nullopt);

  const Status& status() const { return status_; }
  int size() const { return static_cast<int>(panels_.size()); }
  const std::vector<PanelGeometry>& panels() const { return panels_; }
  /// D and S of the Morino system, image terms included when there is a wall.
  const InfluenceMatrices& influence() const { return influence_; }
  /// The symmetry plane (std::nullopt: unbounded fluid).
  const std::optional<SymmetryPlane>& wall() const { return wall_; }
  /// Reciprocal condition estimate of 2 pi I - D (LU estimate, 1-norm).
  double rcond() const { return rcond_; }

  /// Solves for phi (N x m) given sigma (N x m, one column per right-hand side).
  Status Solve(const Eigen::MatrixXd& sigma, Eigen::MatrixXd* phi) const;

  /// Perturbation potential at points P in the fluid from Green's identity,
  /// 4 pi phi(P) = sum_j D_j(P) phi_j - S_j(P) sigma_j (docs/theory.md section 0); with a wall
  /// 4 pi phi(P) = sum_j [D_j(P) + D_j(R P)] phi_j - [S_j(P) + S_j(R P)] sigma_j. The expression
  /// is even about the wall, so a point behind it gets the value at its mirror image.
  Eigen::VectorXd PotentialAt(const std::vector<Vec3>& points, const Eigen::VectorXd& phi,
                              const Eigen::VectorXd& sigma) const;

 private:
  KernelMethod method_ = KernelMethod::kAuto;
  std::optional<SymmetryPlane> wall_;
  std::vector<PanelGeometry> panels_;
  InfluenceMatrices influence_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 0.0;
  Status status_;
};

/// Generalised normals of the rigid-body modes at the panel control points, N x 6:
/// columns 0-2 = n, columns 3-5 = (x - ref) x n.
Eigen::MatrixXd RigidBodyNormals(const std::vector<PanelGeometry>& panels, const Vec3& ref);

/// Added-mass matrix of the rigid body (docs/theory.md 1.6 item 7, generalised to 6 modes):
/// \f$ m_{ij} = -\rho \sum_k \phi^{(j)}_k N_{i,k} S_k \f$ with sigma^(j) = N_j (unit velocity
/// of mode j; the body moves, the fluid is at rest at infinity). Sign checked on the sphere:
/// m_11 = +0.5 rho V. Translations [kg], coupling [kg m], rotations [kg m^2]. Moments about `ref`.
/// With a wall (ClosedBodySolver::wall()) the same formula, summed over the real panels only, is
/// the added mass of the real body moving next to the rigid wall (the image only enforces
/// dphi/dn = 0 there). Only the in-plane translations and the rotation about the wall normal are
/// symmetric "body + image" rigid modes (e.g. hemisphere on the wall, translating along the wall:
/// half the full sphere's added mass). For translation along the normal and rotations about
/// in-plane axes the image moves the opposite way, so these entries are not those of the
/// combined body; for a body attached to the wall (a half body open at the plane) they describe
/// a motion that would detach it from the wall, and are of no physical use.
/// \param rho fluid density [kg/m^3], > 0 (hf::InputError with key "rho" otherwise)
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

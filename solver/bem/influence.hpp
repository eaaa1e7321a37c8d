/// \file influence.hpp
/// \brief Dense influence matrices of constant-strength source and dipole panels at field points
/// (docs/theory.md 1.5, 2.1): D_ij = D_j(P_i), S_ij = S_j(P_i), the dipole and source coefficients
/// of the discrete integral equation (paper eq. 20), and, on request, the velocity matrices
/// (A_xi)_ij = dD_j(P_i)/dxi, (B_xi)_ij = dS_j(P_i)/dxi, xi in {x, y, z} (paper eqs. 25-26).
///
/// Storage: Eigen::MatrixXd, column-major (Eigen's default, which is what PartialPivLU factors
/// without a copy). Row i = field (collocation) point, column j = panel.
/// Parallelism: OpenMP over blocks of kInfluenceRowBlock consecutive rows (schedule(dynamic)); inside
/// a block the loop runs over panels j and writes the block's rows of column j contiguously, so two
/// threads never share a cache line except at block boundaries, and each panel's precomputed data
/// is loaded once per block. The number of threads is OpenMP's (omp_set_num_threads /
/// OMP_NUM_THREADS).
///
/// Self terms (field point i is the control point of panel self_panel[i]) follow
/// docs/theory.md 1.3:
/// D_ii = principal value (0 on a flat panel; the solver adds the 2 pi explicitly), S_ii = closed
/// form with z = 0; the velocity self terms are the fluid-side limits (dS_ii/dn = -2 pi, grad D_ii =
/// vortex-ring value).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/kernels.hpp"

namespace hf {

/// Rows per OpenMP work item of the assembly.
inline constexpr int kInfluenceRowBlock = 16;

/// Panel data of `ids` (all panels when empty) of a mesh, in that order.
std::vector<PanelGeometry> MakePanelGeometries(const PanelMesh& mesh,
                                               const std::vector<int>& ids = {});

/// Control points (corner averages) of the panels.
std::vector<Vec3> ControlPoints(const std::vector<PanelGeometry>& panels);

/// A plane rigid wall (symmetry plane) on which dphi/dn = 0, modelled by the method of images:
/// every panel is accompanied by its mirror image across the plane, carrying the same source and
/// dipole strengths and the reflected normal. For the reflection R the image kernels are
/// \f$ S_j^{img}(P) = S_j(R P) \f$, \f$ D_j^{img}(P) = D_j(R P) \f$ (1/r and (P - q).n / r^3 are
/// invariant when P, q and n are all reflected), so the image part of an influence matrix is the
/// ordinary influence of the panels at the mirrored field points (AssembleImageInfluence). The
/// potential of body + image is even in the distance to the plane, hence dphi/dn = 0 on it [D].
/// The fluid lies on the side `normal` points to. Typical use: a cantilever foil clamped to a wall
/// (root in the plane), or half of a body symmetric about the plane. Source: the image method for
/// ground effect in Katz & Plotkin (2001) [R]; the kernel identity is derived from the
/// conventions of docs/theory.md section 0 [D].
struct SymmetryPlane {
  Vec3 point = Vec3::Zero();  ///< a point of the plane [m]
  Vec3 normal{0, 1, 0};       ///< plane normal, into the fluid; normalised on use (must be != 0)

  /// Unit normal normal / |normal| (hf::Error if the normal is zero or non-finite).
  Vec3 UnitNormal() const;
  /// Signed distance (x - point).n_hat [m], > 0 on the fluid side.
  double SignedDistance(const Vec3& x) const;
  /// Mirror image of a point, R x = x - 2 ((x - point).n_hat) n_hat [m].
  Vec3 Reflect(const Vec3& x) const;
  /// Mirror image of a direction (free vector), v - 2 (v.n_hat) n_hat (e.g. the image normal).
  Vec3 ReflectDirection(const Vec3& v) const;
};

/// Dipole and source influence matrices, rows = field points, columns = panels.
struct InfluenceMatrices {
  Eigen::MatrixXd dipole;  ///< D_ij [-], N_points x N_panels
  Eigen::MatrixXd source;  ///< S_ij [m], N_points x N_panels
};

/// Velocity (gradient) influence matrices: A[k](i, j) = d D_j(P_i) / d x_k [1/m],
/// B[k](i, j) = d S_j(P_i) / d x_k [-], k = 0, 1, 2 for x, y, z.
/// For P_i in the fluid: d phi/d x_k (P_i) = (1/4 pi) [A[k] phi - B[k] sigma]_i
/// (docs/theory.md 1.5).
struct VelocityMatrices {
  std::array<Eigen::MatrixXd, 3> dipole;  ///< A_x, A_y, A_z
  std::array<Eigen::MatrixXd, 3> source;  ///< B_x, B_y, B_z
};

/// D and S of `panels` at `points`. self_panel[i] = index of the panel whose control point is
/// points[i] (its self term is used), or -1 (empty vector = all -1). Uses KernelMethod `method`.
InfluenceMatrices AssembleInfluence(const std::vector<Vec3>& points,
                                    const std::vector<PanelGeometry>& panels,
                                    const std::vector<int>& self_panel = {},
                                    KernelMethod method = KernelMethod::kAuto);

/// Square case: field points = the panels' own control points, self terms on the diagonal.
InfluenceMatrices AssembleInfluence(const std::vector<PanelGeometry>& panels,
                                    KernelMethod method = KernelMethod::kAuto);

/// Image part of D and S for a symmetry plane: D_ij = D_j(R P_i), S_ij = S_j(R P_i), i.e. the
/// non-self influence of `panels` at the reflected points. No self terms: for points on the
/// fluid side R P_i lies behind the plane, off the panels; for a panel with an edge in the plane
/// the image of its control point is about half a panel from it, fine with these kernels.
InfluenceMatrices AssembleImageInfluence(const std::vector<Vec3>& points,
                                         const std::vector<PanelGeometry>& panels,
                                         const SymmetryPlane& plane,
                                         KernelMethod method = KernelMethod::kAuto);

/// Velocity matrices of `panels` at `points` (self_panel as in AssembleInfluence).
VelocityMatrices AssembleVelocityInfluence(const std::vector<Vec3>& points,
                                           const std::vector<PanelGeometry>& panels,
                                           const std::vector<int>& self_panel = {},
                                           KernelMethod method = KernelMethod::kAuto);

}  // namespace hf

/// \file influence.hpp
/// \brief Dense influence matrices of constant-strength source and dipole panels at field points
/// (FORMULATION.md 1.5, 2.1): D_ij = D_j(P_i), S_ij = S_j(P_i) and, on request, the velocity
/// matrices (A_xi)_ij = dD_j(P_i)/dxi, (B_xi)_ij = dS_j(P_i)/dxi, xi in {x, y, z}.
///
/// Storage: Eigen::MatrixXd, column-major (Eigen's default, which is what PartialPivLU factors
/// without a copy). Row i = field (collocation) point, column j = panel.
/// Parallelism: OpenMP over blocks of kInfluenceRowBlock consecutive rows (schedule(dynamic)); inside
/// a block the loop runs over panels j and writes the block's rows of column j contiguously, so two
/// threads never share a cache line except at block boundaries, and each panel's precomputed data
/// is loaded once per block. The number of threads is OpenMP's (omp_set_num_threads /
/// OMP_NUM_THREADS).
///
/// Self terms (field point i is the control point of panel self_panel[i]) follow FORMULATION 1.3:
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

/// Dipole and source influence matrices, rows = field points, columns = panels.
struct InfluenceMatrices {
  Eigen::MatrixXd dipole;  ///< D_ij [-], N_points x N_panels
  Eigen::MatrixXd source;  ///< S_ij [m], N_points x N_panels
};

/// Velocity (gradient) influence matrices: A[k](i, j) = d D_j(P_i) / d x_k [1/m],
/// B[k](i, j) = d S_j(P_i) / d x_k [-], k = 0, 1, 2 for x, y, z.
/// For P_i in the fluid: d phi/d x_k (P_i) = (1/4 pi) [A[k] phi - B[k] sigma]_i (FORMULATION 1.5).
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

/// Velocity matrices of `panels` at `points` (self_panel as in AssembleInfluence).
VelocityMatrices AssembleVelocityInfluence(const std::vector<Vec3>& points,
                                           const std::vector<PanelGeometry>& panels,
                                           const std::vector<int>& self_panel = {},
                                           KernelMethod method = KernelMethod::kAuto);

}  // namespace hf

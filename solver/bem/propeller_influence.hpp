/// \file propeller_influence.hpp
/// \brief Key-blade influence matrices of a lifting body with a trailing wake (docs/theory.md 2.1,
/// 2.2): the coefficients A', B' and W of the paper's discrete integral equation (eq. 20; here D,
/// S and W, summed over the blades k). The unknowns are the potentials of the key blade's panels
/// (blade 0: blade surface, tip and root caps, hub sector); every other blade's panel is folded
/// onto the key-blade panel it is the rotated copy of, and every wake panel onto the wake strip it
/// belongs to (one jump per strip in steady flow):
/// \f[ D_{ij} = \sum_{k=1}^{Z} D(P_i;\ j \text{ on blade } k),\quad
///     S_{ij} = \sum_k S(P_i;\ j_k),\quad W_{im} = \sum_k \sum_{a} D(P_i;\ \text{wake panel } (m, a) \text{ of blade } k). \f]
/// Collocation points = corner averages of the key-blade panels; the self term is the principal
/// value of the dipole (the 2 pi is carried by the solver) and the closed-form source with z = 0.
/// Also used with Z = 1 for a wing with a planar wake (the same PanelMesh layout).
/// Kernels as KernelMethod::kAuto (exact below 3 panel diagonals, second-moment expansion beyond,
/// kernels.hpp), evaluated as: blocks of 8 rows (OpenMP, dynamic) x chunks of 128 panels; the
/// second-moment S and D of the whole chunk in one vectorised pass over structure-of-arrays panel
/// data (S and D share R, R.n and R^T I R), then the near pairs overwritten by the exact closed forms
/// (dipole only for wake panels, PanelDipole), then folded onto the unknowns / wake strips; the
/// block's 8 rows of each column are written contiguously (column-major matrices).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/kernels.hpp"

namespace hf {

/// Bookkeeping of the key-blade problem: which mesh panels are unknowns, how every panel folds.
struct KeyBladeLayout {
  std::vector<int> unknown_panel;  ///< mesh panel id of unknown u (key blade: blade, caps, hub)
  std::vector<int> fold;           ///< per mesh panel: unknown it folds onto (body panels), else -1
  std::vector<int> wake_strip;     ///< per mesh panel: wake strip m (wake panels), else -1
  int ring = 0;                    ///< K: panels around a section (= ring nodes, sharp TE)
  int spanwise = 0;                ///< MR: blade strips = wake strips
  std::vector<int> grid;           ///< unknown of key-blade surface panel (k, j): grid[j * K + k]
  std::vector<int> te_face;        ///< per strip: unknown of the face TE panel (k = 0)
  std::vector<int> te_back;        ///< per strip: unknown of the back TE panel (k = K - 1)
  int size() const { return static_cast<int>(unknown_panel.size()); }
  int strips() const { return spanwise; }
};

/// Builds the layout of `mesh` (blade panels on a K x MR grid, sharp trailing edge, wake strips
/// numbered like the blade strips). Returns kInvalidInput when the mesh has no wake, a blunt
/// trailing edge, or a blade whose panels do not match the key blade's.
Status MakeKeyBladeLayout(const PanelMesh& mesh, KeyBladeLayout* layout);

/// Kernel geometry of mesh panel p (its four corners); a non-finite node or a panel the kernels
/// reject gives kInvalidInput naming the panel and its kind.
Status MakeMeshPanelGeometry(const PanelMesh& mesh, int p, PanelGeometry* geometry);

/// Re-panelling of the helical wake of a propeller mesh (docs/theory.md 2.3: the first wake panel
/// about as long as the TE panel): the mesher's wake has a constant panel angle (6 deg by default,
/// a first panel 10-30 times longer than the cosine-spaced TE panel); K_T moved by 2 % between 6
/// and 12 deg panels. The helix of every wake node row (radius, start angle and axial advance per
/// radian read from the mesh's first two wake nodes, so the pitch model is the mesher's) is
/// re-sampled at angles psi_a with psi_1 = first_ratio * (TE panel length) / (helix arclength per
/// radian, at the mean over the rows), psi_{a+1} - psi_a growing by `growth` up to max_angle_deg,
/// to the mesh's wake length (or `revolutions` when > 0).
struct WakeRepanelOptions {
  double first_ratio = 1.0;     ///< first wake panel length / TE panel length [-]
  double growth = 1.25;         ///< ratio of consecutive panel angles [-]
  double max_angle_deg = 15.0;  ///< largest panel angle [deg] (6 -> 15 deg moved K_T by 0.05 %)
  double revolutions = 0.0;     ///< wake length [rev]; 0 keeps the mesh's
};

/// A copy of `mesh` with its wake panels (and only those) replaced. kInvalidInput when the mesh has
/// no propeller wake.
Status RepanelWake(const PanelMesh& mesh, const WakeRepanelOptions& options, PanelMesh* out);

/// Folded influence matrices of the key-blade problem (N = layout.size(), Ns = strips).
struct KeyBladeMatrices {
  Eigen::MatrixXd dipole;  ///< D_ij [-], N x N, principal value on the diagonal (no 2 pi)
  Eigen::MatrixXd source;  ///< S_ij [m], N x N
  Eigen::MatrixXd wake;    ///< W_im [-], N x Ns
  std::vector<PanelGeometry> geometry;  ///< kernel data of every mesh panel (mesh order)
  std::vector<Vec3> points;             ///< collocation points of the unknowns [m]
  long long evaluations = 0;            ///< kernel evaluations performed
};

/// Where each mesh panel's influence goes: body[p] = column of the dipole/source matrices (non-wake
/// panels; -1: left out), wake[p] = column of the wake matrix (wake panels; -1: left out). Rows are
/// always the key blade's collocation points. The steady folding is body = fold, wake = wake_strip;
/// the unsteady solver keeps each blade apart (body = fold on blade k only) and folds the wake
/// panels by their lag (wake = strip and age + blade lag modulo a revolution).
struct InfluenceColumns {
  std::vector<int> body, wake;
  int body_count = 0, wake_count = 0;
};

/// The general assembly behind AssembleKeyBladeMatrices: out->dipole and out->source are
/// N x body_count, out->wake N x wake_count (same kernels, self terms and OpenMP layout).
/// out->evaluations is incremented.
Status AssembleInfluenceColumns(const PanelMesh& mesh, const KeyBladeLayout& layout, const InfluenceColumns& cols,
                                KeyBladeMatrices* out);

/// Assembles the folded matrices (OpenMP over rows). A zero-area or non-finite panel, or a
/// non-finite coefficient, gives kInvalidInput / kNumericalError (matrices then unusable).
Status AssembleKeyBladeMatrices(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                KeyBladeMatrices* out);

}  // namespace hf

/// \file wetted_surface.hpp
/// \brief The BEM panels as the structure sees them: which structural nodes carry each panel, and
/// the transformation T from structural nodal velocities to panel normal velocities (paper
/// eqs. 29-30, 37; docs/theory.md 7.1).
///
/// Panel i (one BEM unknown) with unit normal n_i (into the fluid), area S_i and corner nodes
/// a_1..a_4: its elastic normal velocity is the average of the four corners' normal velocities,
/// \f[ \sigma_{e,i} = \partial\varphi/\partial n_i = T_i\,\dot u
///     = \tfrac14 \sum_{c=1}^{4} n_i^T \dot u_{a_c} \f]
/// (paper eq. 37, i.e. eq. 30 with the kinematic condition eq. 29 in its approximate form; a
/// collapsed edge repeats a node, which then carries 1/2). Rigid panels (hub, or panels whose
/// corners are not structural nodes) have T_i = 0: they stay in the integral equation but do not
/// move. The force transfer is the transpose with the same weights (energy consistent): a panel
/// force F_i goes to its corners as F_i / 4 each (as the paper distributes it for eq. 40), so the
/// nodal forces sum to sum_i F_i exactly and their moment about any point equals sum_i c_i x F_i
/// with c_i = the corner average, i.e. the collocation point (load_transfer.hpp).
///
/// Node matching: the solid mesher places the outer corner nodes of the solid on the BEM nodes of
/// the key blade with the same ids (solid_mesh.hpp). MakeWettedSurface checks that (distance below
/// `tolerance` times the blade size), and otherwise searches the structural node nearest to each
/// panel node; a panel node with no structural node within the tolerance is an error naming the
/// panel and the node.
#pragma once

#include <Eigen/SparseCore>
#include <array>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"

namespace hf {

/// Row-major sparse matrix of the coupling operators (rows = panels).
using CouplingMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// One entry per BEM unknown (the rows of the influence matrices).
struct WettedSurface {
  std::vector<int> mesh_panel;               ///< panel id in the PanelMesh
  std::vector<std::array<int, 4>> corners;   ///< structural node ids of the corners (elastic panels)
  std::vector<char> elastic;                 ///< 1 if the panel moves with the structure
  std::vector<Vec3> normal;                  ///< unit normal into the fluid
  std::vector<Vec3> center;                  ///< collocation point (corner average) [m]
  std::vector<double> area;                  ///< S_i [m^2]
  int structure_nodes = 0;                   ///< nodes of the structural mesh (T has 3x as many columns)
  int size() const { return static_cast<int>(mesh_panel.size()); }
  int elastic_count() const;
  /// Structural nodes that carry at least one elastic panel (sorted, unique).
  std::vector<int> WettedNodes() const;
};

/// Which panel kinds move with the structure.
struct WettedSurfaceOptions {
  bool blade = true;     ///< PanelKind::kBlade
  bool tip_cap = true;   ///< PanelKind::kTipCap
  bool root_cap = true;  ///< PanelKind::kRootCap (a foil without a wall)
  /// Largest distance between a panel node and its structural node, relative to the largest extent
  /// of the structural mesh's bounding box [-].
  double tolerance = 1e-9;
};

/// Builds the wetted surface of the BEM unknowns `unknown_panel` (mesh panel ids, e.g.
/// KeyBladeLayout::unknown_panel, or 0..n-1 for a closed body) against the solid mesh.
/// kInvalidInput (message naming the panel, its kind, strip and chord index, the node and its
/// coordinates, and the nearest structural node) when a corner of a panel that should move has no
/// structural node within the tolerance, or when a panel is degenerate.
Status MakeWettedSurface(const PanelMesh& mesh, const std::vector<int>& unknown_panel,
                         const SolidMesh& solid, const WettedSurfaceOptions& options,
                         WettedSurface* out);

/// T (N_panels x 3 N_nodes, full structural DOFs, node-major x, y, z): sigma_e = T u_dot.
CouplingMatrix NormalVelocityTransform(const WettedSurface& surface);

/// Normal velocity of every panel for the structural velocity field `u_dot` (3 N_nodes):
/// T u_dot (same as NormalVelocityTransform(surface) * u_dot without forming T).
Eigen::VectorXd PanelNormalVelocity(const WettedSurface& surface, const Eigen::VectorXd& u_dot);

/// Nodal forces (3 N_nodes) [N] of panel force vectors (one per panel [N]): F_i / 4 to each corner of
/// every elastic panel (rigid panels' forces are dropped; the caller decides which panels carry
/// load). Conserves the resultant and its moment about any point (see the file comment).
Eigen::VectorXd TransferPanelForces(const WettedSurface& surface, const std::vector<Vec3>& panel_force);

}  // namespace hf

/// \file load_transfer.hpp
/// \brief Panel forces to structural nodal forces by the element face shape functions: the
/// consistent load {F} = int N^T P dS of paper eq. 11, with the pressure uniform on each panel.
///
/// Each elastic BEM panel is an outer face of one solid element (its corners are that face's corner
/// nodes: 8-node quadrilateral or 6-node triangle for the quadratic elements). A panel force F_i
/// spread as a uniform traction F_i / A over the curved face gives the consistent nodal loads
/// f_a = w_a F_i with w_a = (1/A) int_face N_a dA (sum_a w_a = 1; on a flat quadratic face the
/// corners get negative weights, -1/12 each on a square). Unlike the corner average of the paper
/// (F_i / 4 to each corner, as behind its eq. 40; wetted_surface.hpp), these loads are what the
/// quadratic elements can represent, so no spurious stress concentration appears at thin edges
/// where a corner force acts on a small element (measured on DTMB 4119 at 40x20, 1050 rpm,
/// J 0.833: von Mises at the tip trailing edge 1.49 MPa with the corner transfer, 0.69 MPa with
/// this one; the blade's maximum, 3.18 MPa near the root, is the same with both).
///
/// Moment: sum_a w_a x_a is the area centroid of the curved face, not the panel's collocation point
/// c_i (the corner average) where the BEM applies F_i. The weights are therefore corrected by the
/// minimum-norm change delta (sum_a delta_a = 0, sum_a delta_a x_a = c_i - sum_a w_a x_a), an
/// O(h^2) change, so that the nodal forces reproduce the resultant and the moment of the panel
/// forces about any point exactly (to round-off).
#pragma once

#include <utility>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/coupling/wetted_surface.hpp"
#include "solver/fem/assembler.hpp"

namespace hf {

/// Per panel: the face nodes and their weights (empty for rigid panels).
struct PanelLoadWeights {
  std::vector<std::vector<std::pair<int, double>>> nodes;
};

/// Weights of every elastic panel of `surface` on the solid of `as`. kInvalidInput when a panel is
/// not an outer element face (message naming the panel and its corner nodes).
Status MakePanelLoadWeights(const WettedSurface& surface, const Assembler& as, PanelLoadWeights* out);

/// Nodal forces (3 N_nodes) [N] of the panel forces with the weights.
Eigen::VectorXd TransferPanelForces(const WettedSurface& surface, const PanelLoadWeights& weights,
                                    const std::vector<Vec3>& panel_force);

}  // namespace hf

/// \file velocity_influence.hpp
/// \brief Folded velocity-influence matrices of the key-blade problem (docs/theory.md 1.5, 7.1;
/// paper eqs. 25-26): the gradients with respect to the field point of the folded dipole,
/// source and wake matrices of propeller_influence.hpp,
/// \f[ (A_\xi)_{ij} = \sum_{k=1}^{Z} \partial_\xi D(P_i;\ j_k),\quad
///     (B_\xi)_{ij} = \sum_k \partial_\xi S(P_i;\ j_k),\quad
///     (W_\xi)_{im} = \sum_k \sum_a \partial_\xi D(P_i;\ \text{wake panel } (m, a) \text{ of blade } k), \f]
/// xi in {x, y, z}, j_k = the panel of blade k that folds onto key-blade unknown j (the rotated
/// copy, KeyBladeLayout::fold), wake panels summed per strip (KeyBladeLayout::wake_strip).
///
/// Units and the 1/(4 pi) convention (docs/theory.md section 0: G = 1/r, no 1/(4 pi) in the
/// coefficients): A_xi [1/m], B_xi [-], W_xi [1/m]. With phi [m^2/s], sigma [m/s],
/// delta_phi [m^2/s] the perturbation velocity is
/// \f[ \nabla\phi(P_i) = \frac{1}{4\pi}\,[A_\xi\,\phi - B_\xi\,\sigma + W_\xi\,\Delta\phi]_i \ \text{[m/s]}, \f]
/// and for the coupling (docs/theory.md 7.1) the velocity per unit elastic source (wake frozen) is
/// C_xi = (A_xi C - B_xi) / (4 pi), C = (2 pi I - D)^-1 (-S) (phi_e = C sigma_e; paper eqs. 24,
/// 27): the 1/(4 pi) is NOT inside these matrices. The paper writes eq. 25 with 2 pi on the left
/// (on-surface form); here the field-point form with 4 pi and the fluid-side self terms below.
///
/// Self terms (row i = collocation point = corner average of unknown i's own key-blade panel;
/// only that panel, the other blades' copies are ordinary far/near pairs): the fluid-side limit
/// of PanelSelfInfluence (docs/theory.md 1.3, 1.5):
///  - (B_xi)_ii: tangential closed form on the flat projection, normal part dS_ii/dn = -2 pi
///    exactly, i.e. the own panel contributes -(1/4 pi)(-2 pi) sigma_i = +sigma_i / 2 to the normal
///    velocity (the other half comes from the rest of the surface: the on-surface normal derivative
///    is hypersingular and converges slowly with the panel count);
///  - (A_xi)_ii: the vortex-ring (Biot-Savart over the four straight edges) value at the centre,
///    continuous through the panel, so no jump term. Consequence (measured on DTMB 4119,
///    velocity_influence_test.cpp): the tangential part of grad phi at a collocation point is the
///    principal value, i.e. the fluid-side limit MINUS the local dipole-sheet jump (1/2) grad_s phi
///    (the vortex lines on opposite edges of the panel induce no tangential velocity at its centre):
///    (grad phi)_t . grad_s phi / |grad_s phi|^2 = 0.33 (20x10), 0.45 (40x20) -> 1/2. Callers that
///    need the physical surface velocity (e.g. q_r . grad phi_e in docs/theory.md 7.1) add
///    (1/2) grad_s phi (surface differentiation, surface_velocity.hpp) or use grad_s phi directly.
/// Off-surface field points (AssembleKeyBladeVelocityAt with self_unknown[i] = -1) use the plain
/// kernels: then grad phi is the exact gradient of the discrete potential
/// phi(P) = (1/4 pi)[sum D_j phi_j - sum S_j sigma_j + sum W_m delta_phi_m].
///
/// Kernels: KernelMethod::kAuto (exact closed forms below 3 panel diagonals, second-moment
/// expansion beyond with its exact derivatives, kernels.hpp), the same switch as the folded
/// potential matrices. Parallelism: OpenMP over blocks of rows (schedule(dynamic)); each block
/// accumulates its rows' folded columns and writes them once.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/propeller_influence.hpp"
#include "solver/bem/steady_solver.hpp"

namespace hf {

/// Folded velocity matrices, rows = field points, k = 0, 1, 2 for x, y, z.
struct KeyBladeVelocityMatrices {
  std::array<Eigen::MatrixXd, 3> dipole;  ///< A_x, A_y, A_z [1/m], N_points x N
  std::array<Eigen::MatrixXd, 3> source;  ///< B_x, B_y, B_z [-],   N_points x N
  std::array<Eigen::MatrixXd, 3> wake;    ///< W_x, W_y, W_z [1/m], N_points x Ns
  std::vector<Vec3> points;               ///< field points [m]
  long long evaluations = 0;              ///< kernel evaluations performed
};

/// Velocity matrices at the key blade's collocation points (corner averages of the unknowns'
/// panels, as KeyBladeMatrices::points), with the fluid-side self terms documented above.
/// kInvalidInput for a degenerate / non-finite panel, kNumericalError for a non-finite coefficient.
Status AssembleKeyBladeVelocity(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                KeyBladeVelocityMatrices* out);

/// Same at arbitrary field points. self_unknown[i] = unknown whose key-blade panel has points[i]
/// as its control point (the self term of that panel is used), or -1 (empty vector = all -1; the
/// point must then not lie on any panel).
Status AssembleKeyBladeVelocityAt(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                  const std::vector<Vec3>& points,
                                  const std::vector<int>& self_unknown,
                                  KeyBladeVelocityMatrices* out);

/// grad phi [m/s] at the matrices' field points: (1/4 pi)[A phi - B sigma + W delta_phi].
/// phi, sigma: N values; delta_phi: Ns values (sizes checked, hf::Error on mismatch).
std::vector<Vec3> CollocationVelocity(const KeyBladeVelocityMatrices& m, const Eigen::VectorXd& phi,
                                      const Eigen::VectorXd& sigma,
                                      const Eigen::VectorXd& delta_phi);

/// Same from a key-blade SteadyFlow (its phi, sigma, delta_phi).
std::vector<Vec3> CollocationVelocity(const KeyBladeVelocityMatrices& m, const SteadyFlow& flow);

}  // namespace hf

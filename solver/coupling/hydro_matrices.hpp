/// \file hydro_matrices.hpp
/// \brief Added mass and hydrodynamic damping of a vibrating body from the BEM influence matrices
/// (paper eqs. 23-27, 31-44; docs/theory.md 7.1-7.2 and 12, pitfall 6).
///
/// Elastic potential (paper eqs. 23-24, our signs): the vibration potential phi_e solves the same
/// integral equation as the rigid-blade problem with the normal velocity sigma_e = T u_dot
/// (paper eq. 30; wetted_surface.hpp) as its Neumann data,
/// \f[ (2\pi I - D)\,\varphi_e = -S\,\sigma_e \;\Rightarrow\; \varphi_e = C\sigma_e,\quad C = A^{-1}B,
///     \ A = 2\pi I - D,\ B = -S. \f]
/// For a propeller D and S are the key-blade (folded) matrices: **all Z blades vibrate in phase**
/// (the same mode on every blade). The wake is **frozen** by default (Delta phi_e = 0: no vorticity
/// shed by the vibration): this is the non-circulatory (apparent-mass) part, the classical added
/// mass of Theodorsen's and Newman's theories and the meaning of C = A^-1 B in the paper; the
/// circulatory response of the shed wake is velocity-proportional and belongs in the damping. The
/// quasi-steady alternative (ElasticWake::kMorinoKutta: Delta phi_e = phi_e(back TE) - phi_e(face
/// TE) on every wake panel of the strip, the zero-frequency limit) is available for comparison.
///
/// Linearised pressure (paper eq. 9 with 31-33): p_e = -rho (d phi_e/dt + q . grad phi_e), so with
/// Sdiag = diag(S_i) and the force transfer F = -T^T Sdiag p (the transpose of T):
/// \f[ M^h = -\rho\,T^T S_{diag}\,C\,T,\qquad D^h = -\rho\,T^T S_{diag}\,(QC)\,T \f]
/// (paper eqs. 35-36; per panel pair eqs. 40 and 44), the sign fixed by the sphere
/// (r_x^T M^h r_x = +rho V / 2; tests). The paper writes these with +rho, i.e. with the opposite
/// sign convention of C (or of the pressure force). QC = sum_xi diag(q_xi) C_xi
/// with C_xi the velocity per unit sigma_e at the collocation points (paper eq. 27):
/// \f[ C_\xi = \frac{A_\xi C - B_\xi}{4\pi} + \tfrac12 (G_s C)_\xi, \f]
/// A_xi, B_xi the folded velocity matrices (velocity_influence.hpp), and (1/2) G_s phi the half
/// dipole-sheet jump of the tangential velocity that the principal-value A_xi misses at a
/// collocation point (velocity_influence.hpp measured it), G_s the grid surface gradient of
/// surface_velocity.hpp. So C_xi sigma is the fluid-side velocity. q is the total steady velocity
/// relative to the blade (DampingVelocity::kTotal, the linearisation of Bernoulli about the steady
/// flow) or the inflow V_in (kInflow, the paper's QC). Stored as QC = R C - B_q with
/// R = sum diag(q_xi) (A_xi / 4 pi + G_s,xi / 2) and B_q = sum diag(q_xi) B_xi / 4 pi (two N x N);
/// with the Morino-Kutta elastic wake the wake's velocity W_xi Delta phi_e / 4 pi (Delta phi_e a
/// linear function of sigma_e) is folded into B_q.
///
/// Lumping (paper eqs. 42-43, docs/theory.md 7.2) per translational direction d: with the
/// symmetric part M^h_s (same diagonal, same totals) and the rigid translation r_d,
/// \f[ m^{L}_{a,d} = M^h_{ad,ad}\;\frac{r_d^T M^h r_d}{\sum_b M^h_{bd,bd}}, \f]
/// which conserves the total m_d = r_d^T M^h r_d exactly. Only the diagonal and the totals are
/// needed: M^h_{ad,ad} sums over the (at most 4 x 4) pairs of panels that share node a, and
/// r_d^T M^h r_d = -rho (S n_d)^T C n_d; the 3 N_node square matrices are never formed.
/// Negative diagonal entries (possible near sharp edges, where C is least accurate) cannot be kept in
/// a lumped mass: they are set to zero, counted and reported, and the remaining entries rescaled so
/// the total is still conserved. The damping is lumped the same way (its totals can be of either
/// sign; a non-positive total gives zero lumped damping in that direction, reported).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/bem/closed_body.hpp"
#include "solver/bem/steady_solver.hpp"
#include "solver/coupling/wetted_surface.hpp"
#include "solver/coupling/coupling_options.hpp"

namespace hf {


/// The BEM side of the coupling for one geometry.
struct HydroelasticMatrices {
  WettedSurface surface;
  double rho = 1000.0;   ///< fluid density [kg/m^3]
  Eigen::MatrixXd C;     ///< N x N, phi_e = C sigma_e [m]
  Eigen::MatrixXd R;     ///< N x N, QC = R C - Bq [1/s per m]; empty without damping
  Eigen::MatrixXd Bq;    ///< N x N [1/s]; empty without damping
  double seconds_c = 0, seconds_damping = 0;  ///< wall time of C and of R, Bq [s]
  bool has_damping() const { return R.size() > 0; }
};

/// C = A^-1 B of a closed (or wall-mounted) non-lifting body in still water: all of the solver's
/// panels are unknowns (surface.mesh_panel = 0..N-1). No damping (no mean flow).
Status MakeStillWaterMatrices(const ClosedBodySolver& solver, WettedSurface surface, double rho,
                              HydroelasticMatrices* out);

/// C (and QC for the damping) of the key-blade problem from the steady solver's factored matrices.
/// \param flow the steady solution whose velocity (kTotal) or inflow v_in (kInflow) convects.
/// \param v_in inflow at the collocation points (as given to SteadyLiftingSolver::Solve).
Status MakeLiftingMatrices(const SteadyLiftingSolver& solver, WettedSurface surface, double rho,
                           const SteadyFlow& flow, const std::vector<Vec3>& v_in,
                           const LiftingHydroOptions& options, HydroelasticMatrices* out);

/// A lumped (diagonal) hydrodynamic matrix over the full structural DOFs (3 N_nodes, node-major).
struct LumpedVector {
  Eigen::VectorXd values;            ///< diagonal entries (>= 0) [kg] or [N s/m]
  Eigen::Vector3d total = Eigen::Vector3d::Zero();          ///< r_d^T M r_d per direction (conserved)
  Eigen::Vector3d diagonal_sum = Eigen::Vector3d::Zero();   ///< sum of the consistent diagonal
  int negative_entries = 0;          ///< consistent diagonal entries < 0, set to zero
  double negative_share = 0.0;       ///< |sum of those entries| / sum |diagonal|
  std::array<bool, 3> zeroed{false, false, false};  ///< direction with total <= 0 (all set to 0)
  /// Lumped values summed per direction (equals `total` where the total is positive).
  Eigen::Vector3d LumpedTotals() const;
};

struct LumpedHydro {
  LumpedVector added_mass;  ///< M^Lh [kg]
  LumpedVector damping;     ///< D^Lh [N s/m] (values empty without damping)
  /// ||S C - (S C)^T||_F / ||S C||_F over the elastic panels: asymmetry of the added-mass operator
  /// (collocation), which the lumping and the reduced consistent form symmetrise.
  double asymmetry = 0.0;
  double seconds = 0.0;
};

/// Lumped added mass and damping (paper eqs. 42-44). Never forms the square matrices.
LumpedHydro LumpHydroMatrices(const HydroelasticMatrices& h);

/// Consistent added mass in a reduced basis: X = T Phi (N_panels x m, Phi = m structural shapes on
/// the full DOFs); returns the symmetric part of Phi^T M^h Phi = -rho X^T Sdiag C X [kg].
Eigen::MatrixXd ReducedAddedMass(const HydroelasticMatrices& h, const Eigen::MatrixXd& X);
/// Phi^T D^h Phi = -rho X^T Sdiag (R C X - Bq X) (not symmetrised) [N s/m].
Eigen::MatrixXd ReducedDamping(const HydroelasticMatrices& h, const Eigen::MatrixXd& X);

/// M^h v for a full-DOF vector v (3 N_nodes): -rho T^T Sdiag C T v [N per m/s^2].
Eigen::VectorXd AddedMassTimes(const HydroelasticMatrices& h, const Eigen::VectorXd& v);

}  // namespace hf

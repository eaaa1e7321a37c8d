/// \file time_domain.hpp
/// \brief Time-domain hydroelastic response of the blade in a non-uniform wake (paper eqs. 34,
/// 45-47; docs/theory.md 7.4, 8): the coupled equation of motion with the lumped matrices,
/// \f[ (M + M^{Lh})\ddot u + (C_s + D^{Lh})\dot u + K_{eff}\,u = F(t) + F_c, \f]
/// M^Lh, D^Lh the lumped added mass and hydrodynamic damping (hydro_matrices.hpp), K_eff the
/// rotating stiffness with the mean-load prestress (rotation.hpp), F(t) the rigid-blade load of the
/// unsteady BEM (one revolution, periodic, moved to the nodes by the consistent transfer, not the
/// paper's corner average), F_c the centrifugal load, C_s an optional Rayleigh structural damping
/// in place of the paper's D of eq. 10 (its mass-proportional part a M is that D with
/// d = a rho_s). Integrated by HHT-alpha with the BEM step (or `substeps` HHT steps per BEM step,
/// the load interpolated linearly and periodically).
///
/// Periodic state: the undamped wet modes would carry a start-up transient for ever, so the run
/// starts from the periodic solution of the same equations computed harmonic by harmonic by mode
/// acceleration (the exact quasi-static K_eff^-1 F_k plus the dynamic correction of the lowest
/// start_modes wet modes with their modal damping), which HHT then keeps to its discretisation
/// error (the higher modes, the only ones the start leaves out, have omega dt >> 1 on the BEM step
/// and are damped by HHT-alpha); revolutions are repeated
/// until the tip displacement of two revolutions differs by less than periodic_tolerance (relative
/// to its range), else kNotConverged with the last change.
/// Hydroelastic force (eq. 46): f = -M^Lh u_tt - D^Lh u_t, total load F + f (eq. 47); their
/// resultants are reported with the rigid-blade one.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/coupling/coupling_options.hpp"

namespace hf {

struct TimeDomainResult {
  Status status;
  int steps_per_revolution = 0, revolutions = 0;
  double periodic_change = 0.0;
  Eigen::MatrixXd tip_displacement;   ///< steps x 3: u, v, w of the tip node (blade frame) [m]
  Eigen::VectorXd max_principal;      ///< steps: max over nodes of the max principal stress [Pa]
  Eigen::VectorXd max_von_mises;      ///< steps [Pa]
  Eigen::MatrixXd rigid_load;         ///< steps x 3: resultant of F(t) (blade frame) [N]
  Eigen::MatrixXd hydroelastic_load;  ///< steps x 3: resultant of f = -M^Lh a - D^Lh v [N]
  Eigen::MatrixXd rigid_moment, hydroelastic_moment;  ///< steps x 3, about the origin [N m]
  std::vector<Eigen::VectorXd> displacement;  ///< full DOFs per step of the last revolution [m]
  double seconds = 0.0;
  double seconds_start = 0.0, seconds_stress = 0.0;  ///< harmonic start, stress recovery [s]
  int start_harmonics = 0;                             ///< shaft orders solved for the start
};

/// \param loads one revolution of nodal loads on the free DOFs, F(t_s) + F_c, s = 0..N-1, at
///        t_s = s dt [N] (periodic: F(t_N) = F(t_0)).
/// \param m_lumped, d_lumped full-DOF lumped added mass [kg] and damping [N s/m] (3 N_nodes).
/// \param tip_node structural node whose displacement is reported.
TimeDomainResult RunTimeDomain(const Assembler& as, const SparseMatrix& K_eff, const SparseMatrix& M,
                               const Eigen::VectorXd& m_lumped, const Eigen::VectorXd& d_lumped,
                               const std::vector<Eigen::VectorXd>& loads, double dt, int tip_node,
                               const TimeDomainOptions& options);

}  // namespace hf

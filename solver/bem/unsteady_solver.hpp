/// \file unsteady_solver.hpp
/// \brief Unsteady Morino panel method of a propeller in a non-uniform effective wake by the
/// key-blade method (docs/theory.md 3; Kinnas & Hsin 1992; paper (Young 2007) sect. 2.5.5,
/// without cavitation).
///
/// Time: constant blade-angle step dtheta (N_rev = 360 / dtheta steps per revolution, N_b =
/// N_rev / Z an integer), dt = dtheta / omega. The key blade's unknowns at step n are phi^n (blade,
/// caps, hub sector) and the potential jumps Delta phi^n_m shed at the trailing edge of each strip.
/// Blade b (the key blade turned by 2 pi b / Z against the rotation) carries what the key blade had
/// when it was where blade b is: phi_b^n = phi^{n - b N_b}. Wake panels have the angular length
/// dtheta; panel age a of blade b carries the jump its blade shed a steps ago (Kelvin: convection
/// along the helical wake without change, paper eq. 14), i.e. the key blade's
/// Delta phi^{n - a - b N_b}. So, with every wake panel folded into the column (strip m, lag
/// d = (a + b N_b) mod N_rev), the discrete integral equation (paper eq. 20) reads
/// \f[ (2\pi I - D^0)\phi^n = -\sum_b S^b\sigma^{n - bN_b} + \sum_{b \ge 1} D^b \phi^{n - bN_b}
///     + \sum_m \sum_{d} \bar W_{m,d}\,\Delta\phi_m^{n-d}, \f]
/// D^b, S^b the influence of blade b's panels on the key blade's collocation points, and
/// sigma = -V_in.n (eq. 16). Histories are
/// kept for one revolution and used modulo N_rev, which is exact once the flow is periodic and is
/// the usual fixed-point iteration over revolutions before that (the d = 0 columns, the current
/// shed jump and the wake one or more revolutions old at the same phase, are implicit). The run
/// starts from the steady solution in the circumferentially averaged inflow (all histories set to
/// it: "the first revolution takes the steady solution") and repeats revolutions until the key
/// blade's K_T changes by less than periodic_tolerance at every step between two revolutions.
///
/// Kutta condition at every step: Morino (paper eq. 15: Delta phi = phi(back TE) - phi(face TE);
/// MorinoKutta, morino_operator.hpp) or the iterative pressure Kutta condition (PressureKutta,
/// pressure_kutta.hpp: Newton on the TE pressure jump, Jacobian by perturbation, kept from step to
/// step and refreshed when the residual falls by less than half; partial pivoting). Pressure
/// (Bernoulli in the blade-fixed frame, paper eq. 8, docs/theory.md 2.7, no gravity):
/// C_p = (|V_in|^2 - |q|^2 - 2 dphi/dt) / (n D)^2, dphi/dt at a fixed blade point by second-order
/// backward differences (3 phi^n - 4 phi^{n-1} + phi^{n-2}) / (2 dt), where the paper uses a
/// moving least-squares recovery. Forces as the steady solver (forces.hpp: pressure + constant-C_f
/// friction on the blade surface panels). The wake geometry is the steady helix of the mesh.
///
/// Inflow in the blade frame (paper eq. 1): V_in = V_w(x, psi_n) - Omega x x, Omega = -omega e_x,
/// V_w from the WakeField at the reference speed V_ref = J n D (so J is the advance ratio of the
/// wake's reference speed; for the uniform wake it is the open-water J); psi_n = psi_0 + n dtheta
/// is the key blade's ship angle (from top dead centre in the direction of rotation).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/propeller_influence.hpp"
#include "solver/bem/steady_solver.hpp"
#include "parametrization/flow/wake_field.hpp"

namespace hf {

/// One revolution of the periodic solution, step by step (index s: key blade at psi_0 + s dtheta).
struct UnsteadyResult {
  Status status;
  int steps_per_revolution = 0, blades = 0;
  std::vector<double> angle_deg;        ///< key blade ship angle psi at each step [deg]
  /// Key blade forces and moments (about the origin) in the ship-fixed frame (x downstream, y up at
  /// psi = 0, z = x cross y), non-dimensional: K_Fx, K_Fy, K_Fz = F / (rho n^2 D^4), K_Mx, K_My,
  /// K_Mz = M / (rho n^2 D^5); steps x 6; friction included.
  Eigen::MatrixXd blade;
  Eigen::MatrixXd total;                ///< the same summed over the Z blades (bearing forces), steps x 6
  Eigen::VectorXd kt_blade, kq_blade;   ///< key blade K_T = -K_Fx, K_Q = K_Mx (per blade)
  Eigen::VectorXd kt_total, kq_total;   ///< all blades
  Eigen::VectorXd kutta_residual;       ///< max |Delta C_p| at the TE per step
  Eigen::VectorXi kutta_iterations;
  std::vector<double> revolution_change;  ///< per revolution after the first: max_n |Delta K_T|
  int revolutions = 0;
  double mean_kt = 0, mean_kq = 0;        ///< all blades, revolution mean
  /// keep_fields: per step, phi and C_p per unknown and the panel force vectors [N at n = 10 rev/s,
  /// rho of the options] of the key blade in the blade frame.
  std::vector<Eigen::VectorXd> phi, cp;
  std::vector<std::vector<Vec3>> panel_force;
  double seconds_setup = 0, seconds_steps = 0;
  int total_steps = 0;
};

/// A blade-frame vector in the ship-fixed frame for the key blade at ship angle psi (from top
/// dead centre in the direction of rotation: the blade frame's +y axis is (0, cos psi, -sin psi)).
Vec3 ToShipFrame(const Vec3& v, double psi);

/// Harmonic amplitudes |F_k| = |(2/N) sum_j F_j e^{-i k theta_j}| (k >= 1) and the mean (k = 0) of
/// one revolution of equally spaced samples, k = 0..k_max.
Eigen::VectorXd HarmonicAmplitudes(const Eigen::VectorXd& samples, int k_max);

class UnsteadyPropellerSolver {
 public:
  /// Influence matrices of the mesh (blades, hub sectors, wake panels of angular length
  /// options.step_deg, checked), LU of 2 pi I - D^0. `mesh` is referenced, must outlive this.
  UnsteadyPropellerSolver(const PanelMesh& mesh, double diameter, const UnsteadyOptions& options);
  const Status& status() const { return status_; }
  const KeyBladeLayout& layout() const { return layout_; }
  int size() const { return layout_.size(); }
  const std::vector<Vec3>& points() const { return points_; }
  double setup_seconds() const { return setup_seconds_; }

  /// Runs revolutions at advance ratio J in `wake` to a periodic state (or max_revolutions: status
  /// kNotConverged with the last change, the last revolution's values kept).
  UnsteadyResult Solve(double J, const WakeField& wake) const;

 private:
  class Run;  ///< one Solve's histories and time steps (unsteady_solver.cpp)
  const PanelMesh* mesh_;
  double diameter_;
  UnsteadyOptions o_;
  KeyBladeLayout layout_;
  std::vector<Vec3> points_;
  int z_ = 0, nrev_ = 0, nb_ = 0;
  std::vector<Eigen::MatrixXd> dipole_;  ///< D^b, b = 0..Z-1 (D^0 only until factored)
  std::vector<Eigen::MatrixXd> source_;  ///< S^b
  Eigen::MatrixXd wake_;                 ///< bar W, N x (Ns N_rev), column m N_rev + d
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;  ///< 2 pi I - D^0
  Eigen::MatrixXd cw_;                   ///< A^-1 bar W_{., d = 0}, N x Ns
  Status status_;
  double setup_seconds_ = 0;
};

}  // namespace hf

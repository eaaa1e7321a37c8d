/// \file steady_solver.hpp
/// \brief Steady Morino panel method for a lifting body with a trailing wake (propeller by the
/// key-blade method, or a wing with Z = 1): docs/theory.md 2.1-2.8; the rigid-blade problem of
/// the paper (Young 2007, sect. 2.5) without cavitation.
///
/// Discrete BIE on the key blade (paper eq. 13, discretised as eqs. 20-21; unknowns phi_u,
/// sigma_u = -V_in.n_u known from the kinematic condition, eq. 16):
/// \f[ \sum_j (2\pi\delta_{ij} - D_{ij})\phi_j = -\sum_j S_{ij}\sigma_j + \sum_m W_{im}\Delta\phi_m. \f]
/// Every wake panel of strip m carries the same jump Delta phi_m (eq. 14 with a steady TE value).
/// A = 2 pi I - D is factored once per geometry (FactorMorinoOperator, morino_operator.hpp:
/// single-threaded partial-pivoting LU, docs/conventions.md 9.7), together with C = A^-1 W (Ns
/// extra right-hand sides). For a given inflow, phi0 = A^-1(-S sigma) and phi(Delta phi) = phi0 +
/// C Delta phi, so both Kutta conditions reuse the one LU:
/// - Morino (paper eq. 15; MorinoKutta, morino_operator.hpp): Delta phi_m = phi(back TE panel of m)
///   - phi(face TE panel of m) =: (K phi)_m, i.e. (I - K C) Delta phi = K phi0 (an Ns x Ns system,
///   full pivoting); algebraically identical to substituting the condition into the N x N system
///   (Woodbury).
/// - Iterative pressure Kutta (docs/theory.md 2.5, Kinnas & Hsin 1992; the default, where the
///   paper states Morino's eq. 15; PressureKutta, pressure_kutta.hpp): Newton on
///   R_m = C_p(back TE panel) - C_p(face TE panel), Jacobian by perturbing each Delta phi_n (cheap:
///   phi + h C_n, no new solve), recomputed at every iteration and factored with full pivoting,
///   started from the Morino solution, with a halving line search; stops at max |R_m| <
///   tolerance, else kNotConverged (last finite iterate kept).
/// Pressure (docs/theory.md 2.7; paper eq. 8 without dphi/dt, the steady form of eq. 5; no
/// hydrostatic term): C_p = (|V_in|^2 - |q|^2) / V_ref^2, p - p0 = rho V_ref^2 C_p / 2,
/// V_ref = n D for a propeller (C_p on n^2 D^2). Forces (docs/theory.md 2.8, forces.hpp; the
/// panel-wise resultant of paper eq. 11, plus a friction term the inviscid paper does not have):
/// F_i = -(p_i - p0) S_i n_i + (rho/2) C_f |q_i|^2 S_i q_i/|q_i| on the key blade's surface panels
/// (caps left out: their normals are radial for a propeller, and they are a few thin panels),
/// moments about the origin.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/bem_options.hpp"
#include "solver/bem/pressure_kutta.hpp"
#include "solver/bem/propeller_influence.hpp"

namespace hf {

/// Flow solution on the key blade.
struct SteadyFlow {
  Status status;
  Eigen::VectorXd phi;          ///< perturbation potential per unknown [m^2/s]
  Eigen::VectorXd sigma;        ///< source strength dphi/dn = -V_in.n [m/s]
  Eigen::VectorXd delta_phi;    ///< potential jump per wake strip, back minus face [m^2/s]
  std::vector<Vec3> velocity;   ///< total velocity relative to the blade per unknown [m/s]
  Eigen::VectorXd cp;           ///< (|V_in|^2 - |q|^2)/V_ref^2 per unknown (caps/hub: no perturbation)
  Eigen::VectorXd te_cp_jump;   ///< C_p(back TE) - C_p(face TE) per strip
  int kutta_iterations = 0;     ///< Newton iterations done (0 for Morino)
  double kutta_residual = 0.0;  ///< max |te_cp_jump|
  Vec3 force_inviscid = Vec3::Zero();   ///< key-blade pressure force [N]
  Vec3 moment_inviscid = Vec3::Zero();  ///< its moment about the origin [N m]
  Vec3 force_viscous = Vec3::Zero();    ///< pressure + friction [N]
  Vec3 moment_viscous = Vec3::Zero();   ///< [N m]
  /// Per unknown: pressure force -(p - p0) S n and friction force (rho/2) C_f |q| q S of the key
  /// blade's surface panels [N] (zero on caps and hub, which the force integration leaves out).
  std::vector<Vec3> panel_force_pressure, panel_force_friction;
};

/// Factored key-blade system of one geometry (reused for any inflow / advance ratio).
class SteadyLiftingSolver {
 public:
  /// Layout, influence matrices (OpenMP rows), LU of A and C = A^-1 W. Failures -> status().
  /// `mesh` is referenced, not copied: it must outlive the solver.
  explicit SteadyLiftingSolver(const PanelMesh& mesh);

  const Status& status() const { return status_; }
  const KeyBladeLayout& layout() const { return layout_; }
  const KeyBladeMatrices& matrices() const { return matrices_; }
  const PanelMesh& mesh() const { return *mesh_; }
  int size() const { return layout_.size(); }
  /// LU of A = 2 pi I - D (single-threaded solves: call with Eigen::setNbThreads(1) on two cores).
  const Eigen::PartialPivLU<Eigen::MatrixXd>& lu() const { return lu_; }
  /// A^-1 W (N x Ns): potential per unit wake-strip jump.
  const Eigen::MatrixXd& wake_response() const { return c_; }
  double assembly_seconds() const { return assembly_seconds_; }
  double factor_seconds() const { return factor_seconds_; }

  /// Solves for the inflow v_in (at matrices().points, blade-fixed frame) with reference speed
  /// v_ref [m/s] for C_p. Returns (and stores in flow->status) the outcome.
  Status Solve(const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
               SteadyFlow* flow) const;

  /// The kinematic condition sigma = -V_in.n per unknown (paper eq. 16) and the explicit potential
  /// phi^0 = A^-1(-S sigma) (no wake jump). kInvalidInput for a wrong size or a non-finite inflow.
  Status ExplicitPotential(const std::vector<Vec3>& v_in, Eigen::VectorXd* sigma, Eigen::VectorXd* phi0) const;
  /// The Kutta condition of `options` for the affine potential phi = phi0 + c Delta phi (Morino,
  /// then the pressure Kutta iteration from it): fills flow->phi, delta_phi, velocity, cp,
  /// te_cp_jump, kutta_iterations, kutta_residual and flow->status. Solve calls it with
  /// c = wake_response(); the cavity solver (steady_cavity.hpp) with the cavity's own c, and its
  /// own pressure-Kutta iteration `kutta` (whose Jacobian then carries over between the cavity's
  /// planforms; nullptr: a new iteration with a new Jacobian at every Newton step).
  Status SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c, const std::vector<Vec3>& v_in,
                    double v_ref, const SteadyOptions& options, SteadyFlow* flow,
                    PressureKutta* kutta = nullptr) const;
  /// The pressure-Kutta options SolveKutta uses for `options` at reference speed v_ref.
  static PressureKuttaOptions KuttaOptions(const SteadyOptions& options, double v_ref);
  /// Panel forces and resultants of flow->cp and flow->velocity (forces.hpp) into *flow;
  /// `cavity_fraction` (per unknown, optional) removes the friction under a sheet cavity.
  void IntegrateForces(double v_ref, const SteadyOptions& options, SteadyFlow* flow,
                       const Eigen::VectorXd* cavity_fraction = nullptr) const;

 private:
  void Evaluate(const Eigen::VectorXd& phi, const std::vector<Vec3>& v_in, double v_ref,
                SteadyFlow* flow, Status* st) const;
  const PanelMesh* mesh_;
  KeyBladeLayout layout_;
  KeyBladeMatrices matrices_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::MatrixXd c_;  ///< A^-1 W, N x Ns
  Status status_;
  double assembly_seconds_ = 0, factor_seconds_ = 0;
};

/// Open-water result at one advance ratio (all Z blades).
struct OpenWaterPoint {
  double J = 0;
  double kt = 0, kq = 0, eta = 0;                   ///< friction-corrected
  double kt_inviscid = 0, kq_inviscid = 0, eta_inviscid = 0;
  SteadyFlow flow;
  Status status;
};

/// Propeller in uniform axial inflow V_A e_x, rotating with Omega = -omega e_x
/// (docs/conventions.md 2): V_in = V_A e_x - Omega x x (paper eq. 1 with a uniform wake).
/// K_T = T/(rho n^2 D^4) with T = -Z F_x (thrust upstream), K_Q = Q/(rho n^2 D^5) with
/// Q = Z M_x (positive when it opposes the rotation), eta0 = J K_T/(2 pi K_Q).
class SteadyPropellerSolver {
 public:
  /// \param mesh Z blades with wakes (BuildPanelMesh); \param diameter D [m]
  SteadyPropellerSolver(const PanelMesh& mesh, double diameter);
  const Status& status() const { return solver_.status(); }
  const SteadyLiftingSolver& lifting() const { return solver_; }
  /// Solves at advance ratio J > 0 (n = 10 rev/s internally; coefficients do not depend on n).
  Status Solve(double J, const SteadyOptions& options, OpenWaterPoint* point) const;
  /// The inflow V_in = V_A e_x - Omega x x at the collocation points for advance ratio J, and the
  /// reference speed n D [m/s] (n = kSolverRps internally).
  std::vector<Vec3> Inflow(double J, double* v_ref) const;
  /// The same inflow V_A e_x - Omega x x [m/s] at any blade-fixed points [m] (e.g. wake cells).
  std::vector<Vec3> InflowAt(double J, const std::vector<Vec3>& points) const;
  /// K_T, K_Q and eta (inviscid and friction-corrected) of point->flow into *point.
  void Coefficients(double rho, OpenWaterPoint* point) const;
  double diameter() const { return diameter_; }

 private:
  SteadyLiftingSolver solver_;
  double diameter_;
  int blades_;
};

}  // namespace hf

/// \file foil2d.hpp
/// \brief Two-dimensional potential-based (Morino) panel method for a foil section: the 2-D form of
/// the key-blade method (docs/theory.md 2.1 and 4.7), used to validate the sheet cavity
/// (cavity_solver.hpp) against the 2-D references before the propeller.
///
/// Geometry: a section of unit chord (SectionShape with t0/c, f0/c) paneled by K = 2 n flat panels
/// with cosine spacing on each side, ring order k = 0..K-1 from the face TE round the LE to the back
/// TE (the 3-D grid's ring order), normals into the fluid. Inflow U (cos alpha, sin alpha).
/// Discrete Green's formula with G = -ln r (the 2-D analogue of 1/r; unknown phi, known
/// sigma = -V_in.n):
/// \f[ \pi\phi_i - \sum_j D_{ij}\phi_j = -\sum_j S_{ij}\sigma_j + W_i\,\Delta\phi, \f]
/// D_ij = int_j (P_i - q).n_j / |P_i - q|^2 ds (the angle panel j subtends at P_i; principal value
/// 0 on the diagonal), S_ij = -int_j ln |P_i - q| ds (closed form), W_i = the angle the straight
/// semi-infinite wake from the TE along the inflow subtends (normal towards the back, so Delta phi =
/// phi+ - phi- = back minus face). Morino Kutta condition Delta phi = phi_{K-1} - phi_0 (paper
/// eq. 15; in 2-D the TE panels pair exactly, so it leaves no pressure jump worth an iteration).
/// Velocity: q = (V_in.s + dphi/ds) s on each panel, dphi/ds from the quadratic through the
/// neighbours along the ring (one-sided at the TE), as in 3-D (surface_velocity.hpp);
/// C_p = 1 - |q|^2/U^2. Lift C_L = -sum C_p n.e_L L_j (e_L normal to the inflow), per unit span.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/geometry/section.hpp"
#include "solver/bem/cavity_host.hpp"

namespace hf {

/// Flow on the foil: per panel in ring order.
struct Foil2dFlow {
  Status status;
  Eigen::VectorXd phi, sigma, cp;
  std::vector<Vec3> velocity;  ///< total surface velocity [m/s] (z = 0)
  double delta_phi = 0;        ///< wake jump [m^2/s]
  double cl = 0, cd = 0;       ///< pressure lift and drag per unit span on U^2/2 x chord [-]
};

class Foil2dSolver : public CavityHost {
 public:
  /// \param per_side panels on each side (>= 4); \param alpha angle of attack [rad]; \param speed U [m/s]
  Foil2dSolver(const SectionShape& shape, double thickness_ratio, double camber_ratio, int per_side,
               double alpha, double speed = 1.0);
  /// A foil from its nodes in ring order (face TE -> LE -> back TE, the TE node repeated at both
  /// ends), node `le_edge` the leading edge: e.g. a foil with a cavity surface laid on it.
  Foil2dSolver(const std::vector<Vec2>& nodes, int le_edge, double alpha, double speed = 1.0);
  const Status& status() const { return status_; }
  int size() const override { return static_cast<int>(nodes_.size()) - 1; }
  const std::vector<Vec2>& nodes() const { return nodes_; }
  const std::vector<Vec3>& inflow() const { return v_in_; }
  double speed() const { return speed_; }
  /// sigma = -V_in.n per panel.
  const Eigen::VectorXd& wetted_source() const { return sigma_wet_; }
  /// phi^0 = A^-1 (-S sigma) (no wake jump).
  const Eigen::VectorXd& explicit_potential() const { return phi0_; }
  /// Fully wetted solution.
  Foil2dFlow SolveWetted() const;
  /// Velocity, C_p and forces of a potential (sigma known: the tangential part only).
  void Evaluate(const Eigen::VectorXd& phi, Foil2dFlow* flow) const;
  /// Lift and drag coefficients of a C_p distribution.
  void Forces(const Eigen::VectorXd& cp, double* cl, double* cd) const;

  // CavityHost
  const CavitySurface& cavity_surface() const override { return surface_; }
  const Eigen::MatrixXd& wake_response() const override { return c_; }
  Eigen::MatrixXd SourceResponse(const std::vector<int>& unknowns) const override;
  CavityKuttaSolution SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c) const override;
  /// Wake cells on the straight wake line from the TE along the inflow (foil2d_wake.cpp): the first
  /// as long as the back TE panel, each next 1.15 times longer up to the longest body panel, to
  /// wake_extent() chords behind the TE.
  const CavityWake* cavity_wake() const override { return wake_.size() > 0 ? &wake_ : nullptr; }
  const CavityWakeMatrices* wake_matrices() const override;
  std::vector<Vec3> WakeInflow() const override;
  /// Length of the wake cells behind the TE [chords] (default 4); re-cuts the cells.
  void set_wake_extent(double chords);
  double wake_extent() const { return wake_extent_; }

 private:
  void Build(int le_edge);
  void BuildWakeCells();
  std::vector<Vec2> nodes_;
  std::vector<Vec3> v_in_;
  Eigen::MatrixXd source_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::MatrixXd c_;
  Eigen::VectorXd sigma_wet_, phi0_;
  std::vector<double> gap_;  ///< arclength between consecutive control points
  CavitySurface surface_;
  CavityWake wake_;
  std::vector<Vec2> wake_nodes_;  ///< cell ends on the wake line, TE first
  mutable std::unique_ptr<CavityWakeMatrices> wake_m_;
  double wake_extent_ = 4.0;
  double alpha_, speed_;
  Status status_;
};

}  // namespace hf

/// \file cavity_solver.hpp
/// \brief Steady sheet cavity on a lifting surface: partial and supercavities on the back and the
/// face, with their extent and thickness part of the solution (paper
/// (Young 2007) sect. 2.5.2-2.5.4; docs/theory.md 4). One unit for the 2-D foil and the 3-D key
/// blade: it works on any CavityHost (cavity_host.hpp).
///
/// Per chordwise strip m and side (back / face), with xi the arclength downstream of the detachment
/// line (the LE), t the downstream panel tangent, v the spanwise tangent, cos theta = t.v:
/// - Dynamic condition (p = p_v on the cavity; paper eq. 8 with the cavity pressure): the cavity
///   speed q_c^2 = sigma V_ref^2 + |V_in|^2, and with w the unit in-plane normal to t (w = (v - (v.t) t)
///   normalised: the grid's non-orthogonality is taken out, so nearly parallel grid lines do not
///   divide by sin^2 theta), the total speed along t is sqrt(q_c^2 - q_w^2):
///   \f[ \partial\phi/\partial\xi = -V_{in}\cdot t + \sqrt{q_c^2 - q_w^2}, \f]
///   the cross-flow q_w = q.w lagged from the previous iteration (halved, then dropped where
///   q_w^2 >= q_c^2; zero in 2-D); integrated by the trapezoidal rule from xi = 0 (the slope there
///   extrapolated linearly from the first two cavity panels): phi_i = phi_0 + psi_i. phi_0, the
///   potential at detachment, is the quadratic extrapolation of the three wetted panels ahead
///   (across the LE) and enters as coefficients on their unknowns (Fine & Kinnas 1993).
/// - Kinematic condition (the cavity surface is a stream surface; Kinnas & Fine 1992, Young &
///   Kinnas 2001), thickness h normal to the surface, marched from h(0) = 0 over the panel edges,
///   in the orthonormal in-plane frame (t, w): V_t dh/dxi + q_w dh/dw = V_n, V_n = sigma_cavity -
///   sigma_wet = delta (the extra source of the cavity panel), V_t = sqrt(q_c^2 - q_w^2) the speed
///   along t that the dynamic condition imposes (not the difference of the solved potential, whose
///   three-point stencil reaches across the detachment and the cavity end). dh/dw is upwind: from the strip the
///   cross-flow comes from (inboard for q_w > 0, outboard for q_w < 0; its lagged h at the same xi,
///   0 where it is wetted), implicit in h: V_t h' + kappa (h - h_up) = delta, kappa = |q_w| / dw
///   (stable for any kappa).
/// - Closure: h(l_m) = 0 at the cavity end l_m of every strip.
/// Linear system per planform (docs/theory.md 4.2): the wetted panels keep their known source and
/// unknown potential; a cavitating panel has its potential known from the dynamic condition and an
/// unknown extra source delta. With the host's factored A, phi = phi^0 + C Delta phi - G delta
/// (G = A^-1 S on the cavity columns, cached across iterations and calls), so the cavity conditions
/// are a k x k system for the k cavitating panels, M delta = b0 + B1 Delta phi, and
/// phi = phi~0 + C~ Delta phi stays affine in the wake jumps: the host's Kutta condition (pressure
/// Kutta as for the wetted blade) runs unchanged on (phi~0, C~). No N x N matrix is refactored.
/// Lengths: every side's length lies in a cell, a panel e of which the fraction w cavitates. The
/// flow of the cell is the first-order blend of the planform A (every side ending at its edge e)
/// and the planforms B_n (side n one panel longer): x(w) = x_A + sum_n w_n (x_Bn - x_A), exact for
/// one strip, so lengths, forces and volumes are continuous in sigma; its closure r(w) = r_A + D w
/// (D_mn = r_m(B_n) - r_m(A), 1 + active sides planform solves per iteration, no factorisation) is
/// linear in w. Newton solves D w = -r_A; the secant takes each side on its own,
/// w_n <- w_n - r_n(w) / D_nn. A side whose w leaves [0, 1] moves to the cell of a new length: the
/// secant of its last two (length, closure) where the closure falls with the length, else steps of
/// first_step x arclength doubling each time (short cavities whose closure still grows), at most
/// max_step x arclength per iteration. Converged when every side is inside its cell, the planform
/// did not move in the iteration before, and max |h_end| / s < tolerance; a side that the lagged
/// cross-flow sends back and forth over one edge is held on it (edge_held; the lag is then relaxed
/// by 1/2) and accepted there when its closure changes sign across the edge or stays below
/// edge_tolerance. A cavity whose thickness goes negative (its surface would cut into the blade:
/// the detachment belongs further aft, which the detachment search handles; below -2 % of the
/// largest thickness, so that the round-off dip after an LE detachment passes) ends kNotConverged
/// naming the strip. A strip's cavity vanishes when even its one-panel planform closes with h < 0, twice;
/// a cavity that wants to pass the TE continues over the host's wake cells (CavityWake) and closes
/// there (docs/theory.md 4.6: their Green's-formula rows join the cavity system, the thickness
/// marches on over them); without cells, with cavitation.supercavitation off, or beyond the last
/// cell it stops (status kNotConverged naming the strip). Strips whose grid lines are nearly parallel (|t.v| > 0.95, the
/// tip strips of a propeller) stay wetted.
/// Pressure: C_p = -sigma on the cavitating panels (f-weighted on the split panel), from the
/// velocity elsewhere. Linearised placement: the cavity lies on the panels under it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/bem/cavity_host.hpp"
#include "solver/bem/cavity_options.hpp"

namespace hf {

/// The cavity on one side of one strip.
struct CavityStripResult {
  int ring = 0;                  ///< strip index (root to tip)
  Side side = Side::kBack;
  bool active = false;           ///< a cavity on this strip and side
  bool reaches_te = false;       ///< the cavity was stopped at the trailing edge
  bool vanished = false;         ///< wetted pressure below vapour pressure, but the cavity closed with h < 0 however short
  double length = 0;             ///< cavity length along the surface from the detachment [m]
  double length_ratio = 0;       ///< length / side arclength (LE to TE) [-]
  double side_length = 0;        ///< side arclength LE to TE [m]
  double detachment = 0;         ///< arclength from the LE to the detachment [m] (0: at the LE)
  bool supercavitating = false;  ///< the cavity passes the TE and closes on the wake
  double wake_length = 0;        ///< cavity length behind the TE along the wake [m] (0 for a partial cavity)
  int detachment_panels = 0;     ///< panels from the LE to the detachment
  double closure = 0;            ///< h_end / side arclength at the last iteration [-]
  std::vector<double> xi;        ///< panel-edge arclengths from the detachment up to the cavity end [m]
  std::vector<double> thickness; ///< cavity thickness h at those edges [m] (last = closure h_end)
  double max_thickness = 0;      ///< [m]
  double min_thickness = 0;      ///< [m] inside the cavity, h_end excluded (< 0: the surface cuts into the blade)
};

/// Outcome of one cavitating solve.
struct CavitatingFlow {
  Status status;
  int iterations = 0;                ///< planform iterations
  int planform_solves = 0;           ///< mixed solves (iterations + Newton Jacobian columns)
  double residual = 0;               ///< max |h_end| / side arclength at the end
  std::vector<double> history;       ///< residual per iteration
  Eigen::VectorXd phi, sigma, cp, delta_phi;
  std::vector<Vec3> velocity;
  Eigen::VectorXd cavity_fraction;   ///< per unknown: cavitating fraction 0..1
  Eigen::VectorXd thickness;         ///< per unknown: mean cavity thickness over the panel [m]
  std::vector<CavityStripResult> strips;  ///< per ring and side (ring-major, back then face)
  double volume = 0;                 ///< cavity volume [m^3] (2-D: area per unit span [m^2])
  double area = 0;                   ///< cavitating surface [m^2] (2-D: length x unit span)
  double wake_volume = 0;            ///< volume of the supercavities behind the TE [m^3] (2-D: per unit span [m^2])
  Eigen::VectorXd wake_source;       ///< per wake cell (CavityWake): source q [m/s] (empty without cells)
  Eigen::VectorXd wake_fraction;     ///< per wake cell: cavity-covered fraction 0..1
  Eigen::VectorXd wake_thickness;    ///< per wake cell: mean gap between the cavity walls [m]
  int kutta_iterations = 0;
  double kutta_residual = 0;
  int cross_flow_limited = 0;        ///< panels where q_w^2 > q_c^2 forced the lagged cross-flow down
  /// Sides whose cavity end was held on a panel edge (the lagged cross-flow moved the root back and
  /// forth over it): their length is that edge and their closure residual, the first-order blend's
  /// jump across the edge, is not held to the tolerance.
  int edge_held = 0;
  int detachment_passes = 0;         ///< solves of the detachment search (1 with the detachment at the LE)
  /// Findings that do not fail the solve but change what it means: a strip left wetted with the
  /// wetted pressure below vapour pressure aft of the LE (its cavity detaches further aft).
  std::vector<std::string> warnings;
};

/// The cavity unit over one host. Keeps the cached G columns between calls (sigma sweeps).
class CavitySolver {
 public:
  /// `host` is referenced: it must outlive this.
  explicit CavitySolver(const CavityHost& host) : host_(&host) {}

  /// Solves the cavitating flow for the inflow v_in (per unknown) with reference speed v_ref, the
  /// wetted source sigma_wet = -V_in.n and explicit potential phi^0 = A^-1(-S sigma_wet), starting
  /// from the wetted solution `wetted` (its velocity gives the first cross-flow and, with `wetted_cp`,
  /// the extent of the first planform: the run of panels from the LE with -C_p >= sigma - margin).
  Status Solve(const std::vector<Vec3>& v_in, double v_ref, const Eigen::VectorXd& sigma_wet,
               const Eigen::VectorXd& phi_explicit, const CavityKuttaSolution& wetted,
               const Eigen::VectorXd& wetted_cp, const CavityOptions& options, CavitatingFlow* out);

  /// Number of G columns computed so far (each one back-substitution with the host's LU).
  int cached_columns() const { return static_cast<int>(column_of_.size()); }

 private:
  /// The solve with the detachment of side i (ring-major, back then face) offsets[i] panels
  /// downstream of the LE (cavity_solver.cpp), started from the cavity ends first_end[i] (arclength
  /// from the LE; empty or not past the detachment: the start of the options); Solve runs it once (options.detachment =
  /// leading_edge) or inside the detachment search (cavity_detachment.cpp).
  Status SolveAt(const std::vector<Vec3>& v_in, double v_ref, const Eigen::VectorXd& sigma_wet,
                 const Eigen::VectorXd& phi_explicit, const CavityKuttaSolution& wetted,
                 const Eigen::VectorXd& wetted_cp, const CavityOptions& options, const std::vector<int>& offsets,
                 const std::vector<double>& first_end, CavitatingFlow* out);
  const Eigen::MatrixXd& Columns(const std::vector<int>& unknowns, std::vector<int>* index);
  const CavityHost* host_;
  Eigen::MatrixXd g_;                       ///< cached A^-1 S columns
  std::unordered_map<int, int> column_of_;  ///< unknown -> column of g_
};

}  // namespace hf

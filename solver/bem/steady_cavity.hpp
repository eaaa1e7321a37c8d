/// \file steady_cavity.hpp
/// \brief The steady sheet cavity on the key blade (or a wing with Z = 1): the cavity unit
/// (cavity_solver.hpp) on the factored key-blade system of SteadyLiftingSolver (paper (Young
/// 2007) sect. 2.5.2-2.5.4; docs/theory.md 4).
///
/// SteadyCavityHost adapts the key-blade solver: the rings of the cavity unit are the blade strips
/// j (root to tip) in the grid's ring order k = 0..K-1 (face TE -> LE -> back TE, LE edge K/2),
/// arclengths along the ring through the panel centroids between the mid-points of the chordwise
/// edges (the abscissae of the surface velocity, surface_velocity.hpp), tangents tangent_chord /
/// tangent_span of the panel plane; G columns A^-1 S e_u with the solver's LU (one thread);
/// the Kutta condition is the solver's own (Morino, then pressure Kutta) on the cavity's affine map.
/// Reference speed: V_ref = n D for a propeller, so sigma is sigma_n = (p0 - p_v)/(rho n^2 D^2 / 2).
/// Forces: C_p = -sigma on the cavity, no friction under it (forces.hpp).
///
/// Supercavity cells (docs/theory.md 4.6; steady_cavity_wake.cpp): per key-blade strip m, its
/// wake panels of blade 0 in order of age a = 0, 1, ... from the TE, as many as reach a wake
/// arclength of wake_extent x (the strip's back arclength LE -> TE), at least 4 (when the mesh has
/// them), at most the mesh's wake panels per strip. Arclengths as the rings': between the
/// mid-points of the panel's edges of ages a and a + 1 through the corner mean. Cell point = the
/// wake panel's corner mean, tangent = its tangent_chord (increasing age, downstream), span tangent
/// = its tangent_span (increasing strip). The wake normal of these meshes points to the back side
/// (the side of the back TE panel; checked by tests/verification/bem/cavity_wake_test.cpp), so the
/// potential phi+ of the CavityWakeMatrices contract is the back-side one, Delta phi = phi+ - phi-
/// (back minus face, the host's jump) and q = dphi/dn (back) - dphi/dn (face) along that normal.
#pragma once

#include <memory>

#include <vector>

#include "solver/bem/cavity_host.hpp"
#include "solver/bem/cavity_solver.hpp"
#include "solver/bem/steady_solver.hpp"

namespace hf {

class SteadyCavityHost : public CavityHost {
 public:
  /// `solver` is referenced: it must outlive this.
  explicit SteadyCavityHost(const SteadyLiftingSolver& solver);
  /// The inflow (per unknown), reference speed and solver options of the next solves, and the
  /// inflow at the cell points (cavity_wake()->point, blade-fixed frame) [m/s] that WakeInflow
  /// returns: empty = no supercavity for this flow.
  void SetFlow(const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
               std::vector<Vec3> wake_inflow = {});
  /// Extent of the cells: wake arclength / back arclength of the strip [-] (default 2). Call it
  /// before the first wake_matrices() (and before the cavity unit reads cavity_wake()): it rebuilds
  /// the cells and drops matrices already built. kInvalidInput unless finite and > 0.
  Status set_wake_extent(double extent);
  double wake_extent() const { return wake_extent_; }

  int size() const override { return solver_->size(); }
  const CavitySurface& cavity_surface() const override { return surface_; }
  const Eigen::MatrixXd& wake_response() const override { return solver_->wake_response(); }
  Eigen::MatrixXd SourceResponse(const std::vector<int>& unknowns) const override;
  CavityKuttaSolution SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c) const override;
  /// The cells; nullptr without rings, without wake panels or with a wake not numbered as the
  /// meshers number it (age-0 panel on the TE nodes, age a + 1 behind age a).
  const CavityWake* cavity_wake() const override { return wake_.size() > 0 ? &wake_ : nullptr; }
  /// Built on the first call (OpenMP rows; DTMB 4119 with hub, extent 2: 40 x 20, 416 cells,
  /// 0.06 s on two threads, 12 MB; 80 x 40, 1073 cells, 0.8 s, 105 MB; bench_bem_cavity_wake),
  /// kept until set_wake_extent; nullptr without cells or when the solver or the build failed
  /// (wake_status()). The blade copies of a cell (same strip and age on blade k) carry its source.
  /// The body potential per unit cell source is -response e_c (as -G for the body sources).
  const CavityWakeMatrices* wake_matrices() const override;
  /// The wake inflow of the last SetFlow (empty: none given).
  std::vector<Vec3> WakeInflow() const override { return wake_inflow_; }
  /// Per cell: its mesh panel on the key blade (strip and age in the panel's strip and chord_index).
  const std::vector<int>& cell_panels() const { return cell_panel_; }
  /// Outcome of the wake_matrices() build (ok before it), or why there are no cells.
  const Status& wake_status() const { return wake_status_; }

 private:
  void BuildWakeCells();
  Status BuildWakeMatrices(CavityWakeMatrices* out) const;
  const SteadyLiftingSolver* solver_;
  /// The pressure-Kutta iteration of the planform solves of one inflow: its Jacobian carries over
  /// from planform to planform (refreshed when a Newton step lowers the residual by less than 1/2,
  /// the unsteady solver's rule), so a planform solve costs a few surface velocities, not a new
  /// Jacobian of one surface velocity per wake strip.
  mutable std::unique_ptr<PressureKutta> kutta_;
  CavitySurface surface_;
  std::vector<Vec3> v_in_;
  double v_ref_ = 1.0;
  SteadyOptions options_;
  double wake_extent_ = 2.0;
  CavityWake wake_;
  std::vector<int> cell_panel_;   ///< per cell: its mesh panel (blade 0)
  std::vector<int> cell_strip_;   ///< per cell: strip m
  std::vector<int> cell_age_;     ///< per cell: age a
  std::vector<Vec3> wake_inflow_;
  mutable std::unique_ptr<CavityWakeMatrices> wake_matrices_;
  mutable bool wake_built_ = false;
  mutable Status wake_status_;
};

/// A cavitating steady solve: the wetted flow, the cavity, and the cavitating flow with forces.
struct CavitatingSteadyFlow {
  SteadyFlow wetted;     ///< the fully wetted solution (the start of the cavity iteration)
  SteadyFlow flow;       ///< the cavitating flow: phi, sigma, velocity, C_p (= -sigma on the cavity), forces
  CavitatingFlow cavity; ///< extent, thickness, volume, iterations (cavity_solver.hpp)
  double cp_min_wetted = 0;  ///< min C_p of the wetted blade surface (inception: -C_p,min vs sigma)
};

/// The steady cavity of one inflow on `solver`; `cavity` keeps the G columns between calls
/// (a sigma sweep on one geometry), `host` is its host (constructed on `solver`). `wake_inflow`:
/// the inflow at host->cavity_wake()->point (nullptr or empty: no supercavity); a non-empty one
/// of another size gives kInvalidInput.
Status SolveSteadyCavity(const SteadyLiftingSolver& solver, SteadyCavityHost* host, CavitySolver* cavity,
                         const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
                         const CavityOptions& cavity_options, CavitatingSteadyFlow* out,
                         const std::vector<Vec3>* wake_inflow = nullptr);

/// A propeller in uniform inflow with sheet cavitation (K_T, K_Q with the cavity).
class CavitatingPropellerSolver {
 public:
  /// `propeller` is referenced: it must outlive this.
  explicit CavitatingPropellerSolver(const SteadyPropellerSolver& propeller);
  /// Advance ratio J, cavitation number sigma_n = cavity_options.sigma. `wetted` and `cavitating`
  /// get K_T, K_Q, eta without and with the cavity; `cavity` the cavity itself. The host gets the
  /// inflow at its wake cells (SteadyPropellerSolver::InflowAt).
  Status Solve(double J, const SteadyOptions& options, const CavityOptions& cavity_options, OpenWaterPoint* wetted,
               OpenWaterPoint* cavitating, CavitatingFlow* cavity);
  const CavitySolver& cavity_solver() const { return cavity_; }
  /// The key-blade host (e.g. for set_wake_extent before the first Solve).
  SteadyCavityHost& host() { return host_; }
  const SteadyCavityHost& host() const { return host_; }

 private:
  const SteadyPropellerSolver* propeller_;
  SteadyCavityHost host_;
  CavitySolver cavity_;
};

}  // namespace hf

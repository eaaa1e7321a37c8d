/// \file cavity_options.hpp
/// \brief Options of the steady sheet-cavity solution (cavity_solver.hpp), apart from the solver so
/// that a configuration can hold them without the solver's header. The in-class values are the
/// defaults of the case keys cavitation.*.
#pragma once

#include <array>

#include "parametrization/core/enum_table.hpp"

namespace hf {

/// How the cavity length of every strip is found so that the cavity closes (h = 0 at its end):
/// an independent step-limited secant per strip (the PROPCAV practice), or a Newton iteration on
/// all strips together with the Jacobian dh_end,m / dl_n by finite differences.
enum class CavityLengthMethod { kSecant, kNewton };
inline constexpr std::array<EnumName<CavityLengthMethod>, 2> kCavityLengthMethodNames = {{
    {CavityLengthMethod::kSecant, "secant"},
    {CavityLengthMethod::kNewton, "newton"},
}};
constexpr const auto& NameTable(CavityLengthMethod) { return kCavityLengthMethodNames; }

/// Where the cavity detaches on every strip and side: at the leading edge, or found by the search
/// of the smooth-detachment (Villat-Brillouin) conditions: no negative thickness just aft of the
/// detachment and no pressure below vapour pressure on the wetted panels just ahead of it.
enum class CavityDetachment { kLeadingEdge, kSearch };
inline constexpr std::array<EnumName<CavityDetachment>, 2> kCavityDetachmentNames = {{
    {CavityDetachment::kLeadingEdge, "leading_edge"},
    {CavityDetachment::kSearch, "search"},
}};
constexpr const auto& NameTable(CavityDetachment) { return kCavityDetachmentNames; }

/// Options of one cavitating steady solve.
struct CavityOptions {
  double sigma = 1.0;           ///< cavitation number (p0 - p_v)/(rho V_ref^2 / 2) [-] (sigma_n for a propeller)
  bool back = true;             ///< allow cavities on the back (suction side)
  bool face = false;            ///< allow cavities on the face (pressure side)
  int max_iterations = 30;      ///< planform iterations (each: one mixed solve and the closure residuals)
  double tolerance = 1e-4;      ///< converged when max |h_end| / (side arclength) < tolerance [-]
  CavityLengthMethod length_method = CavityLengthMethod::kNewton;  ///< Newton: robust on the 60 x 30 grid where the secant stalls
  double max_step = 0.1;        ///< largest change of a length per iteration / side arclength [-]
  double first_step = 0.02;     ///< the first secant step / side arclength [-]
  double inception_margin = 0.0;///< a strip cavitates when -C_p(wetted) >= sigma - margin somewhere [-]
  /// A cavity end held on a panel edge (the lagged cross-flow moves the root back and forth over
  /// it) is accepted there when its closure changes sign across the edge or |h_end| / s is below
  /// this: the first-order blend of the cell jumps by the strips' cross terms at an edge [-].
  double edge_tolerance = 1e-3;
  /// The thickness of the last cavity panel from the source fitted as b + a / sqrt(l - xi) (the
  /// closure singularity) instead of its control-point value. Off by default: on the 2-D foils it
  /// changes the coarse-grid lengths but converges more slowly to the same length (NACA 16-006,
  /// 4 deg, sigma 1.2: l/c 0.254 -> 0.296 on 100 -> 800 panels per side, against 0.320 converged
  /// without it), and on short 3-D cavities (3-5 panels, the DTMB 4119 at 40 x 20) the fit through
  /// the first panels stalls the secant (docs/validation.md H8).
  bool closure_singularity = false;
  double initial_length = 0.0;  ///< > 0: first length of every allowed side / side arclength (else from the wetted C_p)
  /// Without initial_length, the first length is this times the run of panels from the detachment
  /// where the wetted -C_p >= sigma (at most half the side): a closed cavity reaches well beyond
  /// the wetted low-pressure region (NACA 16-006, 4 deg, sigma 1.2: the run ends at x = 0.027, the
  /// cavity at 0.32), and starting nearer saves iterations (DTMB 4119, 40 x 20, sigma_n 2: 11 -> 8).
  double first_length_factor = 3.0;
  int detachment_offset = 0;    ///< detachment this many panels downstream of the LE on every strip (the search's start)
  CavityDetachment detachment = CavityDetachment::kLeadingEdge;
  int max_detachment_passes = 20;  ///< solves of the detachment search, at most
  /// The search moves a detachment forward only where the wetted panel ahead of it is below the
  /// vapour pressure by more than this fraction of sigma (-C_p > sigma (1 + tol)): on a flat
  /// pressure distribution the discrete condition would otherwise creep forward one panel per
  /// solve by a fraction of a percent of sigma [-].
  double detachment_tolerance = 0.01;
  /// A cavity that reaches the TE continues over the host's wake cells and closes there
  /// (docs/theory.md 4.6); off, it stops at the TE with status not_converged.
  bool supercavitation = true;
  /// Cavities also on the strips whose grid lines are nearly parallel (|t.v| > 0.95: the tip
  /// strips of a propeller, where the chord collapses), with the cross-flow terms dropped on them
  /// (docs/theory.md 4.3); off, those strips stay wetted.
  bool tip_strips = false;
  bool cross_flow = true;       ///< keep the lagged cross-flow in the dynamic condition and dh/dv in the kinematic one
};

}  // namespace hf

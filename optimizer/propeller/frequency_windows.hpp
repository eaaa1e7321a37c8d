/// \file frequency_windows.hpp
/// \brief Frequency-separation constraints in the band form of docs/theory.md 10(a), and mode
/// tracking by MAC.
///
/// Excitations (in shaft orders e, frequency e n): shaft orders k (what one blade sees in the wake)
/// and blade-rate orders k Z (bearing forces, hull pressure). At the starting design each tracked
/// wet mode i is placed between the neighbouring excitations e_b <= f_i / n_design < e_{b+1}; over
/// the rpm range [n_min, n_max] the window is
///   (1 + m) e_b n_max <= f_i <= (1 - m) e_{b+1} n_min,
/// imposed as the two smooth constraints, scaled to O(1) and linear in f_i,
///   g_lo = 1 - f_i / ((1 + m) e_b n_max) <= 0,   g_hi = f_i / ((1 - m) e_{b+1} n_min) - 1 <= 0
/// (g_lo absent below the lowest order, g_hi above the highest one). Separation is relative to the
/// excitation frequency, |f_i - f_e| / f_e >= m, project-wide. The windows are chosen once, from the
/// start, and recorded; a mode that must cross an order needs a new run with new windows.
/// The wet frequencies are those at the design rpm: the prestress changes them over the rpm range
/// by O((n_max^2 - n_min^2) / n^2) of the centrifugal stiffening share, neglected.
///
/// Tracking: the modes of a design are matched to the reference shapes of the start by the largest
/// MAC (TrackModes of solver/fem/rotation.hpp: greedy, each mode used once), so a constraint follows the physical mode when two modes swap
/// order. MAC below `min_mac` is reported as a lost mode.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "optimizer/propeller/design_options.hpp"

namespace hf {


/// The window of one tracked mode.
struct FrequencyWindow {
  int mode = 1;                 ///< 1-based number at the start
  double start_hz = 0;
  int order_below = 0, order_above = 0;  ///< e_b, e_{b+1}; 0 = none
  double lower_hz = 0, upper_hz = 0;     ///< 0 = unbounded side
  bool start_inside = false;             ///< the start satisfies both bounds
};

/// Windows for the tracked modes of the start (frequencies_hz of the start, ascending). Throws
/// hf::InputError naming the mode and both orders when their margin bands overlap (no window, key
/// "margin"), or a tracked mode beyond the computed ones (key "tracked_modes").
std::vector<FrequencyWindow> ChooseWindows(const FrequencyWindowSetup& s, const Eigen::VectorXd& frequencies_hz);

/// Worst separation of one mode from the excitations over the rpm range: min over orders e and
/// n in [n_min, n_max] of |f - e n| / (e n) (0 when f lies inside [e n_min, e n_max]).
struct Separation {
  double relative = 0;
  int order = 0;
};
Separation WorstSeparation(const FrequencyWindowSetup& s, double f_hz);

}  // namespace hf

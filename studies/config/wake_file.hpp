/// \file wake_file.hpp
/// \brief Reads an effective-wake file (key flow.wake_file) into a WakeField
/// (parametrization/flow/wake_field.hpp: angles from top dead centre in the direction of rotation, velocity
/// fractions of the reference speed V_ref = J n D; v_x downstream, v_t in the direction of rotation,
/// v_r outwards).
///
/// Two CSV layouts, told apart by the header ('#' lines are comments):
/// - grid: `r_over_R,angle_deg,v_x[,v_t][,v_r]`, one row per (radius, angle), every radius with the
///   same equally spaced angles over the full circle (0 <= angle < 360; a row at 360 must repeat 0);
/// - harmonics: `r_over_R,component,order,cos,sin`, component one of v_x, v_t, v_r, order k >= 0:
///   v(r, theta) = sum_k cos_k cos(k theta) + sin_k sin(k theta).
/// Errors (ConfigError) name the file, the line and what is wrong: missing columns, non-numeric or
/// non-finite values, values out of range, a missing (radius, angle) pair, unequally spaced or
/// non-periodic angles. The file must be a regular file of at most kMaxTableFileBytes (load.hpp).
///
/// Ranges: r_over_R in [0, kMaxWakeRadius]; v_x, v_t, v_r and the harmonic amplitudes cos, sin in
/// [-kMaxWakeVelocity, kMaxWakeVelocity]; angle_deg in [0, 360]; order an integer in [0, 200].
#pragma once

#include <filesystem>

#include "parametrization/flow/wake_field.hpp"

namespace hf {

/// Largest r/R of a wake table row. Measured nominal wakes are given on 0.2-1.0 R, sometimes to
/// ~1.2 R beyond the tip; 2 leaves a margin and refuses nonsense such as 1e308.
inline constexpr double kMaxWakeRadius = 2.0;
/// Largest magnitude of a wake velocity component or harmonic amplitude [fraction of J n D].
/// Effective wakes have 0 < v_x < ~1.3 and |v_t|, |v_r| < ~0.5 (behind a hull, at the shaft
/// line and near brackets); 10 is a factor ~8 above any of them.
inline constexpr double kMaxWakeVelocity = 10.0;

WakeField ReadWakeFile(const std::filesystem::path& path);

}  // namespace hf

/// \file wake_field.hpp
/// \brief Effective inflow wake in the propeller disc: the q_E of paper eq. 1 (docs/theory.md 3;
/// docs/conventions.md 2: the ship-fixed frame is used only for the inflow wake).
///
/// Ship-fixed frame: x downstream along the shaft (as the blade frame), position angle theta_s in
/// the disc measured from top dead centre (the +y axis of the blade frame at blade angle 0) **in the
/// direction of rotation** (clockwise seen from astern for the right-handed propeller, i.e. towards
/// -z: theta_s = -atan2(z, y), the opposite sense to the paper's theta_s = arctan(z_s / y_s) of
/// eq. 1). Components, as fractions of the reference speed V_ref:
///   v_x  axial, positive downstream (the direction of the inflow),
///   v_t  tangential, positive in the direction of rotation,
///   v_r  radial, positive outwards.
/// Representation: per radius station r/R_i and component, a Fourier series in theta_s,
/// \f[ v(r_i, \theta_s) = a_0 + \sum_{k=1}^{K} (a_k \cos k\theta_s + b_k \sin k\theta_s), \f]
/// periodic and smooth in angle; each coefficient is interpolated in radius by a monotone cubic
/// (PCHIP, no overshoot between stations) and held constant beyond the first and last stations.
/// Sampled wakes (a CSV grid of equally spaced angles) become the trigonometric interpolant of their
/// samples (exact at the samples; K = floor(M / 2) for M angles, the Nyquist term of an even M
/// kept with half weight, cosine only).
/// The effective wake is treated as potential inflow (docs/theory.md 2.7: Bernoulli's
/// p0 + rho |V_in|^2 / 2, paper eqs. 5 and 8, assumes it); its interaction with the propeller's
/// induced flow is not modelled here.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "parametrization/geometry/interpolation.hpp"
#include "parametrization/core/types.hpp"

namespace hf {

/// Fourier coefficients of one component at one radius: a[0..K], b[0..K] (b[0] unused).
struct WakeHarmonics {
  std::vector<double> a, b;
};

class WakeField {
 public:
  /// Uniform axial inflow v_x = 1 (open water).
  static WakeField Uniform();
  /// Harmonic description. r_over_R strictly increasing (>= 1 station); components[c][i] for
  /// c = 0 (v_x), 1 (v_t), 2 (v_r) at station i. \throws hf::InputError (key "r_over_R", or the
  /// component "v_x", "v_t", "v_r") on bad sizes, non-increasing radii or non-finite coefficients.
  static WakeField FromHarmonics(std::vector<double> r_over_R, std::array<std::vector<WakeHarmonics>, 3> components);
  /// Sampled grid: angles_deg equally spaced in [0, 360) (a closing 360 equal to 0 is accepted and
  /// must repeat the values at 0, else "non-periodic"); values[c](i, j) at radius i, angle j.
  /// \throws hf::InputError naming the problem (missing or unequally spaced angles, non-periodic,
  /// non-finite velocity, non-increasing radii; key "angles_deg", "r_over_R" or the component).
  static WakeField FromGrid(std::vector<double> r_over_R, std::vector<double> angles_deg,
                            std::array<Eigen::MatrixXd, 3> values);

  /// Velocity fractions (v_x, v_t, v_r) at r/R and ship angle theta_s [rad].
  Eigen::Vector3d At(double r_over_R, double theta_s) const;
  /// Velocity in the blade-fixed frame [m/s] at blade-frame point x for the key blade at angle psi
  /// (the ship angle of the blade frame's +y axis, in the direction of rotation) and v_ref [m/s]:
  /// the ship angle of x is psi - atan2(z, y); v = v_ref (v_x e_x + v_r e_r - v_t e_theta) with
  /// e_theta = d/d(atan2(z, y)) (against the rotation of a right-handed propeller).
  Vec3 BladeFrameVelocity(const Vec3& x, double psi, double radius, double v_ref) const;
  /// Circumferential mean of v_x at r/R (a_0).
  double MeanAxial(double r_over_R) const;
  /// Volume-mean axial fraction over the disc between r_h/R and 1 (trapezoidal in r, weight r).
  double DiscMeanAxial(double hub_ratio, int points = 200) const;
  int harmonics() const { return max_k_; }

 private:
  std::vector<double> r_;
  std::array<std::vector<WakeHarmonics>, 3> h_;
  int max_k_ = 0;
  /// Radial interpolants of a_k (index 2k) and b_k (2k + 1) per component (3 stations or more).
  std::array<std::vector<MonotoneCubic>, 3> radial_;
  void BuildRadial();
  double Coefficient(int c, bool sine, int k, double r) const;
};

}  // namespace hf

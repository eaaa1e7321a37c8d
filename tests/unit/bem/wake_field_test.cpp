// WakeField (parametrization/flow/wake_field.hpp): the effective inflow wake in the propeller disc.
// Uniform inflow, harmonic description with PCHIP radial interpolation, sampled grids (trigonometric
// interpolation) and their input errors, the ship/blade angle convention and the disc mean.
// Every assertion names its reference and tolerance.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "parametrization/core/error.hpp"
#include "parametrization/flow/wake_field.hpp"

namespace hf {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

WakeHarmonics H(std::vector<double> a, std::vector<double> b = {}) {
  WakeHarmonics h;
  h.a = std::move(a);
  h.b = b.empty() ? std::vector<double>(h.a.size(), 0.0) : std::move(b);
  return h;
}

/// A wake with only v_x given per station (v_t = v_r = 0).
WakeField AxialOnly(const std::vector<double>& r, const std::vector<WakeHarmonics>& vx) {
  std::vector<WakeHarmonics> zero(r.size(), H({0.0}));
  return WakeField::FromHarmonics(r, {vx, zero, zero});
}

/// Runs f, expecting hf::InputError whose message contains `text`.
template <class F>
void ExpectInputError(F f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no hf::InputError (expected '" << text << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message: " << e.what();
  }
}

// ------------------------------------------------------------------------------------------------
TEST(WakeField, UniformIsUnitAxialEverywhereAndAlongExInTheBladeFrame) {
  const WakeField w = WakeField::Uniform();
  for (double r : {0.0, 0.2, 0.55, 1.0, 1.3})
    for (double t : {0.0, 0.7, 2.0, -1.2, 6.0}) {
      const Eigen::Vector3d v = w.At(r, t);
      // Reference: v = (1, 0, 0) by definition; exact (only a_0 = 1 is stored).
      EXPECT_EQ(v[0], 1.0) << r << " " << t;
      EXPECT_EQ(v[1], 0.0) << r << " " << t;
      EXPECT_EQ(v[2], 0.0) << r << " " << t;
    }
  const double radius = 0.15, vref = 2.5;
  for (double th : {0.0, 40.0, 135.0, -100.0})
    for (double psi : {0.0, 12.0, 250.0}) {
      const Vec3 x(0.01, 0.1 * std::cos(th * kDeg), 0.1 * std::sin(th * kDeg));
      const Vec3 v = w.BladeFrameVelocity(x, psi * kDeg, radius, vref);
      // Reference: v_ref e_x; 1e-14 relative (only round-off of the frame vectors).
      EXPECT_NEAR(v.x(), vref, 1e-14 * vref);
      EXPECT_NEAR(v.y(), 0.0, 1e-14 * vref);
      EXPECT_NEAR(v.z(), 0.0, 1e-14 * vref);
    }
  EXPECT_EQ(w.harmonics(), 0);
}

// ------------------------------------------------------------------------------------------------
TEST(WakeField, HarmonicSeriesIsReproducedExactly) {
  // v_x = 1 + 0.2 cos(3 theta) + 0.1 sin(theta) at one station (the same at every radius).
  const WakeField w = AxialOnly({0.5}, {H({1.0, 0.0, 0.0, 0.2}, {0.0, 0.1, 0.0, 0.0})});
  EXPECT_EQ(w.harmonics(), 3);
  for (double r : {0.2, 0.5, 0.9})
    for (double deg : {0.0, 17.0, 60.0, 90.0, 123.4, 200.0, 300.0, 359.0}) {
      const double t = deg * kDeg;
      const double ref = 1.0 + 0.2 * std::cos(3 * t) + 0.1 * std::sin(t);
      // Reference: the series itself; 1e-14 absolute (same arithmetic, values O(1)).
      EXPECT_NEAR(w.At(r, t)[0], ref, 1e-14) << deg;
      EXPECT_EQ(w.At(r, t)[1], 0.0);
      EXPECT_EQ(w.At(r, t)[2], 0.0);
    }
}

TEST(WakeField, RadialPchipIsExactForLinearCoefficientsAndDoesNotOvershoot) {
  // a_3(r) = -0.2 + 0.1 (r - 0.2) (linear, the 3-cycle wake of studies/cases/wakes) on 5 unequal
  // stations, a_0 = 1; PCHIP slopes of linear data equal the secant, so the cubic is the line.
  const std::vector<double> r = {0.2, 0.35, 0.6, 0.8, 1.0};
  std::vector<WakeHarmonics> vx;
  for (double ri : r) vx.push_back(H({1.0, 0.0, 0.0, -0.2 + 0.1 * (ri - 0.2)}));
  const WakeField w = AxialOnly(r, vx);
  for (double ri : {0.21, 0.3, 0.47, 0.6, 0.71, 0.93, 0.999})
    for (double deg : {0.0, 25.0, 120.0}) {
      const double t = deg * kDeg;
      const double ref = 1.0 + (-0.2 + 0.1 * (ri - 0.2)) * std::cos(3 * t);
      // Reference: the linear coefficient; 1e-14 absolute (Hermite cubic of a line, round-off only).
      EXPECT_NEAR(w.At(ri, t)[0], ref, 1e-14) << ri << " " << deg;
    }
  // Monotone step data a_0 = 0, 0, 0.1, 1, 1: PCHIP stays within the data range of each interval
  // and is monotone (Fritsch & Carlson 1980), where a spline would overshoot near 0.8 and undershoot
  // near 0.35.
  const std::vector<double> a0 = {0.0, 0.0, 0.1, 1.0, 1.0};
  std::vector<WakeHarmonics> step;
  for (double v : a0) step.push_back(H({v}));
  const WakeField s = AxialOnly(r, step);
  double prev = -1.0;
  for (int i = 0; i <= 400; ++i) {
    const double ri = 0.2 + 0.8 * i / 400.0;
    const double v = s.MeanAxial(ri);
    // Reference: data range [0, 1] and monotone non-decreasing; 1e-15 slack for round-off.
    EXPECT_GE(v, -1e-15) << ri;
    EXPECT_LE(v, 1.0 + 1e-15) << ri;
    EXPECT_GE(v, prev - 1e-15) << ri;
    prev = v;
  }
  // Flat intervals stay flat (zero slopes at the extrema of the data): exact 0 and 1 there.
  for (double ri : {0.25, 0.3})  // interval [0.2, 0.35], data 0, 0
    EXPECT_NEAR(s.MeanAxial(ri), 0.0, 1e-15) << ri;
  for (double ri : {0.85, 0.95})  // interval [0.8, 1.0], data 1, 1
    EXPECT_NEAR(s.MeanAxial(ri), 1.0, 1e-15) << ri;
  // At the stations the data are reproduced; 1e-15.
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(s.MeanAxial(r[i]), a0[i], 1e-15) << r[i];
}

TEST(WakeField, CoefficientsAreConstantBeyondTheEndStations) {
  const std::vector<double> r = {0.3, 0.6, 0.9};
  const WakeField w = AxialOnly(r, {H({0.7, 0.1}, {0.0, 0.05}), H({0.9, 0.2}, {0.0, 0.0}), H({1.1, 0.3}, {0.0, -0.05})});
  for (double deg : {0.0, 33.0, 210.0}) {
    const double t = deg * kDeg;
    // Reference: the first / last station's series (held constant); exact (same branch, same values).
    const double inner = 0.7 + 0.1 * std::cos(t) + 0.05 * std::sin(t);
    const double outer = 1.1 + 0.3 * std::cos(t) - 0.05 * std::sin(t);
    for (double ri : {0.0, 0.1, 0.3}) EXPECT_NEAR(w.At(ri, t)[0], inner, 1e-15) << ri;
    for (double ri : {0.9, 1.0, 1.5}) EXPECT_NEAR(w.At(ri, t)[0], outer, 1e-15) << ri;
  }
  EXPECT_EQ(w.MeanAxial(0.05), 0.7);  // exact
  EXPECT_EQ(w.MeanAxial(1.2), 1.1);   // exact
}

// ------------------------------------------------------------------------------------------------
/// Grid of M equally spaced angles (optionally with the closing 360) of f(r, theta) for v_x and
/// g(theta) for v_t.
template <class F, class G>
std::array<Eigen::MatrixXd, 3> Sample(const std::vector<double>& r, int m, bool closed, F f, G g,
                                      std::vector<double>* angles) {
  angles->clear();
  for (int j = 0; j < m; ++j) angles->push_back(360.0 * j / m);
  if (closed) angles->push_back(360.0);
  const auto n = static_cast<Eigen::Index>(angles->size());
  std::array<Eigen::MatrixXd, 3> v;
  for (auto& c : v) c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r.size()), n);
  for (std::size_t i = 0; i < r.size(); ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double t = (*angles)[j] * kDeg;
      v[0](static_cast<Eigen::Index>(i), j) = f(r[i], t);
      v[1](static_cast<Eigen::Index>(i), j) = g(t);
    }
  return v;
}

double TrigPoly(double r, double t) {  // degree 5 < M/2 for M = 12 (and = M/2 - 1)
  return (0.8 + 0.2 * r) + 0.3 * std::cos(t) - 0.2 * std::sin(2 * t) + 0.1 * r * std::cos(3 * t) +
         0.07 * std::cos(5 * t) + 0.05 * std::sin(5 * t);
}
double TangentialPoly(double t) { return 0.05 * std::sin(t) - 0.02 * std::cos(4 * t); }

TEST(WakeField, GridOfATrigonometricPolynomialIsReproducedBetweenTheSamples) {
  const std::vector<double> r = {0.2, 0.5, 0.8, 1.0};  // a_0 and a_3 linear in r: PCHIP exact too
  for (bool closed : {false, true}) {
    for (int m : {12, 13}) {  // even (Nyquist term present, zero here) and odd
      std::vector<double> angles;
      const auto v = Sample(r, m, closed, TrigPoly, TangentialPoly, &angles);
      const WakeField w = WakeField::FromGrid(r, angles, v);
      EXPECT_EQ(w.harmonics(), m / 2);
      for (double ri : {0.2, 0.37, 0.5, 0.66, 0.91, 1.0})
        for (double deg : {3.0, 15.0, 44.4, 100.0, 181.0, 271.3, 355.0}) {
          const double t = deg * kDeg;
          const Eigen::Vector3d got = w.At(ri, t);
          // Reference: trigonometric interpolation of M samples is exact for degree < M/2
          // (discrete orthogonality); 1e-12 absolute (DFT round-off of M = 12 or 13 terms).
          EXPECT_NEAR(got[0], TrigPoly(ri, t), 1e-12) << "M " << m << " closed " << closed << " r " << ri << " " << deg;
          EXPECT_NEAR(got[1], TangentialPoly(t), 1e-12) << "M " << m << " " << deg;
          EXPECT_NEAR(got[2], 0.0, 1e-12);
        }
    }
  }
}

TEST(WakeField, GridInputErrorsNameTheProblem) {
  const std::vector<double> r = {0.3, 0.6, 0.9};
  auto grid = [&](const std::vector<double>& angles) {
    std::array<Eigen::MatrixXd, 3> v;
    for (auto& c : v) c = Eigen::MatrixXd::Constant(3, static_cast<Eigen::Index>(angles.size()), 0.0);
    v[0].setConstant(1.0);
    return v;
  };
  // Unequally spaced angles.
  {
    const std::vector<double> a = {0, 90, 200, 270};
    ExpectInputError([&] { WakeField::FromGrid(r, a, grid(a)); }, "equally spaced");
  }
  // A missing angle (0, 90, 270: 180 left out) shows as uneven spacing.
  {
    const std::vector<double> a = {0, 90, 270};
    ExpectInputError([&] { WakeField::FromGrid(r, a, grid(a)); }, "equally spaced");
  }
  // Fewer than 3 angles.
  {
    const std::vector<double> a = {0, 180};
    ExpectInputError([&] { WakeField::FromGrid(r, a, grid(a)); }, "at least 3 angles");
  }
  // Not starting at 0.
  {
    const std::vector<double> a = {10, 130, 250};
    ExpectInputError([&] { WakeField::FromGrid(r, a, grid(a)); }, "start at 0");
  }
  // A closing 360 equal to 0 is accepted ...
  {
    const std::vector<double> a = {0, 90, 180, 270, 360};
    auto v = grid(a);
    for (Eigen::Index j = 0; j < 5; ++j) v[0](1, j) = 1.0 + 0.1 * std::cos(a[j] * kDeg);
    const WakeField w = WakeField::FromGrid(r, a, v);
    // Reference: 1 + 0.1 cos(theta) (degree 1 < 4/2); 1e-12.
    EXPECT_NEAR(w.At(0.6, 45 * kDeg)[0], 1.0 + 0.1 * std::cos(45 * kDeg), 1e-12);
    // ... one differing from 0 deg is not.
    v[0](1, 4) = 1.2;
    ExpectInputError([&] { WakeField::FromGrid(r, a, v); }, "non-periodic");
  }
  // A NaN velocity (in v_t) and an infinite one (in v_r).
  {
    const std::vector<double> a = {0, 120, 240};
    auto v = grid(a);
    v[1](2, 1) = std::numeric_limits<double>::quiet_NaN();
    ExpectInputError([&] { WakeField::FromGrid(r, a, v); }, "not finite");
    v = grid(a);
    v[2](0, 0) = std::numeric_limits<double>::infinity();
    ExpectInputError([&] { WakeField::FromGrid(r, a, v); }, "not finite");
  }
  // Radii not increasing (repeated, and decreasing).
  {
    const std::vector<double> a = {0, 120, 240};
    ExpectInputError([&] { WakeField::FromGrid({0.3, 0.3, 0.9}, a, grid(a)); }, "increase");
    ExpectInputError([&] { WakeField::FromGrid({0.9, 0.6, 0.3}, a, grid(a)); }, "increase");
  }
  // The key names the component or the angles.
  try {
    WakeField::FromGrid(r, {0, 90, 200, 270}, grid({0, 90, 200, 270}));
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "angles_deg");
  }
}

// ------------------------------------------------------------------------------------------------
TEST(WakeField, ShipAngleOfABladeFramePointIsPsiMinusItsAngle) {
  // v_x = 1 + 0.5 cos(theta_s).
  const WakeField w = AxialOnly({0.5}, {H({1.0, 0.5})});
  const double radius = 0.2, vref = 3.0;
  for (double psi : {0.0, 30.0, 90.0, 150.0, 222.0, 333.0}) {
    // Key blade reference line: th = atan2(z, y) = 0 (the +y axis), any radius.
    for (double rr : {0.05, 0.12, 0.2}) {
      const Vec3 v = w.BladeFrameVelocity(Vec3(0.0, rr, 0.0), psi * kDeg, radius, vref);
      // Reference: (1 + 0.5 cos psi) v_ref e_x; 1e-14 relative.
      EXPECT_NEAR(v.x(), (1 + 0.5 * std::cos(psi * kDeg)) * vref, 1e-14 * vref) << psi;
      EXPECT_NEAR(v.y(), 0.0, 1e-14 * vref);
      EXPECT_NEAR(v.z(), 0.0, 1e-14 * vref);
    }
    // A point at th: ship angle psi - th.
    for (double th : {30.0, -75.0, 120.0}) {
      const Vec3 x(0.0, 0.1 * std::cos(th * kDeg), 0.1 * std::sin(th * kDeg));
      const Vec3 v = w.BladeFrameVelocity(x, psi * kDeg, radius, vref);
      // Reference: (1 + 0.5 cos(psi - th)) v_ref; 1e-13 relative (atan2 round-off).
      EXPECT_NEAR(v.x(), (1 + 0.5 * std::cos((psi - th) * kDeg)) * vref, 1e-13 * vref) << psi << " " << th;
    }
  }
  // The point at th = psi sees top dead centre (v_x = 1.5) whatever psi.
  for (double psi : {40.0, 200.0}) {
    const Vec3 x(0.0, 0.1 * std::cos(psi * kDeg), 0.1 * std::sin(psi * kDeg));
    EXPECT_NEAR(w.BladeFrameVelocity(x, psi * kDeg, radius, 1.0).x(), 1.5, 1e-13);  // 1e-13
  }
}

TEST(WakeField, TangentialInflowInTheDirectionOfRotationPointsAlongMinusETheta) {
  // v_t = 1 (direction of rotation), v_x = v_r = 0. DESIGN: the blades move towards -theta
  // (theta = atan2(z, y)), so v = -v_ref e_theta with e_theta = (0, -sin th, cos th).
  std::vector<WakeHarmonics> zero{H({0.0})}, one{H({1.0})};
  const WakeField wt = WakeField::FromHarmonics({0.5}, {zero, one, zero});
  const WakeField wr = WakeField::FromHarmonics({0.5}, {zero, zero, one});
  const double vref = 2.0;
  for (double th : {0.0, 90.0, 45.0, -130.0, 200.0})
    for (double psi : {0.0, 70.0}) {
      const double c = std::cos(th * kDeg), s = std::sin(th * kDeg);
      const Vec3 x(0.03, 0.1 * c, 0.1 * s);
      const Vec3 vt = wt.BladeFrameVelocity(x, psi * kDeg, 0.2, vref);
      // Reference: -v_ref e_theta = v_ref (0, sin th, -cos th); 1e-14 relative.
      EXPECT_NEAR(vt.x(), 0.0, 1e-14 * vref);
      EXPECT_NEAR(vt.y(), vref * s, 1e-14 * vref) << th;
      EXPECT_NEAR(vt.z(), -vref * c, 1e-14 * vref) << th;
      // Radial: v_r = 1 -> v_ref e_r = v_ref (0, cos th, sin th); 1e-14 relative.
      const Vec3 vr = wr.BladeFrameVelocity(x, psi * kDeg, 0.2, vref);
      EXPECT_NEAR(vr.x(), 0.0, 1e-14 * vref);
      EXPECT_NEAR(vr.y(), vref * c, 1e-14 * vref) << th;
      EXPECT_NEAR(vr.z(), vref * s, 1e-14 * vref) << th;
    }
  // At the key blade reference line (th = 0) the tangential inflow is along -z.
  EXPECT_NEAR(wt.BladeFrameVelocity(Vec3(0, 0.1, 0), 0.0, 0.2, 1.0).z(), -1.0, 1e-15);  // 1e-15
}

// ------------------------------------------------------------------------------------------------
TEST(WakeField, DiscMeanAxialOfALinearProfileMatchesTheClosedForm) {
  // a_0(r) = 1 - 0.2 r on 4 stations (PCHIP exact for the line), plus a cos(2 theta) term that
  // must not contribute. Closed form over [h, 1] with weight r:
  //   mean = [ (1 - h^2)/2 - 0.2 (1 - h^3)/3 ] / [ (1 - h^2)/2 ].
  const std::vector<double> r = {0.2, 0.45, 0.7, 1.0};
  std::vector<WakeHarmonics> vx;
  for (double ri : r) vx.push_back(H({1.0 - 0.2 * ri, 0.0, 0.3}));
  const WakeField w = AxialOnly(r, vx);
  for (double h : {0.2, 0.3}) {
    const double exact = ((1 - h * h) / 2 - 0.2 * (1 - h * h * h) / 3) / ((1 - h * h) / 2);
    // Reference: closed form; 1e-4 (trapezoid of a quadratic integrand on 200 intervals: ~1e-6).
    EXPECT_NEAR(w.DiscMeanAxial(h), exact, 1e-4) << h;
    EXPECT_NEAR(w.DiscMeanAxial(h, 2000), exact, 1e-6) << h;  // finer: 1e-6
  }
  // Uniform inflow: exactly 1 (1e-15).
  EXPECT_NEAR(WakeField::Uniform().DiscMeanAxial(0.2), 1.0, 1e-15);
}

}  // namespace
}  // namespace hf

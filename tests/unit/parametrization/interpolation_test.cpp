// Interpolants of parametrization/geometry/interpolation.hpp.
#include "parametrization/geometry/interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hf {
namespace {

TEST(CubicSpline, ReproducesCubicsExactly) {
  // A not-a-knot spline reproduces any cubic polynomial (de Boor, ch. IV): exact to round-off.
  auto f = [](double x) { return 1.0 - 2.0 * x + 0.5 * x * x + 3.0 * x * x * x; };
  auto df = [](double x) { return -2.0 + x + 9.0 * x * x; };
  std::vector<double> x = {0.0, 0.1, 0.35, 0.4, 0.7, 0.9, 1.3}, y;
  for (double v : x) y.push_back(f(v));
  CubicSpline s(x, y);
  for (double v = 0.0; v <= 1.3; v += 0.0137) {
    EXPECT_NEAR(s.Value(v), f(v), 1e-12);
    EXPECT_NEAR(s.Derivative(v), df(v), 1e-11);
  }
}

TEST(CubicSpline, FourAndThreePointCases) {
  // n = 4: the cubic through 4 points; n = 3: the parabola; n = 2: the line.
  auto f = [](double x) { return x * x * x - x; };
  CubicSpline s4({0, 1, 2, 4}, {f(0), f(1), f(2), f(4)});
  EXPECT_NEAR(s4.Value(3.0), f(3.0), 1e-12);
  CubicSpline s3({0, 1, 3}, {0, 1, 9});  // x^2
  EXPECT_NEAR(s3.Value(2.0), 4.0, 1e-12);
  CubicSpline s2({0, 2}, {1, 5});
  EXPECT_NEAR(s2.Value(0.5), 2.0, 1e-14);
}

TEST(CubicSpline, FourthOrderConvergenceOnSine) {
  // Interpolation error of a C2 cubic spline is O(h^4): the observed order between two grids
  // must be 4 +/- 0.3.
  auto err = [](int n) {
    std::vector<double> x, y;
    for (int i = 0; i <= n; ++i) {
      x.push_back(3.0 * i / n);
      y.push_back(std::sin(x.back()));
    }
    CubicSpline s(x, y);
    double e = 0;
    for (int k = 0; k <= 3000; ++k) e = std::max(e, std::abs(s.Value(k * 1e-3) - std::sin(k * 1e-3)));
    return e;
  };
  const double order = std::log2(err(40) / err(80));
  EXPECT_NEAR(order, 4.0, 0.3);
}

TEST(MonotoneCubic, NoOvershootAndExtremaKept) {
  // PCHIP (Fritsch-Carlson): the interpolant stays within each interval's data range and a data
  // maximum remains the maximum (used so that t/t0 peaks at exactly 1 at x = 0.45).
  std::vector<double> x = {0, 0.1, 0.2, 0.45, 0.6, 1.0}, y = {0, 0.6, 0.8, 1.0, 0.9, 0.05};
  MonotoneCubic m(x, y);
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    for (int k = 0; k <= 100; ++k) {
      const double v = x[i] + (x[i + 1] - x[i]) * k / 100.0, f = m.Value(v);
      EXPECT_GE(f, std::min(y[i], y[i + 1]) - 1e-15);
      EXPECT_LE(f, std::max(y[i], y[i + 1]) + 1e-15);
    }
  EXPECT_DOUBLE_EQ(m.Value(0.45), 1.0);
  EXPECT_EQ(m.Derivative(0.45), 0.0);
  // derivative against central differences (h = 1e-6)
  for (double v : {0.05, 0.3, 0.77}) EXPECT_NEAR(m.Derivative(v), (m.Value(v + 1e-6) - m.Value(v - 1e-6)) / 2e-6, 1e-6);
}

TEST(BSpline, PartitionOfUnityLinearPrecisionAndDerivative) {
  // Constant control values give a constant; control values at the Greville abscissae give the
  // identity (linear precision of B-splines); derivative vs central differences.
  BSpline c(0.2, 1.0, std::vector<double>(7, 2.5));
  BSpline g0(0.2, 1.0, std::vector<double>(7, 0.0));
  BSpline id(0.2, 1.0, g0.Greville());
  for (double v = 0.2; v <= 1.0; v += 0.01) {
    EXPECT_NEAR(c.Value(v), 2.5, 1e-14);
    EXPECT_NEAR(id.Value(v), v, 1e-14);
    EXPECT_NEAR(id.Derivative(v), 1.0, 1e-12);
  }
  BSpline b(0.0, 1.0, {0.1, 0.5, -0.2, 0.3, 0.9, 0.4});
  EXPECT_NEAR(b.Value(0.0), 0.1, 1e-15);  // clamped ends interpolate the end control values
  EXPECT_NEAR(b.Value(1.0), 0.4, 1e-15);
  for (double v : {0.13, 0.5, 0.71, 0.95})
    EXPECT_NEAR(b.Derivative(v), (b.Value(v + 1e-6) - b.Value(v - 1e-6)) / 2e-6, 1e-6);
}

}  // namespace
}  // namespace hf

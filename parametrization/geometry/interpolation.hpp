/// \file interpolation.hpp
/// \brief One-dimensional interpolants used for radial distributions and section tables.
///
/// - CubicSpline: C2 interpolating cubic spline with not-a-knot end conditions (de Boor,
///   "A Practical Guide to Splines", ch. IV); two points -> linear, three -> the parabola.
/// - MonotoneCubic: C1 piecewise cubic Hermite (Fritsch & Carlson 1980, with the Fritsch-Butland
///   harmonic-mean slopes): no overshoot, local extrema of the data stay extrema of the curve.
/// - BSpline: clamped uniform B-spline of degree p (Cox-de Boor recursion) on [a, b] with given
///   control values; it passes through the first and last control values only.
#pragma once

#include <vector>

namespace hf {

/// Interface of a scalar function of one variable with its first derivative.
class Interpolant1D {
 public:
  virtual ~Interpolant1D() = default;
  virtual double Value(double x) const = 0;
  virtual double Derivative(double x) const = 0;
};

/// Not-a-knot cubic spline through (x_i, y_i); x strictly increasing, n >= 2.
/// Outside [x_0, x_{n-1}] the end cubic is extrapolated.
class CubicSpline final : public Interpolant1D {
 public:
  CubicSpline() = default;
  CubicSpline(std::vector<double> x, std::vector<double> y);
  double Value(double x) const override;
  double Derivative(double x) const override;

 private:
  std::size_t Interval(double x) const;
  std::vector<double> x_, y_, m_;  // m_ = second derivatives at the knots
};

/// Monotone piecewise cubic Hermite interpolant (PCHIP) through (x_i, y_i); x strictly increasing.
class MonotoneCubic final : public Interpolant1D {
 public:
  MonotoneCubic() = default;
  MonotoneCubic(std::vector<double> x, std::vector<double> y);
  double Value(double x) const override;
  double Derivative(double x) const override;

 private:
  std::size_t Interval(double x) const;
  std::vector<double> x_, y_, d_;  // d_ = slopes at the knots
};

/// Clamped uniform B-spline of degree `degree` on [a, b] with n >= degree + 1 control values.
class BSpline final : public Interpolant1D {
 public:
  BSpline() = default;
  BSpline(double a, double b, std::vector<double> control, int degree = 3);
  double Value(double x) const override;
  double Derivative(double x) const override;
  /// Greville abscissae: the natural location of each control value (for plots and tables).
  std::vector<double> Greville() const;
  const std::vector<double>& control() const { return c_; }

 private:
  double Eval(double x, const std::vector<double>& c, int p, const std::vector<double>& t) const;
  double a_ = 0, b_ = 1;
  int p_ = 3;
  std::vector<double> c_, t_;     // control values, knot vector
  std::vector<double> dc_, dt_;   // derivative spline (degree p-1)
};

/// Index i of the interval [x_i, x_{i+1}] holding x (clamped to the first/last interval).
std::size_t FindInterval(const std::vector<double>& x, double v);

}  // namespace hf

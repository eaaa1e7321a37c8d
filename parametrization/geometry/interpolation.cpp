#include "parametrization/geometry/interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "parametrization/core/error.hpp"

namespace hf {

std::size_t FindInterval(const std::vector<double>& x, double v) {
  HF_ASSERT(x.size() >= 2);
  auto it = std::upper_bound(x.begin(), x.end(), v);
  std::ptrdiff_t i = (it - x.begin()) - 1;
  i = std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(x.size()) - 2);
  return static_cast<std::size_t>(i);
}

namespace {
void CheckKnots(const std::vector<double>& x, const std::vector<double>& y) {
  HF_VERIFY(x.size() == y.size(), "interpolant: " << x.size() << " abscissae but " << y.size()
                                                 << " values");
  HF_VERIFY(x.size() >= 2, "interpolant needs at least 2 points, got " << x.size());
  for (std::size_t i = 1; i < x.size(); ++i)
    HF_VERIFY(x[i] > x[i - 1], "interpolant abscissae must increase: x[" << i << "] = " << x[i]
                                                                         << " <= x[" << i - 1
                                                                         << "] = " << x[i - 1]);
}

// Solves a tridiagonal system (sub a, diag b, super c) in place (Thomas algorithm).
void SolveTridiagonal(std::vector<double> a, std::vector<double> b, std::vector<double> c,
                      std::vector<double>& d) {
  const std::size_t n = d.size();
  for (std::size_t i = 1; i < n; ++i) {
    double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    d[i] -= w * d[i - 1];
  }
  d[n - 1] /= b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) d[i] = (d[i] - c[i] * d[i + 1]) / b[i];
}
}  // namespace

// ---------------------------------------------------------------------------------------------
CubicSpline::CubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  CheckKnots(x_, y_);
  const std::size_t n = x_.size();
  m_.assign(n, 0.0);
  if (n == 2) return;  // linear
  if (n == 3) {        // the interpolating parabola: constant second derivative
    double s0 = (y_[1] - y_[0]) / (x_[1] - x_[0]);
    double s1 = (y_[2] - y_[1]) / (x_[2] - x_[1]);
    double m = 2.0 * (s1 - s0) / (x_[2] - x_[0]);
    m_.assign(3, m);
    return;
  }
  // Unknowns M_0..M_{n-1}. Interior rows: h_{i-1} M_{i-1} + 2(h_{i-1}+h_i) M_i + h_i M_{i+1} = 6(s_i - s_{i-1}).
  // Not-a-knot: third derivative continuous at x_1 and x_{n-2}; eliminate M_0 and M_{n-1}.
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    s[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  // M_0 = ((h0+h1) M_1 - h0 M_2)/h1 ; M_{n-1} = ((h_{n-2}+h_{n-3}) M_{n-2} - h_{n-2} M_{n-3})/h_{n-3}
  const std::size_t k = n - 2;  // unknowns M_1..M_{n-2}
  std::vector<double> a(k, 0.0), b(k, 0.0), c(k, 0.0), d(k, 0.0);
  for (std::size_t r = 0; r < k; ++r) {
    std::size_t i = r + 1;
    a[r] = h[i - 1];
    b[r] = 2.0 * (h[i - 1] + h[i]);
    c[r] = h[i];
    d[r] = 6.0 * (s[i] - s[i - 1]);
  }
  // substitute M_0 into row 0
  b[0] += h[0] * (h[0] + h[1]) / h[1];
  c[0] -= h[0] * h[0] / h[1];
  // substitute M_{n-1} into row k-1
  b[k - 1] += h[n - 2] * (h[n - 2] + h[n - 3]) / h[n - 3];
  a[k - 1] -= h[n - 2] * h[n - 2] / h[n - 3];
  if (k == 2) {  // n = 4: rows are coupled through a and c of a 2x2 system (not tridiagonal-safe)
    double det = b[0] * b[1] - c[0] * a[1];
    double m1 = (d[0] * b[1] - c[0] * d[1]) / det;
    double m2 = (b[0] * d[1] - a[1] * d[0]) / det;
    d[0] = m1;
    d[1] = m2;
  } else {
    SolveTridiagonal(a, b, c, d);
  }
  for (std::size_t r = 0; r < k; ++r) m_[r + 1] = d[r];
  m_[0] = ((h[0] + h[1]) * m_[1] - h[0] * m_[2]) / h[1];
  m_[n - 1] = ((h[n - 2] + h[n - 3]) * m_[n - 2] - h[n - 2] * m_[n - 3]) / h[n - 3];
}

std::size_t CubicSpline::Interval(double x) const { return FindInterval(x_, x); }

double CubicSpline::Value(double x) const {
  std::size_t i = Interval(x);
  double h = x_[i + 1] - x_[i];
  double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return a * y_[i] + b * y_[i + 1] +
         ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6.0;
}

double CubicSpline::Derivative(double x) const {
  std::size_t i = Interval(x);
  double h = x_[i + 1] - x_[i];
  double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
  return (y_[i + 1] - y_[i]) / h +
         (-(3 * a * a - 1) * m_[i] + (3 * b * b - 1) * m_[i + 1]) * h / 6.0;
}

// ---------------------------------------------------------------------------------------------
MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  CheckKnots(x_, y_);
  const std::size_t n = x_.size();
  d_.assign(n, 0.0);
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    s[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  if (n == 2) {
    d_[0] = d_[1] = s[0];
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (s[i - 1] * s[i] <= 0.0) {
      d_[i] = 0.0;  // local extremum (or flat): zero slope keeps it an extremum
    } else {        // weighted harmonic mean (Fritsch & Butland)
      double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
      d_[i] = (w1 + w2) / (w1 / s[i - 1] + w2 / s[i]);
    }
  }
  // One-sided three-point end slopes, limited to keep monotonicity (as in Moler's pchip).
  auto end_slope = [](double h0, double h1, double s0, double s1) {
    double d = ((2 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
    if (d * s0 <= 0) return 0.0;
    if (s0 * s1 <= 0 && std::abs(d) > std::abs(3 * s0)) return 3 * s0;
    return d;
  };
  d_[0] = end_slope(h[0], h[1], s[0], s[1]);
  d_[n - 1] = end_slope(h[n - 2], h[n - 3], s[n - 2], s[n - 3]);
}

std::size_t MonotoneCubic::Interval(double x) const { return FindInterval(x_, x); }

double MonotoneCubic::Value(double x) const {
  std::size_t i = Interval(x);
  double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * d_[i] +
         (-2 * t3 + 3 * t2) * y_[i + 1] + (t3 - t2) * h * d_[i + 1];
}

double MonotoneCubic::Derivative(double x) const {
  std::size_t i = Interval(x);
  double h = x_[i + 1] - x_[i], t = (x - x_[i]) / h;
  double t2 = t * t;
  return ((6 * t2 - 6 * t) * y_[i] + (-6 * t2 + 6 * t) * y_[i + 1]) / h +
         (3 * t2 - 4 * t + 1) * d_[i] + (3 * t2 - 2 * t) * d_[i + 1];
}

// ---------------------------------------------------------------------------------------------
BSpline::BSpline(double a, double b, std::vector<double> control, int degree)
    : a_(a), b_(b), p_(degree), c_(std::move(control)) {
  HF_VERIFY(b > a, "B-spline interval [" << a << ", " << b << "] is empty");
  HF_VERIFY(degree >= 1 && degree <= 5, "B-spline degree " << degree << " outside [1, 5]");
  const int n = static_cast<int>(c_.size());
  HF_VERIFY(n >= degree + 1, "B-spline of degree " << degree << " needs at least " << degree + 1
                                                   << " control values, got " << n);
  // clamped uniform knots: p+1 copies of a, n-p-1 interior, p+1 copies of b
  const int spans = n - p_;
  t_.clear();
  for (int i = 0; i <= p_; ++i) t_.push_back(a);
  for (int i = 1; i < spans; ++i) t_.push_back(a + (b - a) * i / spans);
  for (int i = 0; i <= p_; ++i) t_.push_back(b);
  // derivative: degree p-1 spline with control p (c_{i+1}-c_i)/(t_{i+p+1}-t_{i+1}) on t[1..end-1]
  dt_.assign(t_.begin() + 1, t_.end() - 1);
  dc_.resize(n - 1);
  for (int i = 0; i + 1 < n; ++i) dc_[i] = p_ * (c_[i + 1] - c_[i]) / (t_[i + p_ + 1] - t_[i + 1]);
}

double BSpline::Eval(double x, const std::vector<double>& c, int p,
                     const std::vector<double>& t) const {
  if (p == 0) {  // piecewise constant
    std::size_t k = FindInterval(t, std::clamp(x, a_, b_));
    k = std::min<std::size_t>(k, c.size() - 1);
    return c[k];
  }
  x = std::clamp(x, a_, b_);
  // knot span k with t_k <= x < t_{k+1}, p <= k <= n-1
  const int n = static_cast<int>(c.size());
  int k = p;
  while (k < n - 1 && x >= t[k + 1]) ++k;
  // de Boor's algorithm
  std::vector<double> d(p + 1);
  for (int j = 0; j <= p; ++j) d[j] = c[j + k - p];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      double den = t[j + 1 + k - r] - t[j + k - p];
      double alpha = den > 0 ? (x - t[j + k - p]) / den : 0.0;
      d[j] = (1 - alpha) * d[j - 1] + alpha * d[j];
    }
  return d[p];
}

double BSpline::Value(double x) const { return Eval(x, c_, p_, t_); }
double BSpline::Derivative(double x) const { return Eval(x, dc_, p_ - 1, dt_); }

std::vector<double> BSpline::Greville() const {
  std::vector<double> g(c_.size());
  for (std::size_t i = 0; i < c_.size(); ++i) {
    double s = 0;
    for (int j = 1; j <= p_; ++j) s += t_[i + j];
    g[i] = s / p_;
  }
  return g;
}

}  // namespace hf

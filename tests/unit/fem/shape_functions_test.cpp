// Tests of parametrization/core/shape_functions (used by solver/fem): partition of unity,
// Kronecker property, derivatives vs central differences, quadrature exactness.
#include "parametrization/core/shape_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace hf {
namespace {

using ShapeFn = std::function<void(const Eigen::Vector3d&, Eigen::VectorXd&, Eigen::MatrixXd&)>;

struct ShapeCase {
  const char* name;
  ShapeFn fn;
  int n;
  bool wedge;
};

std::vector<ShapeCase> Cases() {
  return {{"Hex20", Hex20Shape, 20, false},
          {"Hex8", Hex8Shape, 8, false},
          {"Wedge15", Wedge15Shape, 15, true},
          {"Wedge6", Wedge6Shape, 6, true}};
}

// Random natural points inside the element domain (fixed seed).
std::vector<Eigen::Vector3d> RandomPoints(bool wedge, int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  while (static_cast<int>(pts.size()) < count) {
    if (wedge) {
      const double l1 = v(rng), l2 = v(rng);
      if (l1 + l2 > 1.0) continue;
      pts.emplace_back(l1, l2, u(rng));
    } else {
      pts.emplace_back(u(rng), u(rng), u(rng));
    }
  }
  return pts;
}

TEST(ShapeFunctions, PartitionOfUnityAndZeroDerivativeSum) {
  for (const ShapeCase& c : Cases()) {
    for (const Eigen::Vector3d& p : RandomPoints(c.wedge, 50)) {
      Eigen::VectorXd N;
      Eigen::MatrixXd dN;
      c.fn(p, N, dN);
      ASSERT_EQ(N.size(), c.n) << c.name;
      // Reference: sum N = 1, sum dN = 0 exactly; tolerance = round-off.
      EXPECT_NEAR(N.sum(), 1.0, 1e-14) << c.name;
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(dN.col(d).sum(), 0.0, 1e-13) << c.name << " dir " << d;
    }
  }
}

TEST(ShapeFunctions, KroneckerDeltaAtNodes) {
  for (const ShapeCase& c : Cases()) {
    const Eigen::MatrixXd& coords = c.wedge ? Wedge15NodeCoords() : Hex20NodeCoords();
    for (int a = 0; a < c.n; ++a) {
      Eigen::VectorXd N;
      Eigen::MatrixXd dN;
      c.fn(coords.row(a).transpose(), N, dN);
      // Reference: N_b(x_a) = delta_ab exactly (round-off tolerance).
      for (int b = 0; b < c.n; ++b) EXPECT_NEAR(N[b], a == b ? 1.0 : 0.0, 1e-14) << c.name << " a=" << a << " b=" << b;
    }
  }
}

TEST(ShapeFunctions, DerivativesMatchCentralDifferences) {
  const double h = 1e-6;
  for (const ShapeCase& c : Cases()) {
    for (const Eigen::Vector3d& p : RandomPoints(c.wedge, 20)) {
      Eigen::VectorXd N, Np, Nm;
      Eigen::MatrixXd dN, tmp;
      c.fn(p, N, dN);
      for (int d = 0; d < 3; ++d) {
        Eigen::Vector3d pp = p, pm = p;
        pp[d] += h;
        pm[d] -= h;
        c.fn(pp, Np, tmp);
        c.fn(pm, Nm, tmp);
        const Eigen::VectorXd fd = (Np - Nm) / (2 * h);
        // Reference: central FD, truncation O(h^2) ~ 1e-12, round-off ~ 1e-16/h = 1e-10; tol 1e-8.
        EXPECT_LT((fd - dN.col(d)).cwiseAbs().maxCoeff(), 1e-8) << c.name << " dir " << d;
      }
    }
  }
}

// Linear fields are reproduced: sum N_a x_a = x (isoparametric completeness).
TEST(ShapeFunctions, ReproduceLinearFields) {
  for (const ShapeCase& c : Cases()) {
    const Eigen::MatrixXd coords = (c.wedge ? Wedge15NodeCoords() : Hex20NodeCoords()).topRows(c.n);
    for (const Eigen::Vector3d& p : RandomPoints(c.wedge, 20)) {
      Eigen::VectorXd N;
      Eigen::MatrixXd dN;
      c.fn(p, N, dN);
      // Reference: exact, round-off tolerance.
      EXPECT_LT((coords.transpose() * N - p).norm(), 1e-14) << c.name;
      EXPECT_LT((coords.transpose() * dN - Eigen::Matrix3d::Identity()).norm(), 1e-13) << c.name;
    }
  }
}

double IntegrateHex(const std::vector<QuadPoint>& rule, int i, int j, int k) {
  double s = 0;
  for (const QuadPoint& q : rule) s += q.w * std::pow(q.xi[0], i) * std::pow(q.xi[1], j) * std::pow(q.xi[2], k);
  return s;
}
double ExactLine(int k) { return k % 2 ? 0.0 : 2.0 / (k + 1); }

TEST(Quadrature, GaussLegendreExactToDegree2nMinus1) {
  for (int n = 1; n <= 4; ++n) {
    std::vector<double> x, w;
    GaussLegendre(n, x, w);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], k);
      // Reference: int_{-1}^{1} x^k dx = 2/(k+1) (k even), 0 (odd); exact to round-off.
      EXPECT_NEAR(s, ExactLine(k), 1e-14) << "n=" << n << " k=" << k;
    }
    double s = 0;
    for (int i = 0; i < n; ++i) s += w[i] * std::pow(x[i], 2 * n);
    // Reference: degree 2n is not integrated exactly (so the rule is exactly of degree 2n-1).
    EXPECT_GT(std::abs(s - ExactLine(2 * n)), 1e-3) << "n=" << n;
  }
}

TEST(Quadrature, HexGaussTensorExactness) {
  for (int n = 1; n <= 4; ++n) {
    const auto rule = HexGauss(n);
    ASSERT_EQ(static_cast<int>(rule.size()), n * n * n);
    for (int i = 0; i <= 2 * n - 1; ++i)
      for (int j = 0; j <= 2 * n - 1; ++j)
        for (int k = 0; k <= 2 * n - 1; k += 1)
          // Reference: product of the 1-D exact integrals; round-off tolerance.
          EXPECT_NEAR(IntegrateHex(rule, i, j, k), ExactLine(i) * ExactLine(j) * ExactLine(k), 1e-13)
              << n << ": " << i << j << k;
  }
}

double Factorial(int n) { return n <= 1 ? 1.0 : n * Factorial(n - 1); }

TEST(Quadrature, TriangleRulesDegree) {
  // (points, degree): 1 -> 1, 3 -> 2, 6 -> 4, 7 -> 5.
  const int rules[4][2] = {{1, 1}, {3, 2}, {6, 4}, {7, 5}};
  for (const auto& r : rules) {
    const auto rule = WedgeRule(r[0], 1);
    ASSERT_EQ(static_cast<int>(rule.size()), r[0]);
    double max_err_in = 0.0, max_err_next = 0.0;
    for (int deg = 0; deg <= r[1] + 1; ++deg)
      for (int i = 0; i <= deg; ++i) {
        const int j = deg - i;
        double s = 0;
        for (const QuadPoint& q : rule) s += q.w / 2.0 * std::pow(q.xi[0], i) * std::pow(q.xi[1], j);
        // Reference: int_T L1^i L2^j dA = i! j! / (i + j + 2)! on the unit triangle (area 1/2).
        const double err = std::abs(s - Factorial(i) * Factorial(j) / Factorial(i + j + 2));
        (deg <= r[1] ? max_err_in : max_err_next) = std::max(deg <= r[1] ? max_err_in : max_err_next, err);
      }
    // Exact up to the stated degree (the tabulated 6-point weights carry 15 digits: tol 1e-14).
    EXPECT_LT(max_err_in, 1e-14) << r[0] << "-point rule";
    // ... and not beyond it.
    EXPECT_GT(max_err_next, 1e-6) << r[0] << "-point rule";
  }
}

TEST(Quadrature, WedgeRuleProductAndWeights) {
  for (int t : {1, 3, 6, 7})
    for (int l = 1; l <= 4; ++l) {
      const auto rule = WedgeRule(t, l);
      double w = 0;
      for (const QuadPoint& q : rule) w += q.w;
      // Reference: wedge volume in natural coordinates = (1/2) * 2 = 1.
      EXPECT_NEAR(w, 1.0, 1e-14);
      EXPECT_EQ(static_cast<int>(rule.size()), t * l);
    }
}

}  // namespace
}  // namespace hf

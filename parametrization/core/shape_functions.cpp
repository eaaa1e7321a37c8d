#include "parametrization/core/shape_functions.hpp"

#include <array>
#include <cmath>

#include "parametrization/core/error.hpp"
#include "parametrization/core/quadrature.hpp"

namespace hf {

namespace {
// Natural coordinates of the 20 Hex20 nodes (ABAQUS order, docs/theory.md 5.1).
Eigen::MatrixXd MakeHex20Coords() {
  Eigen::MatrixXd c(20, 3);
  c << -1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,  //
      -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1,       //
      0, -1, -1, 1, 0, -1, 0, 1, -1, -1, 0, -1,     // 9-12 bottom mid-edges
      0, -1, 1, 1, 0, 1, 0, 1, 1, -1, 0, 1,         // 13-16 top mid-edges
      -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0;       // 17-20 vertical mid-edges
  return c;
}
// (L1, L2, zeta) of the 15 Wedge15 nodes (docs/theory.md 5.3).
Eigen::MatrixXd MakeWedge15Coords() {
  Eigen::MatrixXd c(15, 3);
  c << 1, 0, -1, 0, 1, -1, 0, 0, -1,  //
      1, 0, 1, 0, 1, 1, 0, 0, 1,      //
      0.5, 0.5, -1, 0, 0.5, -1, 0.5, 0, -1,  // 7 (1-2), 8 (2-3), 9 (3-1)
      0.5, 0.5, 1, 0, 0.5, 1, 0.5, 0, 1,     // 10-12
      1, 0, 0, 0, 1, 0, 0, 0, 0;             // 13 (1-4), 14 (2-5), 15 (3-6)
  return c;
}
}  // namespace

const Eigen::MatrixXd& Hex20NodeCoords() {
  static const Eigen::MatrixXd c = MakeHex20Coords();
  return c;
}
const Eigen::MatrixXd& Wedge15NodeCoords() {
  static const Eigen::MatrixXd c = MakeWedge15Coords();
  return c;
}

void Hex20Shape(const Eigen::Vector3d& p, Eigen::VectorXd& N, Eigen::MatrixXd& dN) {
  const Eigen::MatrixXd& c = Hex20NodeCoords();
  N.resize(20);
  dN.resize(20, 3);
  const double x = p[0], y = p[1], z = p[2];
  for (int a = 0; a < 20; ++a) {
    const double xa = c(a, 0), ya = c(a, 1), za = c(a, 2);
    if (a < 8) {  // corner: 1/8 (1+x xa)(1+y ya)(1+z za)(x xa + y ya + z za - 2)
      const double fx = 1 + x * xa, fy = 1 + y * ya, fz = 1 + z * za;
      const double g = x * xa + y * ya + z * za - 2;
      N[a] = 0.125 * fx * fy * fz * g;
      dN(a, 0) = 0.125 * fy * fz * (xa * g + fx * xa);
      dN(a, 1) = 0.125 * fx * fz * (ya * g + fy * ya);
      dN(a, 2) = 0.125 * fx * fy * (za * g + fz * za);
    } else if (xa == 0) {  // 1/4 (1-x^2)(1+y ya)(1+z za)
      const double fy = 1 + y * ya, fz = 1 + z * za;
      N[a] = 0.25 * (1 - x * x) * fy * fz;
      dN(a, 0) = -0.5 * x * fy * fz;
      dN(a, 1) = 0.25 * (1 - x * x) * ya * fz;
      dN(a, 2) = 0.25 * (1 - x * x) * fy * za;
    } else if (ya == 0) {
      const double fx = 1 + x * xa, fz = 1 + z * za;
      N[a] = 0.25 * (1 - y * y) * fx * fz;
      dN(a, 0) = 0.25 * (1 - y * y) * xa * fz;
      dN(a, 1) = -0.5 * y * fx * fz;
      dN(a, 2) = 0.25 * (1 - y * y) * fx * za;
    } else {
      const double fx = 1 + x * xa, fy = 1 + y * ya;
      N[a] = 0.25 * (1 - z * z) * fx * fy;
      dN(a, 0) = 0.25 * (1 - z * z) * xa * fy;
      dN(a, 1) = 0.25 * (1 - z * z) * fx * ya;
      dN(a, 2) = -0.5 * z * fx * fy;
    }
  }
}

void Hex8Shape(const Eigen::Vector3d& p, Eigen::VectorXd& N, Eigen::MatrixXd& dN) {
  const Eigen::MatrixXd& c = Hex20NodeCoords();
  N.resize(8);
  dN.resize(8, 3);
  for (int a = 0; a < 8; ++a) {
    const double fx = 1 + p[0] * c(a, 0), fy = 1 + p[1] * c(a, 1), fz = 1 + p[2] * c(a, 2);
    N[a] = 0.125 * fx * fy * fz;
    dN(a, 0) = 0.125 * c(a, 0) * fy * fz;
    dN(a, 1) = 0.125 * fx * c(a, 1) * fz;
    dN(a, 2) = 0.125 * fx * fy * c(a, 2);
  }
}

void Wedge15Shape(const Eigen::Vector3d& p, Eigen::VectorXd& N, Eigen::MatrixXd& dN) {
  N.resize(15);
  dN.resize(15, 3);
  const double L[3] = {p[0], p[1], 1 - p[0] - p[1]};
  // dL_i/d(L1, L2)
  const double dL[3][2] = {{1, 0}, {0, 1}, {-1, -1}};
  const double z = p[2];
  // corners: 1/2 L_i [(2 L_i - 1)(1 + zi z) - (1 - z^2)]
  for (int i = 0; i < 6; ++i) {
    const int t = i % 3;
    const double zi = i < 3 ? -1.0 : 1.0;
    const double Li = L[t];
    const double h = (2 * Li - 1) * (1 + zi * z) - (1 - z * z);
    N[i] = 0.5 * Li * h;
    const double dNdL = 0.5 * h + 0.5 * Li * 2 * (1 + zi * z);
    dN(i, 0) = dNdL * dL[t][0];
    dN(i, 1) = dNdL * dL[t][1];
    dN(i, 2) = 0.5 * Li * ((2 * Li - 1) * zi + 2 * z);
  }
  // triangle mid-edges: 2 L_i L_j (1 + zk z); edges (1-2), (2-3), (3-1)
  const int e[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (int s = 0; s < 2; ++s) {
    const double zk = s == 0 ? -1.0 : 1.0;
    for (int q = 0; q < 3; ++q) {
      const int a = 6 + 3 * s + q, i = e[q][0], j = e[q][1];
      const double f = 1 + zk * z;
      N[a] = 2 * L[i] * L[j] * f;
      for (int d = 0; d < 2; ++d) dN(a, d) = 2 * (dL[i][d] * L[j] + L[i] * dL[j][d]) * f;
      dN(a, 2) = 2 * L[i] * L[j] * zk;
    }
  }
  // vertical mid-edges: L_i (1 - z^2)
  for (int i = 0; i < 3; ++i) {
    const int a = 12 + i;
    N[a] = L[i] * (1 - z * z);
    dN(a, 0) = dL[i][0] * (1 - z * z);
    dN(a, 1) = dL[i][1] * (1 - z * z);
    dN(a, 2) = -2 * z * L[i];
  }
}

void Wedge6Shape(const Eigen::Vector3d& p, Eigen::VectorXd& N, Eigen::MatrixXd& dN) {
  N.resize(6);
  dN.resize(6, 3);
  const double L[3] = {p[0], p[1], 1 - p[0] - p[1]};
  const double dL[3][2] = {{1, 0}, {0, 1}, {-1, -1}};
  for (int i = 0; i < 6; ++i) {
    const int t = i % 3;
    const double zi = i < 3 ? -1.0 : 1.0;
    const double f = 0.5 * (1 + zi * p[2]);
    N[i] = L[t] * f;
    dN(i, 0) = dL[t][0] * f;
    dN(i, 1) = dL[t][1] * f;
    dN(i, 2) = L[t] * 0.5 * zi;
  }
}

void GaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  HF_VERIFY(n >= 1, "Gauss-Legendre rule with " << n << " points");
  GaussRule r = GaussLegendre(n);
  x = std::move(r.x);
  w = std::move(r.w);
}

std::vector<QuadPoint> HexGauss(int n) {
  std::vector<double> x, w;
  GaussLegendre(n, x, w);
  std::vector<QuadPoint> q;
  q.reserve(n * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) q.push_back({Eigen::Vector3d(x[i], x[j], x[k]), w[i] * w[j] * w[k]});
  return q;
}

std::vector<QuadPoint> WedgeRule(int tri_points, int line_points) {
  // Triangle rules on the unit triangle (area 1/2), points in (L1, L2).
  std::vector<std::array<double, 3>> tri;  // L1, L2, weight
  switch (tri_points) {
    case 1: tri = {{1.0 / 3, 1.0 / 3, 0.5}}; break;
    case 3:  // degree 2 (Strang-Fix), interior points
      tri = {{1.0 / 6, 1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6, 1.0 / 6}, {1.0 / 6, 2.0 / 3, 1.0 / 6}};
      break;
    case 6: {  // degree 4 (Dunavant)
      const double a1 = 0.445948490915965, w1 = 0.223381589678011 / 2;
      const double a2 = 0.091576213509771, w2 = 0.109951743655322 / 2;
      tri = {{a1, a1, w1}, {1 - 2 * a1, a1, w1}, {a1, 1 - 2 * a1, w1},
             {a2, a2, w2}, {1 - 2 * a2, a2, w2}, {a2, 1 - 2 * a2, w2}};
      break;
    }
    case 7: {  // degree 5 (Radon)
      const double s15 = std::sqrt(15.0);
      const double a1 = (6 - s15) / 21, w1 = (155 - s15) / 2400;
      const double a2 = (6 + s15) / 21, w2 = (155 + s15) / 2400;
      tri = {{1.0 / 3, 1.0 / 3, 9.0 / 80},
             {a1, a1, w1}, {1 - 2 * a1, a1, w1}, {a1, 1 - 2 * a1, w1},
             {a2, a2, w2}, {1 - 2 * a2, a2, w2}, {a2, 1 - 2 * a2, w2}};
      break;
    }
    default: HF_VERIFY(false, "triangle rule with " << tri_points << " points is not available (1, 3, 6, 7)");
  }
  std::vector<double> z, wz;
  GaussLegendre(line_points, z, wz);
  std::vector<QuadPoint> q;
  for (std::size_t k = 0; k < z.size(); ++k)
    for (const auto& t : tri) q.push_back({Eigen::Vector3d(t[0], t[1], z[k]), t[2] * wz[k]});
  return q;
}

}  // namespace hf

#include "solver/fem/stress.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {
std::vector<std::vector<Vector6d>> AtPoints(const Assembler& as, const Eigen::VectorXd& u_full, bool stiffness_points) {
  HF_VERIFY(u_full.size() == as.dofs().num_total(), "displacement must be a full vector of "
                                                        << as.dofs().num_total() << " entries");
  std::vector<std::vector<Vector6d>> out(as.num_elements());
#pragma omp parallel for schedule(dynamic, 8)
  for (int e = 0; e < as.num_elements(); ++e) {
    const Formulation f = as.formulation(e);
    std::vector<Eigen::Vector3d> pts;
    if (stiffness_points) {
      for (const QuadPoint& q : StiffnessRule(f)) pts.push_back(q.xi);
    } else {
      pts = StressPoints(f);
    }
    out[e] = ElementStresses(f, as.ElementCoords(e), as.material(), as.Gather(e, u_full), pts);
  }
  return out;
}

// Cyclic Jacobi eigenvalues of a symmetric 3x3 matrix.
Eigen::Vector3d JacobiEigenvalues(Eigen::Matrix3d a) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
    if (off <= 1e-32 * std::max(1e-300, a.squaredNorm())) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a(p, q) == 0.0) continue;
        const double theta = (a(q, q) - a(p, p)) / (2.0 * a(p, q));
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        r(p, p) = c;
        r(q, q) = c;
        r(p, q) = s;
        r(q, p) = -s;
        a = r.transpose() * a * r;
      }
  }
  return a.diagonal();
}
}  // namespace

std::vector<std::vector<Vector6d>> SampleStresses(const Assembler& as, const Eigen::VectorXd& u_full) {
  return AtPoints(as, u_full, false);
}

std::vector<std::vector<Vector6d>> StiffnessPointStresses(const Assembler& as, const Eigen::VectorXd& u_full) {
  return AtPoints(as, u_full, true);
}

Eigen::MatrixXd ExtrapolationMatrix(Formulation f) {
  const int n = NodeCount(f);
  const double r3 = std::sqrt(3.0);
  Eigen::MatrixXd E(n, IsHex(f) ? 8 : 6);
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (int a = 0; a < n; ++a) {
    if (IsHex(f)) {
      Hex8Shape(r3 * Hex20NodeCoords().row(a).transpose(), N, dN);
    } else {
      const Eigen::Vector3d c = Wedge15NodeCoords().row(a).transpose();
      Wedge6Shape(Eigen::Vector3d(2 * c[0] - 1.0 / 3.0, 2 * c[1] - 1.0 / 3.0, r3 * c[2]), N, dN);
    }
    E.row(a) = N.transpose();
  }
  return E;
}

Eigen::MatrixXd NodalStresses(const Assembler& as, const Eigen::VectorXd& u_full) {
  const auto sampled = SampleStresses(as, u_full);
  const int nn = as.dofs().num_nodes();
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(nn, 6);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(nn);
  const Eigen::MatrixXd E_hex20 = ExtrapolationMatrix(Formulation::kHex20),
                        E_hex8 = ExtrapolationMatrix(Formulation::kHex8),
                        E_w15 = ExtrapolationMatrix(Formulation::kWedge15),
                        E_w6 = ExtrapolationMatrix(Formulation::kWedge6);
  for (int e = 0; e < as.num_elements(); ++e) {
    const Formulation f = as.formulation(e);
    const Eigen::MatrixXd& E = NodeCount(f) == 20 ? E_hex20 : NodeCount(f) == 8 ? E_hex8 : NodeCount(f) == 15 ? E_w15 : E_w6;
    Eigen::MatrixXd S(sampled[e].size(), 6);
    for (std::size_t k = 0; k < sampled[e].size(); ++k) S.row(k) = sampled[e][k].transpose();
    const Eigen::MatrixXd nodal = E * S;
    const auto& nodes = as.mesh().elements[e].nodes;
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      sum.row(nodes[a]) += nodal.row(a);
      count[nodes[a]] += 1.0;
    }
  }
  for (int a = 0; a < nn; ++a)
    if (count[a] > 0) sum.row(a) /= count[a];
  return sum;
}

double VonMises(const Vector6d& s) {
  const double v = s[0] * s[0] + s[1] * s[1] + s[2] * s[2] - s[0] * s[1] - s[1] * s[2] - s[2] * s[0] +
                   3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return std::sqrt(std::max(0.0, v));
}

Eigen::Vector3d PrincipalStresses(const Vector6d& s) {
  Eigen::Matrix3d a;
  a << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  const double m = a.trace() / 3.0;
  const Eigen::Matrix3d b = a - m * Eigen::Matrix3d::Identity();
  const double p = std::sqrt(b.squaredNorm() / 6.0);
  Eigen::Vector3d ev;
  if (p <= 1e-300) return Eigen::Vector3d::Constant(m);
  const double r = (b / p).determinant() / 2.0;
  // Near r = +-1 two roots coincide and acos loses half the digits: use Jacobi there.
  if (std::abs(r) > 1.0 - 1e-6) {
    ev = JacobiEigenvalues(a);
  } else {
    const double phi = std::acos(r) / 3.0;
    ev[0] = m + 2.0 * p * std::cos(phi);
    ev[2] = m + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
    ev[1] = 3.0 * m - ev[0] - ev[2];
  }
  std::sort(ev.data(), ev.data() + 3, std::greater<double>());
  return ev;
}

}  // namespace hf

#include "solver/fem/element.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <limits>
#include <cmath>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

// Natural-space description of a face: xi(s, t) = base + s a + t b, (s, t) in [-1, 1]^2 (quad)
// or the unit triangle (tri); `outward` is an outward natural normal.
struct FaceDef {
  Eigen::Vector3d base, a, b, outward;
  bool triangle;
};

const std::vector<FaceDef>& HexFaces() {
  static const std::vector<FaceDef> faces = [] {
    // ABAQUS S1..S6: (coordinate, value)
    const int c_of[6] = {2, 2, 1, 0, 1, 0};
    const double v_of[6] = {-1, 1, -1, 1, 1, -1};
    std::vector<FaceDef> out;
    for (int k = 0; k < 6; ++k) {
      const int c = c_of[k];
      FaceDef d;
      d.base = v_of[k] * Eigen::Vector3d::Unit(c);
      d.a = Eigen::Vector3d::Unit((c + 1) % 3);
      d.b = Eigen::Vector3d::Unit((c + 2) % 3);
      d.outward = v_of[k] * Eigen::Vector3d::Unit(c);
      d.triangle = false;
      out.push_back(d);
    }
    return out;
  }();
  return faces;
}

const std::vector<FaceDef>& WedgeFaces() {
  static const std::vector<FaceDef> faces = {
      {{0, 0, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, true},          // S1 1-2-3
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, true},            // S2 4-5-6
      {{0.5, 0.5, 0}, {-0.5, 0.5, 0}, {0, 0, 1}, {1, 1, 0}, false},  // S3 1-2-5-4 (L3 = 0)
      {{0, 0.5, 0}, {0, -0.5, 0}, {0, 0, 1}, {-1, 0, 0}, false},     // S4 2-3-6-5 (L1 = 0)
      {{0.5, 0, 0}, {0.5, 0, 0}, {0, 0, 1}, {0, -1, 0}, false},      // S5 3-1-4-6 (L2 = 0)
  };
  return faces;
}

const FaceDef& GetFace(Formulation f, int face) {
  HF_VERIFY(face >= 0 && face < FaceCount(f), "face " << face << " out of range for " << Name(f));
  return IsHex(f) ? HexFaces()[face] : WedgeFaces()[face];
}

// Natural node coordinates of the formulation (n x 3).
Eigen::MatrixXd NodeCoords(Formulation f) {
  if (IsHex(f)) return Hex20NodeCoords().topRows(NodeCount(f));
  return Wedge15NodeCoords().topRows(NodeCount(f));
}

Eigen::Matrix3d StressTensor(const Vector6d& s) {
  Eigen::Matrix3d t;
  t << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  return t;
}

// Hex8I: incompatible-mode matrices at the stiffness points (Taylor's modified form):
// B_alpha uses the centre Jacobian J0 and the factor det J0 / det J, so that int B_alpha dV = 0.
struct Hex8IMatrices {
  Eigen::MatrixXd Kuu, Kua, Kaa;
};

Eigen::MatrixXd IncompatibleGradients(const Eigen::Vector3d& xi, const Eigen::Matrix3d& j0_inv,
                                      double det_j0, double det_j) {
  // Row k: (det J0 / det J) dP_k/dxi_k * (row k of J0^-1), P_k = 1 - xi_k^2.
  Eigen::MatrixXd g(3, 3);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) g(k, i) = (det_j0 / det_j) * (-2.0 * xi[k]) * j0_inv(k, i);
  return g;
}

Hex8IMatrices Hex8IBlocks(const Eigen::MatrixX3d& X, const Matrix6d& D, Eigen::Matrix3d* j0_inv_out,
                          double* det_j0_out) {
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  Hex8Shape(Eigen::Vector3d::Zero(), N, dN);
  const Eigen::Matrix3d J0 = X.transpose() * dN;
  const double det_j0 = J0.determinant();
  const Eigen::Matrix3d j0_inv = J0.inverse();
  Hex8IMatrices m;
  m.Kuu = Eigen::MatrixXd::Zero(24, 24);
  m.Kua = Eigen::MatrixXd::Zero(24, 9);
  m.Kaa = Eigen::MatrixXd::Zero(9, 9);
  for (const QuadPoint& q : StiffnessRule(Formulation::kHex8I)) {
    const PointGeometry g = EvaluateGeometry(Formulation::kHex8I, X, q.xi);
    const Eigen::MatrixXd Bu = StrainDisplacement(g.G);
    const Eigen::MatrixXd Ba = StrainDisplacement(IncompatibleGradients(q.xi, j0_inv, det_j0, g.det_j));
    const double wj = q.w * g.det_j;
    const Eigen::MatrixXd DBu = D * Bu, DBa = D * Ba;
    m.Kuu.noalias() += wj * Bu.transpose() * DBu;
    m.Kua.noalias() += wj * Bu.transpose() * DBa;
    m.Kaa.noalias() += wj * Ba.transpose() * DBa;
  }
  if (j0_inv_out) *j0_inv_out = j0_inv;
  if (det_j0_out) *det_j0_out = det_j0;
  return m;
}

}  // namespace

Formulation FormulationFor(ElementType type, FeElement kind) {
  switch (type) {
    case ElementType::kHex20: return kind == FeElement::kHex20R ? Formulation::kHex20R : Formulation::kHex20;
    case ElementType::kWedge15: return Formulation::kWedge15;
    case ElementType::kHex8: return kind == FeElement::kHex8I ? Formulation::kHex8I : Formulation::kHex8;
    case ElementType::kWedge6: return Formulation::kWedge6;
  }
  HF_VERIFY(false, "unknown element type " << static_cast<int>(type));
}

int NodeCount(Formulation f) {
  switch (f) {
    case Formulation::kHex20:
    case Formulation::kHex20R: return 20;
    case Formulation::kWedge15: return 15;
    case Formulation::kHex8:
    case Formulation::kHex8I: return 8;
    case Formulation::kWedge6: return 6;
  }
  return 0;
}

std::string_view Name(Formulation f) {
  switch (f) {
    case Formulation::kHex20: return "C3D20";
    case Formulation::kHex20R: return "C3D20R";
    case Formulation::kWedge15: return "C3D15";
    case Formulation::kHex8: return "C3D8";
    case Formulation::kHex8I: return "C3D8I";
    case Formulation::kWedge6: return "C3D6";
  }
  return "?";
}

bool IsHex(Formulation f) { return f != Formulation::kWedge15 && f != Formulation::kWedge6; }

void Shape(Formulation f, const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN) {
  switch (f) {
    case Formulation::kHex20:
    case Formulation::kHex20R: Hex20Shape(xi, N, dN); return;
    case Formulation::kWedge15: Wedge15Shape(xi, N, dN); return;
    case Formulation::kHex8:
    case Formulation::kHex8I: Hex8Shape(xi, N, dN); return;
    case Formulation::kWedge6: Wedge6Shape(xi, N, dN); return;
  }
}

const std::vector<QuadPoint>& StiffnessRule(Formulation f) {
  static const std::vector<QuadPoint> g3 = HexGauss(3), g2 = HexGauss(2), w33 = WedgeRule(3, 3),
                                      w32 = WedgeRule(3, 2);
  switch (f) {
    case Formulation::kHex20: return g3;
    case Formulation::kHex20R:
    case Formulation::kHex8:
    case Formulation::kHex8I: return g2;
    case Formulation::kWedge15: return w33;
    case Formulation::kWedge6: return w32;
  }
  return g2;
}

const std::vector<QuadPoint>& MassRule(Formulation f) {
  static const std::vector<QuadPoint> g3 = HexGauss(3), g2 = HexGauss(2), w63 = WedgeRule(6, 3),
                                      w32 = WedgeRule(3, 2);
  switch (f) {
    case Formulation::kHex20:
    case Formulation::kHex20R: return g3;
    case Formulation::kHex8:
    case Formulation::kHex8I: return g2;
    case Formulation::kWedge15: return w63;
    case Formulation::kWedge6: return w32;
  }
  return g3;
}

const std::vector<Eigen::Vector3d>& StressPoints(Formulation f) {
  static const std::vector<Eigen::Vector3d> hex = [] {
    std::vector<Eigen::Vector3d> p;
    const double a = 1.0 / std::sqrt(3.0);
    for (int k = 0; k < 8; ++k) p.push_back(a * Hex20NodeCoords().row(k).transpose());
    return p;
  }();
  // Wedge: the 3-point triangle rule points (2/3, 1/6), (1/6, 2/3), (1/6, 1/6) = 2 L - 1/3 mapped
  // corners, at zeta = -+1/sqrt(3), ordered like the Wedge6 corners.
  static const std::vector<Eigen::Vector3d> wedge = [] {
    std::vector<Eigen::Vector3d> p;
    const double a = 1.0 / std::sqrt(3.0);
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector3d c = Wedge15NodeCoords().row(k).transpose();
      p.emplace_back((c[0] + 1.0 / 3.0) / 2.0, (c[1] + 1.0 / 3.0) / 2.0, a * c[2]);
    }
    return p;
  }();
  return IsHex(f) ? hex : wedge;
}

PointGeometry EvaluateGeometry(Formulation f, const Eigen::MatrixX3d& X, const Eigen::Vector3d& xi) {
  PointGeometry g;
  Eigen::MatrixXd dN;
  Shape(f, xi, g.N, dN);
  const Eigen::Matrix3d J = X.transpose() * dN;  // J_ij = dx_i / dxi_j
  g.det_j = J.determinant();
  if (g.det_j > 0.0) {
    g.G = dN * J.inverse();
  } else {
    g.G = Eigen::MatrixXd::Zero(dN.rows(), 3);
  }
  return g;
}

double MinDetJ(Formulation f, const Eigen::MatrixX3d& X) {
  double m = std::numeric_limits<double>::infinity();
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (const auto* rule : {&StiffnessRule(f), &MassRule(f)}) {
    for (const QuadPoint& q : *rule) {
      Shape(f, q.xi, N, dN);
      m = std::min(m, (X.transpose() * dN).determinant());
    }
  }
  return m;
}

double ElementVolume(Formulation f, const Eigen::MatrixX3d& X) {
  double v = 0.0;
  for (const QuadPoint& q : MassRule(f)) v += q.w * EvaluateGeometry(f, X, q.xi).det_j;
  return v;
}

Eigen::MatrixXd StrainDisplacement(const Eigen::MatrixXd& G) {
  const int n = static_cast<int>(G.rows());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 3 * n);
  for (int a = 0; a < n; ++a) {
    const double gx = G(a, 0), gy = G(a, 1), gz = G(a, 2);
    B(0, 3 * a) = gx;
    B(1, 3 * a + 1) = gy;
    B(2, 3 * a + 2) = gz;
    B(3, 3 * a) = gy;
    B(3, 3 * a + 1) = gx;
    B(4, 3 * a + 1) = gz;
    B(4, 3 * a + 2) = gy;
    B(5, 3 * a) = gz;
    B(5, 3 * a + 2) = gx;
  }
  return B;
}

namespace {

// Shape functions and natural derivatives of a formulation at the points of a rule, computed once.
struct RuleShapes {
  std::vector<Eigen::VectorXd> N;
  std::vector<Eigen::MatrixXd> dN;
};
constexpr int kNumFormulations = 6;

RuleShapes MakeShapes(Formulation f, const std::vector<QuadPoint>& rule) {
  RuleShapes r;
  for (const QuadPoint& q : rule) {
    Eigen::VectorXd N;
    Eigen::MatrixXd dN;
    Shape(f, q.xi, N, dN);
    r.N.push_back(N);
    r.dN.push_back(dN);
  }
  return r;
}

const RuleShapes& CachedShapes(Formulation f, bool mass_rule) {
  static const std::array<RuleShapes, 2 * kNumFormulations> table = [] {
    std::array<RuleShapes, 2 * kNumFormulations> t;
    for (int k = 0; k < kNumFormulations; ++k) {
      const auto g = static_cast<Formulation>(k);
      t[2 * k] = MakeShapes(g, StiffnessRule(g));
      t[2 * k + 1] = MakeShapes(g, MassRule(g));
    }
    return t;
  }();
  return table[2 * static_cast<int>(f) + (mass_rule ? 1 : 0)];
}

// Per-node 3 x 3 blocks K_ab = sum_q w_q B_a^T D B_b with B_a the 6 x 3 strain-displacement block of
// node a (three nonzeros per column), without forming B: 27 multiply-adds per block and point. Only
// the blocks b >= a are integrated; the others follow from the symmetry of D.
Eigen::MatrixXd IntegratedStiffness(Formulation f, const Eigen::MatrixX3d& X, const Matrix6d& D) {
  const int m = NodeCount(f);
  const RuleShapes& sh = CachedShapes(f, false);
  const auto& rule = StiffnessRule(f);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * m, 3 * m);
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 20, 3> G(m, 3);
  std::array<Eigen::Matrix<double, 6, 3>, 20> DB;
  for (std::size_t q = 0; q < rule.size(); ++q) {
    const Eigen::MatrixXd& dN = sh.dN[q];
    const Eigen::Matrix3d J = X.transpose() * dN;  // J_ij = dx_i / dxi_j
    const double det = J.determinant();
    if (!(det > 0.0)) continue;  // as EvaluateGeometry: G = 0 at an inverted point
    G.noalias() = dN * J.inverse();
    const Matrix6d wD = (rule[q].w * det) * D;
    for (int b = 0; b < m; ++b) {
      const double gx = G(b, 0), gy = G(b, 1), gz = G(b, 2);
      DB[b].col(0) = gx * wD.col(0) + gy * wD.col(3) + gz * wD.col(5);
      DB[b].col(1) = gy * wD.col(1) + gx * wD.col(3) + gz * wD.col(4);
      DB[b].col(2) = gz * wD.col(2) + gy * wD.col(4) + gx * wD.col(5);
    }
    for (int b = 0; b < m; ++b) {
      const Eigen::Matrix<double, 6, 3>& db = DB[b];
      for (int a = 0; a <= b; ++a) {
        const double gx = G(a, 0), gy = G(a, 1), gz = G(a, 2);
        auto blk = K.block<3, 3>(3 * a, 3 * b);
        blk.row(0) += gx * db.row(0) + gy * db.row(3) + gz * db.row(5);
        blk.row(1) += gy * db.row(1) + gx * db.row(3) + gz * db.row(4);
        blk.row(2) += gz * db.row(2) + gy * db.row(4) + gx * db.row(5);
      }
    }
  }
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < b; ++a) K.block<3, 3>(3 * b, 3 * a) = K.block<3, 3>(3 * a, 3 * b).transpose();
  return K;
}

}  // namespace

Eigen::MatrixXd ElementStiffness(Formulation f, const Eigen::MatrixX3d& X, const Material& material) {
  const Matrix6d D = material.Elasticity();
  if (f == Formulation::kHex8I) {
    const Hex8IMatrices m = Hex8IBlocks(X, D, nullptr, nullptr);
    const Eigen::MatrixXd K = m.Kuu - m.Kua * m.Kaa.ldlt().solve(m.Kua.transpose());
    return 0.5 * (K + K.transpose());
  }
  if (D == D.transpose()) return IntegratedStiffness(f, X, D);
  const int n = 3 * NodeCount(f);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  for (const QuadPoint& q : StiffnessRule(f)) {
    const PointGeometry g = EvaluateGeometry(f, X, q.xi);
    const Eigen::MatrixXd B = StrainDisplacement(g.G);
    K.noalias() += (q.w * g.det_j) * B.transpose() * (D * B);
  }
  return K;
}

namespace {
// int rho N_a N_b dV (n x n) on the mass rule.
Eigen::MatrixXd ScalarMass(Formulation f, const Eigen::MatrixX3d& X, double rho) {
  const int n = NodeCount(f);
  const RuleShapes& sh = CachedShapes(f, true);
  const auto& rule = MassRule(f);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t q = 0; q < rule.size(); ++q) {
    const double det = (X.transpose() * sh.dN[q]).determinant();
    m.selfadjointView<Eigen::Lower>().rankUpdate(sh.N[q], rho * rule[q].w * det);
  }
  return m.selfadjointView<Eigen::Lower>();
}
Eigen::MatrixXd Kron3(const Eigen::MatrixXd& m, const Eigen::Matrix3d& block) {
  const int n = static_cast<int>(m.rows());
  Eigen::MatrixXd out(3 * n, 3 * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) out.block<3, 3>(3 * a, 3 * b) = m(a, b) * block;
  return out;
}
}  // namespace

Eigen::MatrixXd ElementMass(Formulation f, const Eigen::MatrixX3d& X, const Material& material) {
  return Kron3(ScalarMass(f, X, material.Density()), Eigen::Matrix3d::Identity());
}

Eigen::MatrixXd ElementProjectedMass(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                     const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e = axis.normalized();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - e * e.transpose();
  return Kron3(ScalarMass(f, X, material.Density()), P);
}

Eigen::VectorXd ElementCentrifugalLoad(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                       double omega, const Eigen::Vector3d& axis,
                                       const Eigen::Vector3d& origin) {
  const Eigen::Vector3d e = axis.normalized();
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - e * e.transpose();
  const int n = NodeCount(f);
  Eigen::VectorXd fc = Eigen::VectorXd::Zero(3 * n);
  const double c = material.Density() * omega * omega;
  for (const QuadPoint& q : MassRule(f)) {
    const PointGeometry g = EvaluateGeometry(f, X, q.xi);
    const Eigen::Vector3d x = X.transpose() * g.N;
    const Eigen::Vector3d b = c * P * (x - origin);
    for (int a = 0; a < n; ++a) fc.segment<3>(3 * a) += (q.w * g.det_j * g.N[a]) * b;
  }
  return fc;
}

Eigen::VectorXd ElementBodyLoad(Formulation f, const Eigen::MatrixX3d& X, const Eigen::Vector3d& b) {
  const int n = NodeCount(f);
  Eigen::VectorXd fb = Eigen::VectorXd::Zero(3 * n);
  for (const QuadPoint& q : MassRule(f)) {
    const PointGeometry g = EvaluateGeometry(f, X, q.xi);
    for (int a = 0; a < n; ++a) fb.segment<3>(3 * a) += (q.w * g.det_j * g.N[a]) * b;
  }
  return fb;
}

Eigen::MatrixXd ElementGeometricStiffness(Formulation f, const Eigen::MatrixX3d& X,
                                          const std::vector<Vector6d>& prestress) {
  const auto& rule = StiffnessRule(f);
  HF_VERIFY(prestress.size() == rule.size(), "prestress given at " << prestress.size() << " points, "
                                                                    << Name(f) << " needs " << rule.size());
  const int n = NodeCount(f);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t k = 0; k < rule.size(); ++k) {
    const PointGeometry g = EvaluateGeometry(f, X, rule[k].xi);
    h.noalias() += (rule[k].w * g.det_j) * g.G * StressTensor(prestress[k]) * g.G.transpose();
  }
  return Kron3(h, Eigen::Matrix3d::Identity());
}

std::vector<Vector6d> ElementStresses(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                      const Eigen::VectorXd& u_e, const std::vector<Eigen::Vector3d>& points) {
  const Matrix6d D = material.Elasticity();
  std::vector<Vector6d> out;
  out.reserve(points.size());
  Eigen::VectorXd alpha;
  Eigen::Matrix3d j0_inv;
  double det_j0 = 0.0;
  if (f == Formulation::kHex8I) {
    const Hex8IMatrices m = Hex8IBlocks(X, D, &j0_inv, &det_j0);
    alpha = -m.Kaa.ldlt().solve(m.Kua.transpose() * u_e);
  }
  for (const Eigen::Vector3d& xi : points) {
    const PointGeometry g = EvaluateGeometry(f, X, xi);
    Vector6d strain = StrainDisplacement(g.G) * u_e;
    if (f == Formulation::kHex8I) {
      strain += StrainDisplacement(IncompatibleGradients(xi, j0_inv, det_j0, g.det_j)) * alpha;
    }
    out.push_back(D * strain);
  }
  return out;
}

int FaceCount(Formulation f) { return IsHex(f) ? 6 : 5; }

std::vector<int> FaceNodes(Formulation f, int face) {
  const FaceDef& d = GetFace(f, face);
  const Eigen::MatrixXd c = NodeCoords(f);
  const double offset = d.outward.dot(d.base);
  std::vector<int> nodes;
  for (int a = 0; a < c.rows(); ++a) {
    if (std::abs(d.outward.dot(c.row(a).transpose()) - offset) < 1e-12) nodes.push_back(a);
  }
  return nodes;
}

namespace {
// Calls visit(x, n_unit, dA_weight, N) at the face quadrature points.
template <typename Visit>
void IntegrateFace(Formulation f, const Eigen::MatrixX3d& X, int face, Visit&& visit) {
  const FaceDef& d = GetFace(f, face);
  const double sign = d.a.cross(d.b).dot(d.outward) > 0.0 ? 1.0 : -1.0;
  std::vector<std::array<double, 3>> pts;  // s, t, weight
  if (d.triangle) {
    for (const QuadPoint& q : WedgeRule(6, 1)) pts.push_back({q.xi[0], q.xi[1], q.w / 2.0});
  } else {
    std::vector<double> x, w;
    GaussLegendre(3, x, w);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) pts.push_back({x[i], x[j], w[i] * w[j]});
  }
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (const auto& p : pts) {
    const Eigen::Vector3d xi = d.base + p[0] * d.a + p[1] * d.b;
    Shape(f, xi, N, dN);
    const Eigen::Matrix3d J = X.transpose() * dN;
    const Eigen::Vector3d nv = sign * (J * d.a).cross(J * d.b);
    const double len = nv.norm();
    visit(Eigen::Vector3d(X.transpose() * N), Eigen::Vector3d(nv / len), p[2] * len, N);
  }
}
}  // namespace

Eigen::VectorXd ElementFaceLoad(Formulation f, const Eigen::MatrixX3d& X, int face,
                                const TractionFunction& traction) {
  const int n = NodeCount(f);
  Eigen::VectorXd fe = Eigen::VectorXd::Zero(3 * n);
  IntegrateFace(f, X, face,
                [&](const Eigen::Vector3d& x, const Eigen::Vector3d& nrm, double w, const Eigen::VectorXd& N) {
                  const Eigen::Vector3d t = traction(x, nrm);
                  for (int a = 0; a < n; ++a) fe.segment<3>(3 * a) += (w * N[a]) * t;
                });
  // Nodes off the face carry N = 0 on it; clean round-off.
  Eigen::VectorXd out = Eigen::VectorXd::Zero(3 * n);
  for (int a : FaceNodes(f, face)) out.segment<3>(3 * a) = fe.segment<3>(3 * a);
  return out;
}

Eigen::VectorXd ElementPressureLoad(Formulation f, const Eigen::MatrixX3d& X, int face,
                                    const std::function<double(const Eigen::Vector3d&)>& pressure) {
  return ElementFaceLoad(f, X, face, [&](const Eigen::Vector3d& x, const Eigen::Vector3d& n) {
    return Eigen::Vector3d(-pressure(x) * n);
  });
}

double FaceArea(Formulation f, const Eigen::MatrixX3d& X, int face) {
  double area = 0.0;
  IntegrateFace(f, X, face,
                [&](const Eigen::Vector3d&, const Eigen::Vector3d&, double w, const Eigen::VectorXd&) { area += w; });
  return area;
}

}  // namespace hf

#include <cmath>
#include <limits>

#include "parametrization/core/error.hpp"
#include "parametrization/core/shape_functions.hpp"
#include "parametrization/meshing/solid_mesh.hpp"

namespace hf {

int NodesPerElement(ElementType t) {
  switch (t) {
    case ElementType::kHex20: return 20;
    case ElementType::kWedge15: return 15;
    case ElementType::kHex8: return 8;
    case ElementType::kWedge6: return 6;
  }
  return 0;
}

std::string ToString(ElementType t) {
  switch (t) {
    case ElementType::kHex20: return "hex20";
    case ElementType::kWedge15: return "wedge15";
    case ElementType::kHex8: return "hex8";
    case ElementType::kWedge6: return "wedge6";
  }
  return "?";
}

namespace {

// Node lattice with half-integer indices: a in [0, 2N] (chord), b in [0, 2MR] (span),
// c in [0, 2L] (thickness, 0 = face, 2L = back). Even index = grid line, odd = mid-edge.
class Lattice {
 public:
  Lattice(const BladeSurface& s, const PanelMesh& pm, const MeshOptions& o, SolidMesh& out)
      : s_(s), pm_(pm), o_(o), out_(out), n_(o.chordwise_panels / 2), mr_(o.spanwise_panels),
        l_(o.fe_layers), ids_(static_cast<std::size_t>(2 * n_ + 1) * (2 * mr_ + 1) * (2 * l_ + 1), -1) {
    // The outer corner nodes first, in BEM order: solid node id == BEM key-blade node id.
    out_.nodes.assign(pm.nodes.begin(), pm.nodes.begin() + pm.nodes_per_blade);
    out_.bem_nodes = pm.nodes_per_blade;
    out_.node_param.resize(out_.nodes.size());
    for (int j = 0; j <= mr_; ++j)
      for (int i = 0; i <= n_; ++i)
        for (Side side : {Side::kFace, Side::kBack}) {
          const int id = pm.BladeNode(pm.RingIndex(side, i), j);
          int c = side == Side::kFace ? 0 : 2 * l_;
          out_.node_param[id] = Param(2 * i, 2 * j, c);
          Canonical(2 * i, c);
          ids_[Index(2 * i, 2 * j, c)] = id;
        }
  }

  // Node id at lattice point (a, b, c), created on first use.
  int Node(int a, int b, int c) {
    Canonical(a, c);
    int& id = ids_[Index(a, b, c)];
    if (id < 0) {
      out_.nodes.push_back(Position(a, b, c));
      out_.node_param.push_back(Param(a, b, c));
      id = static_cast<int>(out_.nodes.size()) - 1;
    }
    return id;
  }

 private:
  std::size_t Index(int a, int b, int c) const {
    return (static_cast<std::size_t>(a) * (2 * mr_ + 1) + b) * (2 * l_ + 1) + c;
  }
  // A closed LE (a = 0) or TE (a = 2N) is one node through the thickness.
  void Canonical(int a, int& c) const {
    if ((a == 0 && s_.closed_leading_edge()) || (a == 2 * n_ && s_.closed_trailing_edge())) c = 0;
  }
  bool Collapsed(int a) const {
    return (a == 0 && s_.closed_leading_edge()) || (a == 2 * n_ && s_.closed_trailing_edge());
  }
  Eigen::Vector3d Param(int a, int b, int c) const {
    return {LatticeParameter(o_.chordwise_spacing, a, n_), LatticeParameter(o_.spanwise_spacing, b, mr_),
            Collapsed(a) ? 0.5 : double(c) / (2 * l_)};
  }
  Vec3 Position(int a, int b, int c) const {
    const double x = LatticeParameter(o_.chordwise_spacing, a, n_);
    const double eta = LatticeParameter(o_.spanwise_spacing, b, mr_);
    if ((a == 0 && s_.closed_leading_edge()) || (a == 2 * n_ && s_.closed_trailing_edge()))
      return s_.Point(Side::kFace, x, eta);  // thickness zero: face = back = mean line
    const Vec3 f = s_.Point(Side::kFace, x, eta);
    if (c == 0) return f;
    const Vec3 bk = s_.Point(Side::kBack, x, eta);
    if (c == 2 * l_) return bk;
    return s_.ThroughThickness(f, bk, double(c) / (2 * l_));
  }

  const BladeSurface& s_;
  const PanelMesh& pm_;
  const MeshOptions& o_;
  SolidMesh& out_;
  int n_, mr_, l_;
  std::vector<int> ids_;
};

}  // namespace

SolidMesh BuildSolidMesh(const BladeSurface& surface, const PanelMesh& pm, const MeshOptions& o) {
  o.Validate();
  HF_VERIFY(pm.chordwise_panels == o.chordwise_panels && pm.spanwise_panels == o.spanwise_panels,
            "BuildSolidMesh: the panel mesh was built with other options");
  SolidMesh m;
  m.layers = o.fe_layers;
  m.element_kind = o.fe_element;
  m.quadratic = o.fe_element == FeElement::kHex20R || o.fe_element == FeElement::kHex20;
  Lattice lat(surface, pm, o, m);
  const int n = o.chordwise_panels / 2, mr = o.spanwise_panels, nl = o.fe_layers;
  const bool le = surface.closed_leading_edge(), te = surface.closed_trailing_edge();
  const Eigen::MatrixXd& hc = Hex20NodeCoords();
  const Eigen::MatrixXd& wc = Wedge15NodeCoords();
  const int hex_nodes = m.quadratic ? 20 : 8, wedge_nodes = m.quadratic ? 15 : 6;

  for (int j = 0; j < mr; ++j)
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < nl; ++l) {
        SolidElement e;
        e.chord_index = i;
        e.strip = j;
        e.layer = l;
        const bool le_wedge = le && i == 0, te_wedge = te && i == n - 1;
        if (!le_wedge && !te_wedge) {
          e.type = m.quadratic ? ElementType::kHex20 : ElementType::kHex8;
          for (int q = 0; q < hex_nodes; ++q)
            e.nodes.push_back(lat.Node(2 * i + 1 + int(hc(q, 0)), 2 * j + 1 + int(hc(q, 1)),
                                       2 * l + 1 + int(hc(q, 2))));
        } else {
          // Wedge: triangle (L1, L2, L3) in the chord-thickness plane, extruded along the span.
          // LE: node 1 = LE, node 2 = station 1 upper level, node 3 = station 1 lower level.
          // TE: node 1 = TE, node 2 = station N-1 lower level, node 3 = station N-1 upper level.
          // (Orders chosen so that det J > 0 with the span as the wedge's zeta axis.)
          e.type = m.quadratic ? ElementType::kWedge15 : ElementType::kWedge6;
          const int lo = 2 * l, hi = 2 * l + 2;
          for (int q = 0; q < wedge_nodes; ++q) {
            const double l1 = wc(q, 0), l2 = wc(q, 1), l3 = 1 - l1 - l2;
            const int b = 2 * j + 1 + int(wc(q, 2));
            int a, c;
            const double c2 = le_wedge ? hi : lo, c3 = le_wedge ? lo : hi;
            c = (l2 + l3) > 0 ? int(std::lround((l2 * c2 + l3 * c3) / (l2 + l3))) : 0;
            a = le_wedge ? int(std::lround(2 * (1 - l1))) : 2 * n - int(std::lround(2 * (1 - l1)));
            e.nodes.push_back(lat.Node(a, b, c));
          }
        }
        m.elements.push_back(std::move(e));
      }
  // Clamped root: every node on the root section (eta = 0, lattice b = 0).
  std::vector<char> at_root(m.nodes.size(), 0);
  for (const auto& e : m.elements) {
    if (e.strip != 0) continue;
    const int nn = static_cast<int>(e.nodes.size());
    for (int q = 0; q < nn; ++q) {
      const bool hex = e.type == ElementType::kHex20 || e.type == ElementType::kHex8;
      const double eta_nat = hex ? hc(q, 1) : wc(q, 2);
      if (eta_nat == -1) at_root[e.nodes[q]] = 1;
    }
  }
  for (int v = 0; v < static_cast<int>(m.nodes.size()); ++v)
    if (at_root[v]) m.clamped_nodes.push_back(v);
  return m;
}

namespace {
using ShapeFn = void (*)(const Eigen::Vector3d&, Eigen::VectorXd&, Eigen::MatrixXd&);
ShapeFn ShapeOf(ElementType t) {
  switch (t) {
    case ElementType::kHex20: return Hex20Shape;
    case ElementType::kWedge15: return Wedge15Shape;
    case ElementType::kHex8: return Hex8Shape;
    case ElementType::kWedge6: return Wedge6Shape;
  }
  return Hex20Shape;
}
bool IsHex(ElementType t) { return t == ElementType::kHex20 || t == ElementType::kHex8; }

double DetJ(const SolidMesh& m, const SolidElement& e, const Eigen::Vector3d& xi) {
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  ShapeOf(e.type)(xi, N, dN);
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (std::size_t a = 0; a < e.nodes.size(); ++a) J += m.nodes[e.nodes[a]] * dN.row(a);
  return J.determinant();
}
}  // namespace

JacobianReport CheckJacobians(const SolidMesh& m) {
  JacobianReport r;
  r.min_det = std::numeric_limits<double>::infinity();
  const auto h2 = HexGauss(2), h3 = HexGauss(3), w9 = WedgeRule(3, 3), w18 = WedgeRule(6, 3);
  for (int id = 0; id < static_cast<int>(m.elements.size()); ++id) {
    const auto& e = m.elements[id];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const bool hex = IsHex(e.type);
    for (const std::vector<QuadPoint>* rule : {hex ? &h2 : &w9, hex ? &h3 : &w18})
      for (const auto& q : *rule) {
        double d = DetJ(m, e, q.xi);
        if (!std::isfinite(d)) d = -std::numeric_limits<double>::infinity();  // NaN/inf: invalid
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    if (lo <= 0) ++r.non_positive;
    if (lo < r.min_det) {
      r.min_det = lo;
      r.min_det_element = id;
    }
    const double ratio = hi > 0 ? lo / hi : -1.0;
    if (ratio < r.worst_ratio || r.worst_ratio_element < 0) {
      r.worst_ratio = ratio;
      r.worst_ratio_element = id;
    }
  }
  return r;
}

double SolidVolume(const SolidMesh& m) {
  const auto h = HexGauss(4), w = WedgeRule(7, 4);
  double v = 0;
  for (const auto& e : m.elements)
    for (const auto& q : IsHex(e.type) ? h : w) v += q.w * DetJ(m, e, q.xi);
  return v;
}

}  // namespace hf

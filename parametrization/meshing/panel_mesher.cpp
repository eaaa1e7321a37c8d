#include <algorithm>
#include <cmath>

#include "parametrization/core/error.hpp"
#include "parametrization/geometry/interpolation.hpp"
#include "parametrization/meshing/panel_mesh.hpp"

namespace hf {

int PanelMesh::RingIndex(Side side, int i) const {
  // Ring layout: face i = N..0 (ring 0..N), then back i = i0..i1 (i0 = 1 when the LE is closed,
  // i1 = N-1 when the TE is closed); a closed edge is one shared node.
  const int n = chord_stations - 1;
  if (side == Side::kFace) return n - i;
  if (i == 0 && leading_edge_closed) return n;
  if (i == n && trailing_edge_closed) return 0;
  return (n + 1) + i - (leading_edge_closed ? 1 : 0);
}

std::vector<int> PanelMesh::PanelsOfKind(PanelKind kind) const {
  std::vector<int> ids;
  for (int p = 0; p < static_cast<int>(panels.size()); ++p)
    if (panels[p].kind == kind) ids.push_back(p);
  return ids;
}

Vec3 PanelMesh::VectorArea(const std::vector<int>& ids) const {
  Vec3 s = Vec3::Zero();
  for (int p : ids) s += panels[p].normal * panels[p].area;
  return s;
}

double PanelMesh::EnclosedVolume(const std::vector<int>& ids) const {
  // V = 1/3 sum_p int_0^1 int_0^1 x . (x_u x x_v) du dv on the bilinear patch x(u, v); the
  // integrand is of degree 2 in u and v, so 2x2 Gauss is exact.
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (int p : ids) {
    const auto& nd = panels[p].nodes;
    const Vec3 &x1 = nodes[nd[0]], &x2 = nodes[nd[1]], &x3 = nodes[nd[2]], &x4 = nodes[nd[3]];
    for (double u : g)
      for (double w : g) {
        const Vec3 x = (1 - u) * (1 - w) * x1 + u * (1 - w) * x2 + u * w * x3 + (1 - u) * w * x4;
        const Vec3 xu = (1 - w) * (x2 - x1) + w * (x3 - x4);
        const Vec3 xv = (1 - u) * (x4 - x1) + u * (x3 - x2);
        v += 0.25 * x.dot(xu.cross(xv));
      }
  }
  return v / 3.0;
}

double PanelMesh::BladeVolume(int blade) const {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0;
  for (const auto& p : panels) {
    if (p.kind != PanelKind::kBlade || p.blade != blade) continue;
    const Vec3 &x1 = nodes[p.nodes[0]], &x2 = nodes[p.nodes[1]], &x3 = nodes[p.nodes[2]], &x4 = nodes[p.nodes[3]];
    for (double u : g)
      for (double w : g) {
        const Vec3 x = (1 - u) * (1 - w) * x1 + u * (1 - w) * x2 + u * w * x3 + (1 - u) * w * x4;
        const Vec3 xu = (1 - w) * (x2 - x1) + w * (x3 - x4);
        const Vec3 xv = (1 - u) * (x4 - x1) + u * (x3 - x2);
        v += 0.25 * x[0] * xu.cross(xv)[0];
      }
  }
  return v;
}

void UpdatePanelGeometry(PanelMesh& mesh) {
  for (auto& p : mesh.panels) {
    const Vec3 &x1 = mesh.nodes[p.nodes[0]], &x2 = mesh.nodes[p.nodes[1]],
               &x3 = mesh.nodes[p.nodes[2]], &x4 = mesh.nodes[p.nodes[3]];
    p.centroid = 0.25 * (x1 + x2 + x3 + x4);
    const Vec3 a = 0.5 * (x3 - x1).cross(x4 - x2);
    p.area = a.norm();
    p.normal = p.area > 0 ? Vec3(a / p.area) : Vec3::Zero();
    Vec3 tc = 0.5 * ((x2 + x3) - (x1 + x4));
    Vec3 ts = 0.5 * ((x3 + x4) - (x1 + x2));
    tc -= tc.dot(p.normal) * p.normal;
    ts -= ts.dot(p.normal) * p.normal;
    p.tangent_chord = tc.norm() > 0 ? Vec3(tc.normalized()) : Vec3::Zero();
    p.tangent_span = ts.norm() > 0 ? Vec3(ts.normalized()) : Vec3::Zero();
  }
}

namespace {

struct RingEntry {
  Side side;
  int i;
};

std::vector<RingEntry> MakeRing(int n, bool closed_le, bool closed_te) {
  std::vector<RingEntry> ring;
  for (int i = n; i >= 0; --i) ring.push_back({Side::kFace, i});
  for (int i = closed_le ? 1 : 0; i <= (closed_te ? n - 1 : n); ++i) ring.push_back({Side::kBack, i});
  return ring;
}

Panel MakePanel(int a, int b, int c, int d, PanelKind kind, PanelSide side, int blade, int strip,
                int index) {
  Panel p;
  p.nodes = {a, b, c, d};
  p.kind = kind;
  p.side = side;
  p.blade = blade;
  p.strip = strip;
  p.chord_index = index;
  return p;
}

double Radius(const Vec3& x) { return std::hypot(x[1], x[2]); }
double Angle(const Vec3& x) { return std::atan2(x[2], x[1]); }

}  // namespace

PanelMesh BuildPanelMesh(const BladeSurface& surface, const MeshOptions& o) {
  o.Validate();
  const int n = o.chordwise_panels / 2, mr = o.spanwise_panels, z = surface.blades();
  const bool le = surface.closed_leading_edge(), te = surface.closed_trailing_edge();
  HF_INPUT_CHECK(!o.hub.enabled || surface.is_propeller(), "hub.enabled",
                 "a hub is only meshed for propellers");
  HF_INPUT_CHECK(!o.hub.enabled || (le && te), "hub.enabled",
                 "the hub mesh needs a sharp leading and trailing edge (section.trailing_edge: closed)");

  PanelMesh m;
  m.blades = z;
  m.leading_edge_closed = le;
  m.trailing_edge_closed = te;
  m.chord_stations = n + 1;
  m.chordwise_panels = 2 * n;
  m.spanwise_panels = mr;
  const auto ring = MakeRing(n, le, te);
  const int k_ring = static_cast<int>(ring.size());
  m.ring_nodes = k_ring;
  m.nodes_per_blade = k_ring * (mr + 1);
  for (int i = 0; i <= n; ++i) m.xc.push_back(SpacingParameter(o.chordwise_spacing, double(i) / n));
  for (int j = 0; j <= mr; ++j) m.eta.push_back(SpacingParameter(o.spanwise_spacing, double(j) / mr));

  // Blade nodes: key blade evaluated once, the others rotated.
  std::vector<Vec3> key(m.nodes_per_blade);
  for (int j = 0; j <= mr; ++j)
    for (int k = 0; k < k_ring; ++k)
      key[j * k_ring + k] = surface.Point(ring[k].side, m.xc[ring[k].i], m.eta[j]);
  m.nodes.reserve(static_cast<std::size_t>(z) * m.nodes_per_blade);
  for (int b = 0; b < z; ++b)
    for (const Vec3& x : key) m.nodes.push_back(RotateToBlade(x, b, z));

  // Blade surface panels (and blunt-edge panels).
  auto panel_side = [&](int k) {
    if (k < n) return PanelSide::kFace;
    if (!le && k == n) return PanelSide::kEdge;
    if (k < n + (le ? 0 : 1) + n) return PanelSide::kBack;
    return PanelSide::kEdge;
  };
  for (int b = 0; b < z; ++b)
    for (int j = 0; j < mr; ++j)
      for (int k = 0; k < k_ring; ++k) {
        const int k1 = (k + 1) % k_ring;
        m.panels.push_back(MakePanel(m.BladeNode(k, j, b), m.BladeNode(k1, j, b), m.BladeNode(k1, j + 1, b),
                                     m.BladeNode(k, j + 1, b), PanelKind::kBlade, panel_side(k), b, j, k));
      }
  // Tip cap (always: the tip is cut at a finite chord) and root cap (no hub).
  for (int b = 0; b < z; ++b)
    for (int i = 0; i < n; ++i) {
      const int f0 = m.BladeNode(m.RingIndex(Side::kFace, i), mr, b), f1 = m.BladeNode(m.RingIndex(Side::kFace, i + 1), mr, b);
      const int b0 = m.BladeNode(m.RingIndex(Side::kBack, i), mr, b), b1 = m.BladeNode(m.RingIndex(Side::kBack, i + 1), mr, b);
      m.panels.push_back(MakePanel(f0, b0, b1, f1, PanelKind::kTipCap, PanelSide::kCap, b, mr, i));
    }
  if (!o.hub.enabled && o.root_cap)
    for (int b = 0; b < z; ++b)
      for (int i = 0; i < n; ++i) {
        const int f0 = m.BladeNode(m.RingIndex(Side::kFace, i), 0, b), f1 = m.BladeNode(m.RingIndex(Side::kFace, i + 1), 0, b);
        const int b0 = m.BladeNode(m.RingIndex(Side::kBack, i), 0, b), b1 = m.BladeNode(m.RingIndex(Side::kBack, i + 1), 0, b);
        m.panels.push_back(MakePanel(f0, f1, b1, b0, PanelKind::kRootCap, PanelSide::kCap, b, 0, i));
      }

  // Hub: for blade b, the sector between its back and the face of blade b+1 (sharing their root nodes).
  if (o.hub.enabled) {
    const auto* prop = dynamic_cast<const PropellerSurface*>(&surface);
    HF_VERIFY(prop != nullptr, "hub requires a PropellerSurface");
    const double d = prop->params().diameter, rh = prop->params().hub_ratio * prop->params().radius();
    const int nh = o.hub.circumferential_panels, nu = o.hub.upstream_panels, nd = o.hub.downstream_panels;
    const double lu = o.hub.upstream_over_D * d, ld = o.hub.downstream_over_D * d, ln = o.hub.nose_over_D * d;
    const double x_le = key[m.RingIndex(Side::kFace, 0)][0], x_te = key[m.RingIndex(Side::kFace, n)][0];
    const int apex_up = static_cast<int>(m.nodes.size());
    m.nodes.push_back(Vec3(x_le - lu, 0, 0));
    const int apex_down = static_cast<int>(m.nodes.size());
    m.nodes.push_back(Vec3(x_te + ld, 0, 0));
    // r(s) along an end region of length L: cylinder, then an elliptic closure of length ln.
    auto end_radius = [&](double s, double len) {
      const double a = s * len - (len - ln);
      return a <= 0 ? rh : rh * std::sqrt(std::max(0.0, 1.0 - (a / ln) * (a / ln)));
    };
    auto add_node = [&](double x, double r, double th) {
      m.nodes.push_back(Vec3(x, r * std::cos(th), r * std::sin(th)));
      return static_cast<int>(m.nodes.size()) - 1;
    };
    auto add_hub_panel = [&](int a, int b, int c, int e, int blade, int index) {
      Panel p = MakePanel(a, b, c, e, PanelKind::kHub, PanelSide::kHub, blade, 0, index);
      // orient outwards (into the fluid): away from the shaft axis
      const Vec3 cen = 0.25 * (m.nodes[a] + m.nodes[b] + m.nodes[c] + m.nodes[e]);
      const Vec3 nrm = (m.nodes[c] - m.nodes[a]).cross(m.nodes[e] - m.nodes[b]);
      if (nrm.dot(Vec3(0, cen[1], cen[2])) < 0) p.nodes = {a, e, c, b};
      m.panels.push_back(p);
    };
    for (int b = 0; b < z; ++b) {
      const int bn = (b + 1) % z;
      // grid[i][c]: blade region, i = 0..n chord stations, c = 0..nh
      std::vector<std::vector<int>> grid(n + 1, std::vector<int>(nh + 1));
      std::vector<double> th_row_le(nh + 1), th_row_te(nh + 1);
      for (int i = 0; i <= n; ++i) {
        const int ib = m.BladeNode(m.RingIndex(Side::kBack, i), 0, b);
        const int jf = m.BladeNode(m.RingIndex(Side::kFace, i), 0, bn);
        const Vec3 &pb = m.nodes[ib], &pf = m.nodes[jf];
        const double tb = Angle(pb);
        double tf = Angle(pf);
        while (tf <= tb) tf += kTwoPi;
        while (tf > tb + kTwoPi) tf -= kTwoPi;
        for (int c = 0; c <= nh; ++c) {
          const double t = double(c) / nh, th = (1 - t) * tb + t * tf;
          if (c == 0) grid[i][c] = ib;
          else if (c == nh) grid[i][c] = jf;
          else grid[i][c] = add_node((1 - t) * pb[0] + t * pf[0], rh, th);
          if (i == 0) th_row_le[c] = th;
          if (i == n) th_row_te[c] = th;
        }
      }
      int idx = 0;
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < nh; ++c)
          add_hub_panel(grid[i][c], grid[i][c + 1], grid[i + 1][c + 1], grid[i + 1][c], b, idx++);
      // end regions: rows l = 0 (blade LE/TE row) .. nu/nd (apex)
      auto end_region = [&](const std::vector<int>& row0, const std::vector<double>& th, double x0,
                            double len, int nl, double dir, int apex) {
        std::vector<int> prev = row0;
        for (int l = 1; l <= nl; ++l) {
          const double s = double(l) / nl;
          std::vector<int> cur(nh + 1);
          for (int c = 0; c <= nh; ++c) {
            if (l == nl) cur[c] = apex;
            else cur[c] = add_node(x0 + dir * s * len, end_radius(s, len), th[c]);
          }
          for (int c = 0; c < nh; ++c) add_hub_panel(prev[c], prev[c + 1], cur[c + 1], cur[c], b, idx++);
          prev = cur;
        }
      };
      end_region(grid[0], th_row_le, x_le, lu, nu, -1.0, apex_up);
      end_region(grid[n], th_row_te, x_te, ld, nd, +1.0, apex_down);
    }
  }
  // The end-region edge lines c = 0 and c = nh of neighbouring sectors coincide geometrically but
  // were created twice; merge them so the hub is watertight.
  if (o.hub.enabled) {
    // c = nh of sector b and c = 0 of sector b+1 are both placed at the same (x, r, theta) modulo
    // 2 pi: merge nodes closer than 1e-12 D among the hub nodes added above.
    const int first_hub = z * m.nodes_per_blade;
    std::vector<int> remap(m.nodes.size());
    for (std::size_t i = 0; i < remap.size(); ++i) remap[i] = static_cast<int>(i);
    const auto* prop = dynamic_cast<const PropellerSurface*>(&surface);
    const double tol = 1e-12 * prop->params().diameter;
    std::vector<int> ids;
    for (int i = first_hub; i < static_cast<int>(m.nodes.size()); ++i) ids.push_back(i);
    std::sort(ids.begin(), ids.end(), [&](int a, int b) { return m.nodes[a][0] < m.nodes[b][0]; });
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size() && m.nodes[ids[b]][0] - m.nodes[ids[a]][0] <= tol; ++b)
        if ((m.nodes[ids[a]] - m.nodes[ids[b]]).norm() <= tol) {
          const int lo = std::min(remap[ids[a]], remap[ids[b]]);
          remap[ids[a]] = remap[ids[b]] = lo;
        }
    for (auto& p : m.panels)
      if (p.kind == PanelKind::kHub)
        for (int& v : p.nodes) v = remap[v];
  }

  // Helical trailing wakes from the (sharp) trailing edge of each blade.
  if (surface.is_propeller() && o.wake.enabled && te) {
    const auto* prop = dynamic_cast<const PropellerSurface*>(&surface);
    const double d = prop->params().diameter;
    const int nw = std::max(1, static_cast<int>(std::lround(o.wake.revolutions * 360.0 / o.wake.panel_angle_deg)));
    const double dpsi = o.wake.panel_angle_deg * kDegToRad;
    m.wake_panels_per_strip = nw;
    const CubicSpline wake_table = o.wake.pitch == "table"
                                       ? CubicSpline(o.wake.table_r_over_R, o.wake.table_pitch_over_D)
                                       : CubicSpline({0.0, 1.0}, {1.0, 1.0});
    for (int b = 0; b < z; ++b) {
      // wake node (a, j): a = 0 is the TE node itself
      std::vector<std::vector<int>> w(mr + 1, std::vector<int>(nw + 1));
      for (int j = 0; j <= mr; ++j) {
        const int te_node = m.BladeNode(0, j, b);
        const Vec3 p = m.nodes[te_node];
        const double r = Radius(p), th = Angle(p);
        const double rr = prop->RadiusRatio(m.eta[j]);
        double pw = prop->params().pitch(rr) * d;  // geometric
        if (o.wake.pitch == "constant") pw = o.wake.pitch_over_D * d;
        if (o.wake.pitch == "table") pw = wake_table.Value(rr) * d;
        w[j][0] = te_node;
        for (int a = 1; a <= nw; ++a) {
          const double psi = a * dpsi;
          m.nodes.push_back(Vec3(p[0] + pw * psi / kTwoPi, r * std::cos(th + psi), r * std::sin(th + psi)));
          w[j][a] = static_cast<int>(m.nodes.size()) - 1;
        }
      }
      for (int j = 0; j < mr; ++j)
        for (int a = 0; a < nw; ++a)
          m.panels.push_back(MakePanel(w[j][a], w[j][a + 1], w[j + 1][a + 1], w[j + 1][a], PanelKind::kWake,
                                       PanelSide::kWake, b, j, a));
    }
  }
  UpdatePanelGeometry(m);
  return m;
}

}  // namespace hf

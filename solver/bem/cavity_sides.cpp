#include "solver/bem/cavity_sides.hpp"

#include <algorithm>
#include <cmath>

namespace hf {

namespace {

/// Unit in-plane normal to t towards the tip: the spanwise tangent v without its part along t.
Vec3 InPlaneNormal(const Vec3& t, const Vec3& v) {
  const Vec3 w = v - v.dot(t) * t;
  return w.norm() > 1e-12 ? Vec3(w.normalized()) : Vec3::Zero();
}

}  // namespace

std::vector<SideGeometry> BuildSides(const CavitySurface& s, const std::vector<int>& offsets, const CavityWake* wake,
                                     int cell_base) {
  std::vector<SideGeometry> out;
  for (std::size_t m = 0; m < s.rings.size(); ++m) {
    const CavityRing& r = s.rings[m];
    const int kk = static_cast<int>(r.unknown.size());
    for (Side side : {Side::kBack, Side::kFace}) {
      SideGeometry g;
      g.ring = static_cast<int>(m);
      g.side = side;
      const bool back = side == Side::kBack;
      const int offset = offsets[out.size()];
      // ring index of the detachment edge, and the direction downstream (+1 back, -1 face)
      const int d = back ? r.le_edge + offset : r.le_edge - offset, dir = back ? 1 : -1;
      const int n = back ? kk - d : d;
      const double x0 = r.edge[d];
      for (int i = 0; i < n; ++i) {
        const int k = back ? d + i : d - 1 - i;
        g.panel.push_back(r.unknown[k]);
        g.point.push_back(s.point[r.unknown[k]]);
        g.xc.push_back(dir * (r.centre[k] - x0));
        g.t.push_back(back ? s.chord_tangent[r.unknown[k]] : Vec3(-s.chord_tangent[r.unknown[k]]));
        const Vec3& v = s.span_tangent[r.unknown[k]];
        g.skew = std::max(g.skew, std::abs(g.t.back().dot(v)));
        g.w.push_back(InPlaneNormal(g.t.back(), v));
      }
      for (int i = 0; i <= n; ++i) g.xe.push_back(dir * (r.edge[d + dir * i] - x0));
      g.body = n;
      if (wake != nullptr && m < wake->cells.size()) {
        const double te = g.xe.back();
        const std::vector<int>& cells = wake->cells[m];
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const int cell = cells[c];
          g.panel.push_back(cell_base + cell);
          g.point.push_back(wake->point[cell]);
          g.xc.push_back(te + wake->centre[m][c]);
          g.xe.push_back(te + wake->edge[m][c + 1]);
          g.t.push_back(wake->tangent[cell]);
          g.w.push_back(InPlaneNormal(wake->tangent[cell], wake->span_tangent[cell]));
        }
      }
      for (int a = 0; a < 3; ++a) {
        const int k = back ? d - 1 - a : d + a;
        g.up[a] = r.unknown[k];
        g.up_xi[a] = dir * (r.centre[k] - x0);
      }
      g.total = g.xe[n];
      g.offset = offset;
      g.detachment = dir * (x0 - r.edge[r.le_edge]);
      g.inboard = m > 0 ? static_cast<int>(out.size()) - 2 : -1;
      g.outboard = m + 1 < s.rings.size() ? static_cast<int>(out.size()) + 2 : -1;
      out.push_back(std::move(g));
    }
  }
  return out;
}

/// The cavity end of a length: panel e and its cavitating fraction f.
void EndPanel(const SideGeometry& g, double l, int* e, double* f) {
  const int n = static_cast<int>(g.panel.size());
  int k = static_cast<int>(std::upper_bound(g.xe.begin(), g.xe.end(), l) - g.xe.begin()) - 1;
  k = std::clamp(k, 1, n - 1);
  *e = k;
  *f = std::clamp((l - g.xe[k]) / (g.xe[k + 1] - g.xe[k]), 0.0, 1.0);
}

}  // namespace hf

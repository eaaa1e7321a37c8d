#include "solver/bem/surface_velocity.hpp"

#include <cmath>

namespace hf {

double QuadraticSlope(double x0, double x1, double x2, double f0, double f1, double f2, double x_t) {
  // Derivatives of the Lagrange basis polynomials at x_t.
  const double l0 = (2 * x_t - x1 - x2) / ((x0 - x1) * (x0 - x2));
  const double l1 = (2 * x_t - x0 - x2) / ((x1 - x0) * (x1 - x2));
  const double l2 = (2 * x_t - x0 - x1) / ((x2 - x0) * (x2 - x1));
  return l0 * f0 + l1 * f1 + l2 * f2;
}

namespace {

/// Surface arclength between the control points of two adjacent panels a, b of a grid line:
/// |c_a - m| + |m - c_b| with m the midpoint of their shared edge (nodes e0, e1). Around the
/// leading edge this is the distance along the section (the straight chord between the two LE
/// control points is up to ~40 % shorter with cosine spacing), docs/theory.md 2.6.
double SurfaceGap(const PanelMesh& mesh, const Panel& a, const Panel& b, int e0, int e1) {
  const Vec3 m = 0.5 * (mesh.nodes[e0] + mesh.nodes[e1]);
  return (a.centroid - m).norm() + (m - b.centroid).norm();
}

/// d phi/d xi at position `pos` of a grid line given the arclength gaps h[a] between control
/// points a and a + 1: slope of the quadratic through three consecutive values (central inside,
/// one-sided at the ends; linear for two points). Returns false for a non-positive gap.
bool LineSlope(const std::vector<double>& f, const std::vector<double>& h, int pos, double* slope) {
  const int n = static_cast<int>(f.size());
  if (n == 2) {
    if (!(h[0] > 0)) return false;
    *slope = (f[1] - f[0]) / h[0];
    return true;
  }
  const int a = pos == 0 ? 0 : (pos == n - 1 ? n - 3 : pos - 1);
  const double h1 = h[a], h2 = h[a + 1];
  if (!(h1 > 0) || !(h2 > 0)) return false;
  const double x0 = 0, x1 = h1, x2 = h1 + h2;
  const double xt = pos == a ? x0 : (pos == a + 1 ? x1 : x2);
  *slope = QuadraticSlope(x0, x1, x2, f[a], f[a + 1], f[a + 2], xt);
  return true;
}

}  // namespace

Status SurfaceVelocity(const PanelMesh& mesh, const KeyBladeLayout& layout,
                       const Eigen::VectorXd& phi, const std::vector<Vec3>& v_in,
                       std::vector<Vec3>* q) {
  const int n = layout.size(), kk = layout.ring, mr = layout.spanwise;
  q->assign(n, Vec3::Zero());
  for (int u = 0; u < n; ++u) {
    const Vec3& nrm = mesh.panels[layout.unknown_panel[u]].normal;
    (*q)[u] = v_in[u] - v_in[u].dot(nrm) * nrm;
  }
  auto panel = [&](int k, int j) -> const Panel& {
    return mesh.panels[layout.unknown_panel[layout.grid[static_cast<std::size_t>(j) * kk + k]]];
  };
  // Arclength gaps along the rings (hc[j * kk + k]: panel k -> k + 1 of strip j, shared edge
  // = nodes 1, 2 of panel k) and along the spanwise lines (hv[k * mr + j]: strip j -> j + 1,
  // shared edge = nodes 3, 2 of panel (k, j)). Geometry only (could be cached per mesh).
  std::vector<double> hc(static_cast<std::size_t>(kk) * mr), hv(static_cast<std::size_t>(kk) * mr);
  for (int j = 0; j < mr; ++j)
    for (int k = 0; k < kk; ++k) {
      const Panel& p = panel(k, j);
      if (k + 1 < kk) hc[static_cast<std::size_t>(j) * kk + k] = SurfaceGap(mesh, p, panel(k + 1, j), p.nodes[1], p.nodes[2]);
      if (j + 1 < mr) hv[static_cast<std::size_t>(k) * mr + j] = SurfaceGap(mesh, p, panel(k, j + 1), p.nodes[3], p.nodes[2]);
    }
  std::vector<double> fc(kk), fv(mr), gc(kk), gv(mr);
  for (int j = 0; j < mr; ++j) {
    for (int k = 0; k < kk; ++k) fc[k] = phi[layout.grid[static_cast<std::size_t>(j) * kk + k]];
    for (int k = 0; k < kk; ++k) gc[k] = hc[static_cast<std::size_t>(j) * kk + k];
    for (int k = 0; k < kk; ++k) {
      for (int jj = 0; jj < mr; ++jj) {
        fv[jj] = phi[layout.grid[static_cast<std::size_t>(jj) * kk + k]];
        gv[jj] = hv[static_cast<std::size_t>(k) * mr + jj];
      }
      const int u = layout.grid[static_cast<std::size_t>(j) * kk + k];
      const Panel& p = mesh.panels[layout.unknown_panel[u]];
      double dphi_ds = 0, dphi_dv = 0;
      if (!LineSlope(fc, gc, k, &dphi_ds) || !LineSlope(fv, gv, j, &dphi_dv))
        return Status::Make(StatusCode::kNumericalError, "coincident control points on the blade grid");
      // Unit tangents of the panel itself (mid-edge to mid-edge, in the panel plane: the bilinear
      // map's derivatives at the control point); q_t = a t_s + b t_v with q_t.t_s = V_in.t_s +
      // dphi/ds, q_t.t_v = V_in.t_v + dphi/dv (the sin/cos formula of docs/theory.md 2.6, here
      // with the Gram matrix of the two unit tangents).
      const Vec3& ts = p.tangent_chord;
      const Vec3& tv = p.tangent_span;
      const double gsv = ts.dot(tv);
      const double det = 1.0 - gsv * gsv;
      if (!(det > 1e-8))
        return Status::Make(StatusCode::kNumericalError, "grid lines parallel on a blade panel");
      const double qs = v_in[u].dot(ts) + dphi_ds, qv = v_in[u].dot(tv) + dphi_dv;
      const double a = (qs - gsv * qv) / det, b = (qv - gsv * qs) / det;
      (*q)[u] = a * ts + b * tv;
    }
  }
  return Status::Ok();
}

}  // namespace hf

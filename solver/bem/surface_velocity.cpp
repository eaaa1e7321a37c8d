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

/// Slopes d phi/d xi and d X/d xi at position `pos` along a grid line (unknowns ids[0..n-1]),
/// xi = arclength of the polyline through the control points. Returns false on coincident points.
bool LineSlope(const PanelMesh& mesh, const KeyBladeLayout& layout, const std::vector<int>& ids,
               const Eigen::VectorXd& phi, int pos, double* slope, Vec3* tangent) {
  const int n = static_cast<int>(ids.size());
  auto centre = [&](int a) { return mesh.panels[layout.unknown_panel[ids[a]]].centroid; };
  if (n == 2) {
    const double h = (centre(1) - centre(0)).norm();
    if (!(h > 0)) return false;
    *slope = (phi[ids[1]] - phi[ids[0]]) / h;
    *tangent = (centre(1) - centre(0)) / h;
    return true;
  }
  const int a = pos == 0 ? 0 : (pos == n - 1 ? n - 3 : pos - 1);
  const Vec3 c0 = centre(a), c1 = centre(a + 1), c2 = centre(a + 2);
  const double h1 = (c1 - c0).norm(), h2 = (c2 - c1).norm();
  if (!(h1 > 0) || !(h2 > 0)) return false;
  const double x0 = 0, x1 = h1, x2 = h1 + h2;
  const double xt = pos == a ? x0 : (pos == a + 1 ? x1 : x2);
  *slope = QuadraticSlope(x0, x1, x2, phi[ids[a]], phi[ids[a + 1]], phi[ids[a + 2]], xt);
  for (int d = 0; d < 3; ++d) (*tangent)[d] = QuadraticSlope(x0, x1, x2, c0[d], c1[d], c2[d], xt);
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
  std::vector<int> chord_line(kk), span_line(mr);
  for (int j = 0; j < mr; ++j) {
    for (int k = 0; k < kk; ++k) chord_line[k] = layout.grid[static_cast<std::size_t>(j) * kk + k];
    for (int k = 0; k < kk; ++k) {
      for (int jj = 0; jj < mr; ++jj) span_line[jj] = layout.grid[static_cast<std::size_t>(jj) * kk + k];
      const int u = chord_line[k];
      const Panel& p = mesh.panels[layout.unknown_panel[u]];
      double dphi_ds = 0, dphi_dv = 0;
      Vec3 ts, tv;
      if (!LineSlope(mesh, layout, chord_line, phi, k, &dphi_ds, &ts) ||
          !LineSlope(mesh, layout, span_line, phi, j, &dphi_dv, &tv))
        return Status::Make(StatusCode::kNumericalError, "coincident control points on the blade grid");
      // Grid-line tangents dX/dxi projected on the panel plane; q_t = a t_s + b t_v with
      // q_t.t_s = V_in.t_s + dphi/dxi_s, q_t.t_v = V_in.t_v + dphi/dxi_v (the sin/cos formula of
      // FORMULATION 2.6 written with the Gram matrix, so non-unit tangents are consistent).
      const Vec3& nrm = p.normal;
      ts -= ts.dot(nrm) * nrm;
      tv -= tv.dot(nrm) * nrm;
      const double gss = ts.squaredNorm(), gvv = tv.squaredNorm(), gsv = ts.dot(tv);
      const double det = gss * gvv - gsv * gsv;
      if (!(det > 1e-8 * gss * gvv))
        return Status::Make(StatusCode::kNumericalError, "grid lines parallel on a blade panel");
      const double qs = v_in[u].dot(ts) + dphi_ds, qv = v_in[u].dot(tv) + dphi_dv;
      const double a = (gvv * qs - gsv * qv) / det, b = (gss * qv - gsv * qs) / det;
      (*q)[u] = a * ts + b * tv;
    }
  }
  return Status::Ok();
}

}  // namespace hf

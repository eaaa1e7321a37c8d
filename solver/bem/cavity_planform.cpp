// One mixed solve of the cavity unit for given lengths (cavity_planform.hpp; docs/theory.md 4.2,
// 4.6). Moved out of cavity_solver.cpp, which keeps the length iteration.
#include "solver/bem/cavity_planform.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace hf {

namespace {

/// Linear interpolation of h(xi) given at increasing xs; 0 outside.
double Interpolate(const std::vector<double>& xs, const std::vector<double>& h, double x) {
  if (xs.size() < 2 || x < xs.front() || x > xs.back()) return 0.0;
  const std::size_t k = std::min<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin(), xs.size() - 1);
  const double a = xs[k - 1], b = xs[k];
  return b > a ? h[k - 1] + (h[k] - h[k - 1]) * (x - a) / (b - a) : h[k];
}

/// Weight of node a in the quadratic through x[0..2] evaluated at 0.
double Lagrange0(const double x[3], int a) {
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  return (0 - x[b]) * (0 - x[c]) / ((x[a] - x[b]) * (x[a] - x[c]));
}

}  // namespace

void SolvePlanform(const PlanformInput& in, const std::vector<SideLag>& lag, const std::vector<Vec3>& q_lag,
                   const std::vector<double>& length, Planform* p) {
  const std::vector<SideGeometry>& sides = *in.sides;
  const CavityOptions& o = *in.options;
  const std::vector<Vec3>& v_in = *in.v_in;
  const Eigen::VectorXd& phi_explicit = *in.phi_explicit;
  const Eigen::MatrixXd& c_wake = in.host->wake_response();
  const int ns = static_cast<int>(sides.size());
  const int n_unk = in.host->size(), n_all = static_cast<int>(v_in.size());
  const double v_ref = in.v_ref;
  // A wake cell takes the lagged velocity of its side's TE panel (the cross-flow continues over
  // the TE; the cells carry no surface velocity of their own).
  auto velocity_at = [&](const std::vector<Vec3>& q, const SideGeometry& g, int i) -> const Vec3& {
    return q[g.panel[std::min(i, g.body - 1)]];
  };
  *p = Planform{};
  p->h.assign(ns, {});
  p->xi.assign(ns, {});
  p->closure.assign(ns, 0.0);
  p->vt.assign(ns, {});
  std::vector<int> row_side, row_unknown;
  std::vector<double> row_psi, row_fraction;
  // Rows: the cavity panels (and cells) of every active side, with the dynamic-condition potential psi.
  for (int s = 0; s < ns; ++s) {
    if (!lag[s].active) continue;
    const SideGeometry& g = sides[s];
    int e;
    double f;
    EndPanel(g, length[s], &e, &f);
    const int last = f > 0 ? e : e - 1;
    std::vector<double> gs(static_cast<std::size_t>(std::max(last, 1) + 1));
    for (int i = 0; i <= std::max(last, 1); ++i) {
      const int u = g.panel[i];
      const double qc2 = o.sigma * v_ref * v_ref + v_in[u].squaredNorm();
      // lagged cross-flow normal to t (none on the nearly parallel tip strips, CavityOptions::tip_strips)
      double qw = o.cross_flow && g.skew <= kMaxGridSkew ? velocity_at(q_lag, g, i).dot(g.w[i]) : 0.0;
      if (qw * qw >= qc2) {
        qw *= 0.5;
        ++p->limited;
        if (qw * qw >= qc2) qw = 0;
      }
      p->vt[s].push_back(std::sqrt(qc2 - qw * qw));
      gs[i] = -v_in[u].dot(g.t[i]) + p->vt[s].back();
    }
    const double g0 = gs[0] - (gs[1] - gs[0]) * g.xc[0] / (g.xc[1] - g.xc[0]);
    double psi = 0.5 * (g0 + gs[0]) * g.xc[0];
    for (int i = 0; i <= last; ++i) {
      if (i > 0) psi += 0.5 * (gs[i - 1] + gs[i]) * (g.xc[i] - g.xc[i - 1]);
      row_side.push_back(s);
      row_psi.push_back(psi);
      row_unknown.push_back(g.panel[i]);
      row_fraction.push_back(i < e ? 1.0 : f);
    }
  }
  const int k = static_cast<int>(row_unknown.size());
  p->extra = Eigen::VectorXd::Zero(n_all);
  p->fraction = Eigen::VectorXd::Zero(n_all);
  if (k == 0) {
    p->kutta = in.host->SolveKutta(phi_explicit, c_wake);
    p->status = p->kutta.status;
    return;
  }
  if (in.wake == nullptr && *std::max_element(row_unknown.begin(), row_unknown.end()) >= n_unk) {
    p->status = Status::Make(StatusCode::kNumericalError, "supercavity: the host's wake-cell influences are missing");
    return;
  }
  std::vector<int> col;
  const Eigen::MatrixXd& g_all = in.columns(row_unknown, &col);
  Eigen::MatrixXd gc(n_unk, k);
  for (int j = 0; j < k; ++j) gc.col(j) = g_all.col(col[j]);
  Eigen::MatrixXd m(k, k);
  Eigen::VectorXd b0(k);
  Eigen::MatrixXd b1(k, c_wake.cols());
  for (int r = 0; r < k; ++r) {
    const SideGeometry& g = sides[row_side[r]];
    const int u = row_unknown[r];
    const double f = row_fraction[r];
    if (u < n_unk) {
      // Body panel: phi_u - phi_0 - psi = 0, phi = phi^0 + C Delta phi - G x.
      Eigen::RowVectorXd gm = gc.row(u);
      double pm = phi_explicit[u] - row_psi[r];
      Eigen::RowVectorXd cm = c_wake.row(u);
      for (int a = 0; a < 3; ++a) {
        const double w = Lagrange0(g.up_xi, a);
        gm -= w * gc.row(g.up[a]);
        pm -= w * phi_explicit[g.up[a]];
        cm -= w * c_wake.row(g.up[a]);
      }
      m.row(r) = f * gm;
      b0[r] = f * pm;
      b1.row(r) = f * cm;
      continue;
    }
    // Wake cell c (docs/theory.md 4.6; cavity_host.hpp): Green's formula on the cavity's side of
    // the sheet, phi there = phi_0 + psi known (back: phi+; face: phi- = phi+ - Delta phi):
    // F (phi_0 + psi) - s F/2 Delta phi_m - W_c Delta phi - D_c phi + S_c (sigma_wet + delta) + S^w_c q = 0,
    // s = +1 on the back, -1 on the face.
    const CavityWakeMatrices& wm = *in.wake;
    const int c = u - n_unk;
    const double big_f = wm.field, sign = g.side == Side::kBack ? 1.0 : -1.0;
    Eigen::RowVectorXd gm = wm.dipole.row(c) * gc;
    double constant = big_f * row_psi[r] - wm.dipole.row(c).dot(phi_explicit) + wm.source.row(c).dot(*in.sigma_wet);
    Eigen::RowVectorXd cm = -wm.wake.row(c) - wm.dipole.row(c) * c_wake;
    cm[g.ring] -= sign * 0.5 * big_f;
    for (int a = 0; a < 3; ++a) {
      const double w = big_f * Lagrange0(g.up_xi, a);
      gm -= w * gc.row(g.up[a]);
      constant += w * phi_explicit[g.up[a]];
      cm += w * c_wake.row(g.up[a]);
    }
    for (int j = 0; j < k; ++j) {
      const int v = row_unknown[j];
      gm[j] += v < n_unk ? wm.source(c, v) : wm.wake_source(c, v - n_unk);
    }
    m.row(r) = f * gm;
    b0[r] = -f * constant;
    b1.row(r) = -f * cm;
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(m);
  const Eigen::VectorXd x0 = lu.solve(b0);
  const Eigen::MatrixXd x1 = lu.solve(b1);
  if (!x0.allFinite() || !x1.allFinite()) {
    p->status = Status::Make(StatusCode::kSingular, "cavity system is singular");
    return;
  }
  const Eigen::VectorXd phi0 = phi_explicit - gc * x0;
  const Eigen::MatrixXd c_t = c_wake - gc * x1;
  p->kutta = in.host->SolveKutta(phi0, c_t);
  if (!p->kutta.status.ok() && p->kutta.status.code != StatusCode::kNotConverged) {
    p->status = p->kutta.status;
    return;
  }
  const Eigen::VectorXd delta = x0 + x1 * p->kutta.delta_phi;
  for (int r = 0; r < k; ++r) {
    p->extra[row_unknown[r]] = delta[r];
    p->fraction[row_unknown[r]] = row_fraction[r];
  }
  // Kinematic condition, marched side by side (root to tip, so dh/dv sees the current inboard h),
  // over the wake cells on from the TE thickness.
  for (int s = 0; s < ns; ++s) {
    if (!lag[s].active) continue;
    const SideGeometry& g = sides[s];
    int e;
    double f;
    EndPanel(g, length[s], &e, &f);
    std::vector<double>& h = p->h[s];
    std::vector<double>& xi = p->xi[s];
    h.assign(1, 0.0);
    xi.assign(1, 0.0);
    for (int i = 0; i <= e; ++i) {
      const double frac = i < e ? 1.0 : f;
      if (frac <= 0) break;
      const int u = g.panel[i];
      const Vec3& q = velocity_at(p->kutta.velocity, g, i);
      // V_t is the speed along t that the dynamic condition imposes, not the difference of the
      // solved potential: that one is a three-point stencil reaching across the detachment and
      // the cavity end, and with it the closure weighted the end panels wrongly and the 2-D
      // lengths drifted with the grid (docs/theory.md 4.2).
      const double vt = p->vt[s][std::min<std::size_t>(i, p->vt[s].size() - 1)];
      if (!(vt > 1e-6 * v_ref)) {
        std::ostringstream os;
        os << "no cavity speed along the chordwise line on strip " << g.ring << " ("
           << (g.side == Side::kBack ? "back" : "face") << ", panel " << i << "): the cross-flow takes all of it";
        p->status = Status::Make(StatusCode::kNumericalError, os.str());
        return;
      }
      // Cross term q_w dh/dw, upwind: the strip the cross-flow comes from (inboard for q_w > 0,
      // outboard for q_w < 0; its lagged h at this xi, 0 where it is wetted), implicit in h:
      // vt h' + kappa (h - h_up) = delta, kappa = |q_w| / dw.
      double kappa = 0, h_up = 0;
      const double qw = o.cross_flow && g.skew <= kMaxGridSkew ? q.dot(g.w[i]) : 0.0;
      const int up = qw > 0 ? g.inboard : (g.outboard >= 0 ? g.outboard : -1);
      if (qw != 0 && up >= 0 && i < static_cast<int>(sides[up].panel.size())) {
        const double dw = std::abs((g.point[i] - sides[up].point[i]).dot(g.w[i]));
        if (dw > 1e-9 * g.total) {
          kappa = std::abs(qw) / dw;
          h_up = lag[up].active ? Interpolate(lag[up].hxi, lag[up].h, g.xc[i]) : 0.0;
        }
      }
      const double dx = frac * (g.xe[i + 1] - g.xe[i]);
      double source = p->extra[u];
      if (o.closure_singularity && frac == 1.0 && i == e - 1 && f == 0.0 && i >= 2 && i < g.body) {
        // The last panel of a planform ending on its edge l: the source behaves like
        // b + a / sqrt(l - xi) there (the closure singularity of the linear theory); a, b through
        // the control-point values of the last two panels, and the panel carries its mean
        // b + 2 a / sqrt(dx) instead of its control-point value.
        const double l = g.xe[i + 1], d1 = l - g.xc[i], d2 = l - g.xc[i - 1];
        const double s1 = p->extra[u], s2 = p->extra[g.panel[i - 1]];
        const double a = (s1 - s2) / (1 / std::sqrt(d1) - 1 / std::sqrt(d2));
        source = s1 - a / std::sqrt(d1) + 2 * a / std::sqrt(dx);
      }
      h.push_back((h.back() + dx * (source + kappa * h_up) / vt) / (1 + dx * kappa / vt));
      xi.push_back(xi.back() + dx);
    }
    p->closure[s] = h.back() / g.total;
  }
  p->status = p->kutta.status;
}

}  // namespace hf

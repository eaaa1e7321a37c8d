#include "solver/bem/cavity_solver.hpp"

#include "solver/bem/cavity_planform.hpp"
#include "solver/bem/cavity_sides.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace hf {

namespace {




/// Iteration state of one side.
struct SideState {
  bool allowed = false, active = false, reaches_te = false;
  double l = 0;      ///< first length [m]
  double l_prev = 0, r_prev = 0;  ///< last (length, closure) for the secant
  double expand = 0;              ///< the next step where the closure does not fall [m]
  int came_from = -1;             ///< the end panel before the last move
  int held = 0;                   ///< iterations in a row held on a cell edge
  int pin_misses = 0;             ///< iterations in a row held on an edge without a root there
  bool have_prev = false;
  int held_short = 0;
  double cap_scale = 1;  ///< the step cap / (max_step x side arclength)
  int capped = 0;        ///< the direction the last step was capped in (0: not capped)
  int first_low = -1;  ///< the first panel from the detachment where the wetted -C_p >= sigma
  std::vector<double> h, hxi;  ///< lagged edge thicknesses and their arclengths (for dh/dw)
};


}  // namespace

const Eigen::MatrixXd& CavitySolver::Columns(const std::vector<int>& unknowns, std::vector<int>* index) {
  std::vector<int> missing;
  for (int u : unknowns)
    if (!column_of_.count(u) && std::find(missing.begin(), missing.end(), u) == missing.end()) missing.push_back(u);
  if (!missing.empty()) {
    // unknowns below the host's size are body panels; cell_base + c the wake cells (their
    // responses come with the host's wake matrices, built before any cell row is asked for)
    std::vector<int> body;
    for (int u : missing)
      if (u < host_->size()) body.push_back(u);
    Eigen::MatrixXd add(host_->size(), static_cast<Eigen::Index>(missing.size()));
    if (!body.empty()) {
      const Eigen::MatrixXd b = host_->SourceResponse(body);
      for (std::size_t j = 0, k = 0; j < missing.size(); ++j)
        if (missing[j] < host_->size()) add.col(static_cast<Eigen::Index>(j)) = b.col(static_cast<Eigen::Index>(k++));
    }
    for (std::size_t j = 0; j < missing.size(); ++j)
      if (missing[j] >= host_->size()) add.col(static_cast<Eigen::Index>(j)) = host_->wake_matrices()->response.col(missing[j] - host_->size());
    const Eigen::Index old = g_.cols();
    g_.conservativeResize(add.rows(), old + add.cols());
    g_.rightCols(add.cols()) = add;
    for (std::size_t j = 0; j < missing.size(); ++j) column_of_[missing[j]] = static_cast<int>(old + j);
  }
  index->resize(unknowns.size());
  for (std::size_t j = 0; j < unknowns.size(); ++j) (*index)[j] = column_of_.at(unknowns[j]);
  return g_;
}

Status CavitySolver::SolveAt(const std::vector<Vec3>& v_in, double v_ref, const Eigen::VectorXd& sigma_wet,
                             const Eigen::VectorXd& phi_explicit, const CavityKuttaSolution& wetted,
                             const Eigen::VectorXd& wetted_cp, const CavityOptions& o, const std::vector<int>& offsets,
                             const std::vector<double>& first_end, CavitatingFlow* out) {
  CavitatingFlow& res = *out;
  res = CavitatingFlow{};
  auto fail = [&](StatusCode c, const std::string& m) {
    res.status = Status::Make(c, m);
    return res.status;
  };
  const CavitySurface& surf = host_->cavity_surface();
  const int n_unk = host_->size();
  if (!(o.sigma >= 0) || !std::isfinite(o.sigma)) return fail(StatusCode::kInvalidInput, "cavitation number must be >= 0");
  if (!(v_ref > 0)) return fail(StatusCode::kInvalidInput, "reference speed must be positive");
  if (static_cast<int>(v_in.size()) != n_unk || sigma_wet.size() != n_unk || phi_explicit.size() != n_unk ||
      wetted_cp.size() != n_unk || static_cast<int>(wetted.velocity.size()) != n_unk)
    return fail(StatusCode::kInvalidInput, "cavity solve: inputs do not match the host's unknowns");
  if (offsets.size() != 2 * surf.rings.size()) return fail(StatusCode::kInvalidInput, "cavity solve: one detachment per side");
  // Supercavities: the host's wake cells follow every side's TE (their influences are built on the
  // first planform that reaches past a TE), with the inflow at the cells appended to v_in.
  const CavityWake* wake = o.supercavitation ? host_->cavity_wake() : nullptr;
  std::vector<Vec3> v_all = v_in;
  if (wake != nullptr) {
    const std::vector<Vec3> wi = host_->WakeInflow();
    if (wake->size() == 0 || static_cast<int>(wi.size()) != wake->size()) wake = nullptr;
    else v_all.insert(v_all.end(), wi.begin(), wi.end());
  }
  const std::vector<SideGeometry> sides = BuildSides(surf, offsets, wake, n_unk);
  const int ns = static_cast<int>(sides.size());
  for (const SideGeometry& g : sides)
    if (g.panel.size() < 3) return fail(StatusCode::kInvalidInput, "cavity solve: fewer than 3 panels on a side");

  // First planform: first_length_factor x the run of panels from the detachment where the wetted
  // -C_p >= sigma - margin (a closed cavity reaches well beyond the wetted low-pressure region).
  std::vector<SideState> st(ns);
  for (int s = 0; s < ns; ++s) {
    const SideGeometry& g = sides[s];
    // A strip whose grid lines are nearly parallel (the tip strips of a propeller, where the chord
    // collapses and the LE line turns) is left wetted: there the cross-flow normal to the chordwise
    // line is most of the speed and the strips an upwind difference reaches are a fraction of a
    // panel apart; with them the DTMB 4119 iteration diverged (docs/theory.md 4.3). With
    // options.tip_strips they cavitate without the cross-flow terms (cavity_planform.cpp).
    st[s].allowed = (g.side == Side::kBack ? o.back : o.face) && (g.skew <= kMaxGridSkew || o.tip_strips);
    if (!st[s].allowed) continue;
    const int n = g.body;
    if (!first_end.empty() && first_end[s] > g.detachment) {
      // warm start (the detachment search's next pass): the cavity end of the pass before
      st[s].active = true;
      st[s].l = std::clamp(first_end[s] - g.detachment, g.xe[1], g.xe.back() * (1 - 1e-9));
      st[s].expand = o.first_step * g.total;
      continue;
    }
    if (o.initial_length > 0) {
      st[s].active = true;
      st[s].l = std::clamp(o.initial_length * g.total, g.xe[1], g.xe[n] * (1 - 1e-9));
      st[s].expand = o.first_step * g.total;
      continue;
    }
    int i0 = -1;
    for (int i = 0; i < n / 2 && i0 < 0; ++i)
      if (-wetted_cp[g.panel[i]] >= o.sigma - o.inception_margin) i0 = i;
    if (i0 < 0) continue;
    st[s].first_low = i0;
    int i1 = i0;
    while (i1 + 1 < n && -wetted_cp[g.panel[i1 + 1]] >= o.sigma - o.inception_margin) ++i1;
    st[s].active = true;
    // At most half the side; where the estimate passes the TE and the side has wake cells, a
    // supercavity ending 10 % of the side behind the TE: beyond the TE the closure falls with the
    // length, and the capped steps grow from there (2-D thin foil: 12-15 iterations from half the
    // side, 5-9 from here; starting at the estimate itself overshoots partial cavities on strips
    // with a long low-pressure run, as the DTMB 4119 tip strips: 27 iterations instead of 6).
    const double first = o.first_length_factor * g.xe[i1 + 1];
    const bool other_super = s % 2 == 1 && st[s - 1].active && st[s - 1].l > sides[s - 1].total;  // one per strip
    const bool super = first >= g.total && static_cast<int>(g.panel.size()) > n && !other_super;
    st[s].l = super ? std::min(1.1 * g.total, g.xe.back() * (1 - 1e-9)) : std::clamp(first, g.xe[1], 0.5 * g.xe[n]);
    st[s].expand = o.first_step * g.total;
  }

  std::vector<Vec3> q_lag = wetted.velocity;
  std::vector<SideLag> lag(ns);
  PlanformInput input;
  input.host = host_;
  input.sides = &sides;
  input.options = &o;
  input.v_in = &v_all;
  input.v_ref = v_ref;
  input.phi_explicit = &phi_explicit;
  input.sigma_wet = &sigma_wet;
  input.wake = nullptr;
  input.columns = [this](const std::vector<int>& u, std::vector<int>* index) -> const Eigen::MatrixXd& {
    return Columns(u, index);
  };
  auto solve_discrete = [&](const std::vector<double>& l, Planform* p) {
    if (input.wake == nullptr && wake != nullptr)
      for (int s = 0; s < ns; ++s)
        if (st[s].active && l[s] > sides[s].total * (1 + 1e-9)) input.wake = host_->wake_matrices();
    for (int s = 0; s < ns; ++s) {
      lag[s].active = st[s].active;
      lag[s].h = st[s].h;
      lag[s].hxi = st[s].hxi;
    }
    SolvePlanform(input, lag, q_lag, l, p);
  };

  // A planform is a cell: e full panels and the fraction w of panel e on every side. Its flow is
  // the first-order interpolation between the planform ending at the edges e (A) and the planforms
  // B_n (side n ending at e_n + 1, the others at e): x(w) = x_A + sum_n w_n (x_Bn - x_A), for the
  // potential, velocity, sources, fractions and thicknesses (exact for one strip). Its closure
  // r(w) = r_A + D w, D_mn = r_m(B_n) - r_m(A), is linear in w: the lengths solve D w = -r_A in the
  // cell (Newton: all strips together; secant: w_n = -r_n(A) / D_nn, each strip on its own), and
  // the cell moves by whole panels towards the solution when w leaves [0, 1].
  std::vector<int> end(ns, 1);
  std::vector<double> w(ns, 0.0);
  for (int s = 0; s < ns; ++s)
    if (st[s].active) EndPanel(sides[s], st[s].l, &end[s], &w[s]);
  auto edge_lengths = [&](int bumped) {
    std::vector<double> l(ns, 0.0);
    for (int s = 0; s < ns; ++s)
      if (st[s].active) l[s] = sides[s].xe[end[s] + (s == bumped ? 1 : 0)];
    return l;
  };
  auto blend = [&](const Planform& a, const std::vector<Planform>& b, const std::vector<int>& act, Planform* p) {
    *p = a;
    for (int n : act) {
      const double wn = w[n];
      if (wn == 0.0) continue;
      const Planform& bn = b[n];
      p->kutta.phi += wn * (bn.kutta.phi - a.kutta.phi);
      for (int u = 0; u < n_unk; ++u) p->kutta.velocity[u] += wn * (bn.kutta.velocity[u] - a.kutta.velocity[u]);
      p->kutta.delta_phi += wn * (bn.kutta.delta_phi - a.kutta.delta_phi);
      p->extra += wn * (bn.extra - a.extra);
      p->fraction += wn * (bn.fraction - a.fraction);
      for (int m = 0; m < ns; ++m) {
        if (!st[m].active) continue;
        for (std::size_t i = 0; i < a.h[m].size(); ++i) p->h[m][i] += wn * (bn.h[m][i] - a.h[m][i]);
        p->closure[m] += wn * (bn.closure[m] - a.closure[m]);
      }
      p->limited = std::max(p->limited, bn.limited);
    }
    for (int m = 0; m < ns; ++m)
      if (st[m].active && w[m] > 0) {
        p->h[m].push_back(p->closure[m] * sides[m].total);
        p->xi[m].push_back(sides[m].xe[end[m]] + w[m] * (sides[m].xe[end[m] + 1] - sides[m].xe[end[m]]));
      }
  };

  std::vector<double> length(ns, 0.0);
  Planform cur;
  Status final_status;
  std::vector<Planform> b(ns);
  bool moved = true, pinned = false;
  for (int it = 0;; ++it) {
    Planform a;
    solve_discrete(edge_lengths(-1), &a);
    ++res.planform_solves;
    if (!a.status.ok() && a.status.code != StatusCode::kNotConverged) return fail(a.status.code, a.status.message);
    std::vector<int> act;
    for (int s = 0; s < ns; ++s)
      if (st[s].active && !st[s].reaches_te) act.push_back(s);
    for (int s : act) {
      solve_discrete(edge_lengths(s), &b[s]);
      ++res.planform_solves;
      if (!b[s].status.ok() && b[s].status.code != StatusCode::kNotConverged)
        return fail(b[s].status.code, b[s].status.message);
    }
    const int na = static_cast<int>(act.size());
    Eigen::MatrixXd d(na, na);
    Eigen::VectorXd ra(na);
    for (int i = 0; i < na; ++i) {
      ra[i] = a.closure[act[i]];
      for (int j = 0; j < na; ++j) d(i, j) = b[act[j]].closure[act[i]] - ra[i];
    }
    Eigen::VectorXd ws(na);
    bool coupled = false;
    if (o.length_method == CavityLengthMethod::kNewton && na > 0) {
      Eigen::FullPivLU<Eigen::MatrixXd> lu(d);
      if (lu.isInvertible()) {
        ws = lu.solve(-ra);
        coupled = ws.allFinite();
      }
    }
    if (!coupled) {
      // Per strip: a secant step on the strip's own closure r_i(w) = r_A,i + (D w)_i, slope D_ii
      // (the change of its closure over its end panel).
      Eigen::VectorXd w0(na);
      for (int i = 0; i < na; ++i) w0[i] = w[act[i]];
      const Eigen::VectorXd r = ra + d * w0;
      for (int i = 0; i < na; ++i) ws[i] = d(i, i) < 0 ? w0[i] - r[i] / d(i, i) : (r[i] > 0 ? 2.0 : -1.0);
    }
    // Inside the cell: accept. Else the side moves to the cell of a new length: the secant through
    // this and the previous iteration's (length, closure) of the side where it has the expected
    // falling slope, the cell model's extrapolation otherwise, at most max_step x side arclength.
    int outside = 0;
    const bool was_moved = moved;
    moved = false;
    Eigen::VectorXd w_now(na);
    for (int i = 0; i < na; ++i) w_now[i] = w[act[i]];
    const Eigen::VectorXd r_now = ra + d * w_now;
    for (int i = 0; i < na; ++i) {
      const int s = act[i];
      const SideGeometry& g = sides[s];
      SideState& x = st[s];
      const int n = static_cast<int>(g.panel.size());
      const double de = g.xe[end[s] + 1] - g.xe[end[s]];
      const double l_now = g.xe[end[s]] + w_now[i] * de;
      const double xw = ws[i];
      if (xw >= -1e-9 && xw <= 1 + 1e-9) {
        x.held = 0;
        w[s] = std::clamp(xw, 0.0, 1.0);
        x.l_prev = l_now;
        x.r_prev = r_now[i];
        x.have_prev = true;
        continue;
      }
      ++outside;
      // The closure falls with the length near the root; where it does not (short cavities still
      // opening), the side steps in the sign of r, doubling the step from first_step each time.
      double target;
      bool falling = d(i, i) < 0;
      const double r_before = x.have_prev ? x.r_prev : r_now[i];  // the closure of the last iteration
      if (x.have_prev && l_now != x.l_prev) {
        const double slope = (r_now[i] - x.r_prev) / (l_now - x.l_prev);
        falling = slope < 0;
        target = falling ? l_now - r_now[i] / slope : 0.0;
      } else {
        target = g.xe[end[s]] + xw * de;
      }
      if (falling) {
        x.expand = o.first_step * g.total;
      } else {
        target = l_now + std::copysign(x.expand, r_now[i]);
        x.expand *= 2;
      }
      x.l_prev = l_now;
      x.r_prev = r_now[i];
      x.have_prev = true;
      // Past the TE the step cap doubles while the side keeps running into it in the same direction
      // (a long supercavity grows by chords, not by max_step x side), and falls back when it does
      // not; a partial cavity keeps the plain cap.
      const double cap = o.max_step * g.total * x.cap_scale;
      const int dir = target > l_now + cap ? 1 : (target < l_now - cap ? -1 : 0);
      x.cap_scale = dir != 0 && dir == x.capped && l_now > g.total ? 2 * x.cap_scale : 1.0;
      x.capped = dir;
      target = std::clamp(target, l_now - cap, l_now + cap);
      // One supercavity per strip: a side may pass the TE only while the other side of its strip
      // ends on the body (both walls over the same cells would need two sources per cell).
      const int other = s ^ 1;
      const int stop = st[other].active && end[other] >= sides[other].body ? g.body : n;
      if (target >= g.xe[stop]) {
        if (end[s] >= stop - 1 && xw > 1) {
          x.reaches_te = true;  // the cavity wants to pass the TE (or the last wake cell): stopped there
          w[s] = 1.0;
          continue;
        }
        target = g.xe[stop] * (1 - 1e-9);
      }
      if (target <= g.xe[1]) {
        if (end[s] <= 1) {
          // the cavity vanishes on this strip when even one panel of it closes with h < 0, twice
          if (ra[i] < 0 && ++x.held_short >= 2) x.active = false;
          w[s] = 0.0;
          continue;
        }
        target = g.xe[1];
      }
      int e_new;
      double w_new;
      EndPanel(g, target, &e_new, &w_new);
      // A pin whose closure keeps one sign on both sides of the edge holds no root there: after two
      // such iterations the side moves on (the other strips have settled since it last left).
      if (e_new == x.came_from && std::abs(e_new - end[s]) == 1 && x.pin_misses < 2) {
        // Back to the cell it just left (the lagged cross-flow moved the root over their common
        // edge): the length stays on that edge.
        w[s] = e_new > end[s] ? 1.0 : 0.0;
        pinned = true;
        // Held on the edge with the closure changing sign across it (this iteration's against the
        // last one's, from the other cell), or below edge_tolerance (the blend's jump across an
        // edge): the root is that edge.
        if (r_now[i] * r_before <= 0 || std::abs(r_now[i]) < o.edge_tolerance) {
          if (++x.held >= 2) --outside;
          x.pin_misses = 0;
        } else {
          x.held = 0;
          ++x.pin_misses;
        }
        continue;
      }
      x.held = 0;
      x.pin_misses = 0;
      x.came_from = end[s];
      end[s] = e_new;
      w[s] = w_new;
      moved = true;
    }
    std::vector<int> still;
    for (int s : act)
      if (st[s].active) still.push_back(s);
    blend(a, b, still, &cur);
    for (int s = 0; s < ns; ++s) length[s] = st[s].active ? cur.xi[s].back() : 0.0;
    double resid = 0;
    for (int s = 0; s < ns; ++s)
      if (st[s].active && !st[s].reaches_te && st[s].held < 2) resid = std::max(resid, std::abs(cur.closure[s]));
    res.iterations = it + 1;
    res.history.push_back(resid);
    res.residual = resid;
    // Converged: the lengths inside their cells with the lagged cross-flow of an unmoved planform.
    if (outside == 0 && !was_moved && resid < o.tolerance) break;
    if (it + 1 >= o.max_iterations) {
      std::ostringstream os;
      os << "cavity lengths did not close in " << o.max_iterations << " iterations (max |h_end|/s = " << resid << ")";
      final_status = Status::Make(StatusCode::kNotConverged, os.str());
      break;
    }
    for (int s = 0; s < ns; ++s) {
      st[s].h = cur.h[s];
      st[s].hxi = cur.xi[s];
    }
    // The lagged cross-flow, relaxed once a side has been held on a cell edge (the lag then moves
    // the root back and forth over that edge).
    const double keep = pinned ? 0.5 : 0.0;
    for (int u = 0; u < n_unk; ++u) q_lag[u] = keep * q_lag[u] + (1 - keep) * cur.kutta.velocity[u];
  }

  // Results.
  res.phi = cur.kutta.phi;
  res.delta_phi = cur.kutta.delta_phi;
  res.velocity = cur.kutta.velocity;
  res.kutta_iterations = cur.kutta.iterations;
  res.kutta_residual = cur.kutta.residual;
  res.cross_flow_limited = cur.limited;
  for (int s = 0; s < ns; ++s) res.edge_held += st[s].active && st[s].held >= 2;
  res.sigma = sigma_wet + cur.extra.head(n_unk);
  res.cavity_fraction = cur.fraction.head(n_unk);
  if (wake != nullptr) {
    res.wake_source = cur.extra.tail(wake->size());
    res.wake_fraction = cur.fraction.tail(wake->size());
    res.wake_thickness = Eigen::VectorXd::Zero(wake->size());
  }
  res.thickness = Eigen::VectorXd::Zero(n_unk);
  res.cp.resize(n_unk);
  const double inv = 1.0 / (v_ref * v_ref);
  for (int u = 0; u < n_unk; ++u) {
    const double wet = (v_in[u].squaredNorm() - res.velocity[u].squaredNorm()) * inv;
    const double f = res.cavity_fraction[u];
    res.cp[u] = f * (-o.sigma) + (1 - f) * wet;
  }
  for (int s = 0; s < ns; ++s) {
    const SideGeometry& g = sides[s];
    CavityStripResult sr;
    sr.ring = g.ring;
    sr.side = g.side;
    sr.side_length = g.detachment + g.total;
    sr.detachment = g.detachment;
    sr.detachment_panels = g.offset;
    sr.active = st[s].active;
    sr.reaches_te = st[s].reaches_te;
    sr.vanished = !st[s].active && st[s].first_low >= 0;
    if (sr.active) {
      sr.length = length[s];
      sr.length_ratio = length[s] / sr.side_length;
      sr.closure = cur.closure[s];
      sr.xi = cur.xi[s];
      sr.thickness = cur.h[s];
      sr.wake_length = std::max(0.0, length[s] - g.total);
      sr.supercavitating = sr.wake_length > 0;
      for (std::size_t i = 0; i + 1 < sr.thickness.size(); ++i) {
        const int u = g.panel[i];
        const double frac = cur.fraction[u], mean = frac * 0.5 * (sr.thickness[i] + sr.thickness[i + 1]);
        if (u < n_unk) {
          res.thickness[u] = mean;
          res.volume += surf.area[u] * mean;
          res.area += surf.area[u] * frac;
        } else {
          // the wall gap over a wake cell: the part of the cavity behind the TE
          res.wake_thickness[u - n_unk] = mean;
          res.wake_volume += wake->area[u - n_unk] * mean;
        }
      }
      for (std::size_t i = 0; i < sr.thickness.size(); ++i) {
        sr.max_thickness = std::max(sr.max_thickness, sr.thickness[i]);
        // the last value is the closure residual h_end, not a thickness of the cavity
        if (i + 1 < sr.thickness.size()) sr.min_thickness = std::min(sr.min_thickness, sr.thickness[i]);
      }
    }
    res.strips.push_back(std::move(sr));
  }
  if (!res.phi.allFinite() || !res.cp.allFinite() || !std::isfinite(res.volume) || !std::isfinite(res.wake_volume))
    return fail(StatusCode::kNumericalError, "non-finite cavitating solution");
  for (const CavityStripResult& sr : res.strips)
    if (sr.reaches_te && final_status.message.find(") reaches ") == std::string::npos) {
      std::ostringstream os;
      if (!final_status.ok()) os << final_status.message << "; ";
      os << "the cavity of strip " << sr.ring << " (" << (sr.side == Side::kBack ? "back" : "face")
         << (wake != nullptr ? ") reaches the end of the wake cells (cavitation.wake_extent) or the other side's supercavity"
             : o.supercavitation ? ") reaches the trailing edge: this host has no wake cells for a supercavity"
                                 : ") reaches the trailing edge (cavitation.supercavitation is off)");
      final_status = Status::Make(StatusCode::kNotConverged, os.str());
    }
  for (const CavityStripResult& sr : res.strips)
    if (final_status.ok() && sr.active && sr.min_thickness < -0.02 * std::max(sr.max_thickness, 1e-12 * sr.side_length)) {
      std::ostringstream os;
      os << "the cavity of strip " << sr.ring << " (" << (sr.side == Side::kBack ? "back" : "face")
         << ") has a negative thickness " << sr.min_thickness << " m: its detachment belongs further aft"
         << (o.detachment == CavityDetachment::kSearch ? " than the search could move it"
                                                        : " (cavitation.detachment: search moves it)");
      final_status = Status::Make(StatusCode::kNotConverged, os.str());
    }
  // A side whose wetted pressure falls below the vapour pressure but whose cavity vanished (it
  // closes with h < 0 however short, down to one panel): left wetted with a warning, not silently.
  // Where the low pressure starts aft of the detachment panel, the cavity starts further aft.
  for (int s = 0; s < ns; ++s)
    if (!st[s].active && st[s].first_low >= 0) {
      std::ostringstream os;
      os << "strip " << sides[s].ring << " (" << (sides[s].side == Side::kBack ? "back" : "face")
         << ") is left wetted although its wetted pressure is below vapour pressure from panel " << st[s].first_low
         << " after the detachment: a cavity from the detachment closes with a negative thickness however short";
      if (st[s].first_low > 0 && o.detachment == CavityDetachment::kLeadingEdge)
        os << "; its detachment belongs further aft (cavitation.detachment: search)";
      res.warnings.push_back(os.str());
    }
  if (final_status.ok() && !cur.status.ok()) final_status = cur.status;
  res.status = final_status;
  return res.status;
}

}  // namespace hf

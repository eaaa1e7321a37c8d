#include "solver/bem/foil2d.hpp"

#include <cmath>
#include <sstream>

#include "solver/bem/panel2d.hpp"
#include "solver/bem/surface_velocity.hpp"

namespace hf {

using panel2d::Cross;
using panel2d::LogIntegral;

Foil2dSolver::Foil2dSolver(const SectionShape& shape, double tc, double fc, int per_side, double alpha,
                           double speed)
    : alpha_(alpha), speed_(speed) {
  if (per_side < 4 || !(std::isfinite(tc) && tc >= 0 && tc < 1) || !std::isfinite(fc) || !std::isfinite(alpha) ||
      !(speed > 0 && std::isfinite(speed))) {
    status_ = Status::Make(StatusCode::kInvalidInput,
                           "2-D foil: need >= 4 panels per side, 0 <= t/c < 1, finite camber and angle, speed > 0");
    return;
  }
  if (!shape.closed_trailing_edge()) {
    status_ = Status::Make(StatusCode::kInvalidInput, "2-D foil: the Morino Kutta condition needs a closed trailing edge");
    return;
  }
  const int n = per_side, k_total = 2 * n;
  // Nodes: face TE -> LE (x from 1 to 0), then back LE -> TE, cosine spacing.
  nodes_.resize(k_total + 1);
  for (int i = 0; i <= n; ++i) {
    const double x = 0.5 * (1.0 + std::cos(kPi * i / n));  // 1 -> 0
    nodes_[i] = shape.Point(Side::kFace, x, fc, tc);
    nodes_[k_total - i] = shape.Point(Side::kBack, x, fc, tc);
  }
  nodes_[n] = shape.Point(Side::kBack, 0.0, fc, tc);
  Build(n);
}

Foil2dSolver::Foil2dSolver(const std::vector<Vec2>& nodes, int le_edge, double alpha, double speed)
    : nodes_(nodes), alpha_(alpha), speed_(speed) {
  const int k_total = static_cast<int>(nodes.size()) - 1;
  if (k_total < 8 || le_edge < 3 || le_edge > k_total - 3 || !std::isfinite(alpha) || !(speed > 0 && std::isfinite(speed))) {
    status_ = Status::Make(StatusCode::kInvalidInput, "2-D foil: need >= 8 panels, the LE node 3 panels from either TE, finite angle, speed > 0");
    return;
  }
  Build(le_edge);
}

void Foil2dSolver::Build(int n) {
  const int k_total = static_cast<int>(nodes_.size()) - 1;
  const double speed = speed_, alpha = alpha_;
  const Vec2 u_inf(speed * std::cos(alpha), speed * std::sin(alpha));
  std::vector<Vec2> mid(k_total), tan(k_total), nrm(k_total);
  std::vector<double> len(k_total);
  for (int k = 0; k < k_total; ++k) {
    const Vec2 d = nodes_[k + 1] - nodes_[k];
    len[k] = d.norm();
    if (!(len[k] > 1e-14)) {
      std::ostringstream os;
      os << "2-D foil: panel " << k << " has zero length";
      status_ = Status::Make(StatusCode::kInvalidInput, os.str());
      return;
    }
    tan[k] = d / len[k];
    nrm[k] = Vec2(-tan[k].y(), tan[k].x());  // clockwise ring: rotate +90 deg = out of the section
    mid[k] = 0.5 * (nodes_[k] + nodes_[k + 1]);
  }
  Eigen::MatrixXd a(k_total, k_total);
  source_.resize(k_total, k_total);
  Eigen::MatrixXd w(k_total, 1);
  const Vec2 te = nodes_[0];
  const Vec2 wake_dir = u_inf / speed;
  for (int i = 0; i < k_total; ++i) {
    const Vec2 p = mid[i];
    for (int j = 0; j < k_total; ++j) {
      const Vec2 ua = nodes_[j] - p, ub = nodes_[j + 1] - p;
      const double dij = i == j ? 0.0 : std::atan2(Cross(ua, ub), ua.dot(ub));
      a(i, j) = (i == j ? kPi : 0.0) - dij;
      const Vec2 rel = p - nodes_[j];
      source_(i, j) = -LogIntegral(rel.dot(tan[j]), i == j ? 0.0 : rel.dot(nrm[j]), len[j]);
    }
    w(i, 0) = panel2d::WakeAngle(te, wake_dir, p);
  }
  lu_.compute(a);
  c_ = lu_.solve(w);
  v_in_.resize(k_total);
  sigma_wet_.resize(k_total);
  surface_.rings.resize(1);
  CavityRing& ring = surface_.rings[0];
  ring.unknown.resize(k_total);
  ring.edge.resize(k_total + 1);
  ring.centre.resize(k_total);
  ring.le_edge = n;
  surface_.chord_tangent.resize(k_total);
  surface_.span_tangent.assign(k_total, Vec3::Zero());
  surface_.point.resize(k_total);
  surface_.area.resize(k_total);
  double s = 0;
  ring.edge[0] = 0;
  for (int k = 0; k < k_total; ++k) {
    ring.unknown[k] = k;
    ring.centre[k] = s + 0.5 * len[k];
    s += len[k];
    ring.edge[k + 1] = s;
    v_in_[k] = Vec3(u_inf.x(), u_inf.y(), 0);
    sigma_wet_[k] = -u_inf.dot(nrm[k]);
    surface_.chord_tangent[k] = Vec3(tan[k].x(), tan[k].y(), 0);
    surface_.point[k] = Vec3(mid[k].x(), mid[k].y(), 0);
    surface_.area[k] = len[k];
  }
  gap_.resize(k_total - 1);
  for (int k = 0; k + 1 < k_total; ++k) gap_[k] = ring.centre[k + 1] - ring.centre[k];
  phi0_ = lu_.solve(-(source_ * sigma_wet_));
  BuildWakeCells();
  if (!c_.allFinite() || !phi0_.allFinite())
    status_ = Status::Make(StatusCode::kSingular, "2-D foil: the panel matrix pi I - D is singular");
}

void Foil2dSolver::Evaluate(const Eigen::VectorXd& phi, Foil2dFlow* flow) const {
  const int n = size();
  flow->phi = phi;
  flow->velocity.resize(n);
  flow->cp.resize(n);
  const double inv = 1.0 / (speed_ * speed_);
  for (int k = 0; k < n; ++k) {
    const int a = k == 0 ? 0 : (k == n - 1 ? n - 3 : k - 1);
    const double x0 = 0, x1 = gap_[a], x2 = gap_[a] + gap_[a + 1];
    const double xt = k == a ? x0 : (k == a + 1 ? x1 : x2);
    const double dphi = QuadraticSlope(x0, x1, x2, phi[a], phi[a + 1], phi[a + 2], xt);
    const Vec3& t = surface_.chord_tangent[k];
    const double qs = v_in_[k].dot(t) + dphi;
    flow->velocity[k] = qs * t;
    flow->cp[k] = 1.0 - qs * qs * inv;
  }
  Forces(flow->cp, &flow->cl, &flow->cd);
}

void Foil2dSolver::Forces(const Eigen::VectorXd& cp, double* cl, double* cd) const {
  Vec2 f = Vec2::Zero();
  for (int k = 0; k < size(); ++k) {
    const Vec2 d = nodes_[k + 1] - nodes_[k];
    const Vec2 n_len(-d.y(), d.x());  // normal x length
    f -= cp[k] * n_len;
  }
  const Vec2 e_d(std::cos(alpha_), std::sin(alpha_)), e_l(-std::sin(alpha_), std::cos(alpha_));
  *cl = f.dot(e_l);
  *cd = f.dot(e_d);
}

Foil2dFlow Foil2dSolver::SolveWetted() const {
  Foil2dFlow flow;
  if (!status_.ok()) {
    flow.status = status_;
    return flow;
  }
  const CavityKuttaSolution k = SolveKutta(phi0_, c_);
  flow.status = k.status;
  flow.sigma = sigma_wet_;
  flow.delta_phi = k.delta_phi[0];
  Evaluate(k.phi, &flow);
  return flow;
}

Eigen::MatrixXd Foil2dSolver::SourceResponse(const std::vector<int>& unknowns) const {
  Eigen::MatrixXd s(size(), static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t j = 0; j < unknowns.size(); ++j) s.col(static_cast<Eigen::Index>(j)) = source_.col(unknowns[j]);
  return lu_.solve(s);
}

CavityKuttaSolution Foil2dSolver::SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c) const {
  CavityKuttaSolution out;
  const int n = size();
  // Morino: dphi = phi_{K-1} - phi_0 with phi = phi0 + c dphi.
  const double den = 1.0 - (c(n - 1, 0) - c(0, 0));
  out.delta_phi.resize(1);
  out.delta_phi[0] = (phi0[n - 1] - phi0[0]) / den;
  out.phi = phi0 + c.col(0) * out.delta_phi[0];
  if (!std::isfinite(out.delta_phi[0]) || !out.phi.allFinite()) {
    out.status = Status::Make(StatusCode::kSingular, "2-D foil: the Morino Kutta condition is singular");
    return out;
  }
  Foil2dFlow f;
  Evaluate(out.phi, &f);
  out.velocity = std::move(f.velocity);
  return out;
}

}  // namespace hf

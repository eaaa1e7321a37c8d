#include "solver/bem/unsteady_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <sstream>

#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/surface_velocity.hpp"

namespace hf {

namespace {

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int Mod(int a, int m) { return ((a % m) + m) % m; }

/// Angle of the first wake panel of strip 0 of blade 0 about the shaft [rad], from its corners.
double WakePanelAngle(const PanelMesh& mesh) {
  for (const Panel& p : mesh.panels)
    if (p.kind == PanelKind::kWake && p.blade == 0 && p.strip == 0 && p.chord_index == 1) {
      const Vec3& a = mesh.nodes[p.nodes[0]];
      const Vec3& b = mesh.nodes[p.nodes[1]];
      double d = std::atan2(a.z(), a.y()) - std::atan2(b.z(), b.y());
      while (d > kPi) d -= 2 * kPi;
      while (d < -kPi) d += 2 * kPi;
      return std::abs(d);
    }
  return 0.0;
}

}  // namespace

Vec3 ToShipFrame(const Vec3& v, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {v.x(), c * v.y() + s * v.z(), -s * v.y() + c * v.z()};
}

Eigen::VectorXd HarmonicAmplitudes(const Eigen::VectorXd& f, int k_max) {
  const int n = static_cast<int>(f.size());
  Eigen::VectorXd a(k_max + 1);
  for (int k = 0; k <= k_max; ++k) {
    std::complex<double> s = 0;
    for (int j = 0; j < n; ++j) s += f[j] * std::exp(std::complex<double>(0, -2 * kPi * k * j / n));
    a[k] = k == 0 ? s.real() / n : 2.0 * std::abs(s) / n;
  }
  return a;
}

UnsteadyPropellerSolver::UnsteadyPropellerSolver(const PanelMesh& mesh, double diameter, const UnsteadyOptions& o)
    : mesh_(&mesh), diameter_(diameter), o_(o) {
  const auto t0 = std::chrono::steady_clock::now();
  z_ = mesh.blades;
  if (!(o.step_deg > 0) || !std::isfinite(o.step_deg)) {
    status_ = Status::Make(StatusCode::kInvalidInput, "unsteady: the blade-angle step must be positive");
    return;
  }
  const double per_blade = 360.0 / (z_ * o.step_deg);
  nb_ = static_cast<int>(std::lround(per_blade));
  if (nb_ < 1 || std::abs(per_blade - nb_) > 1e-9 * per_blade) {
    std::ostringstream os;
    os << "unsteady: the step " << o.step_deg << " deg does not divide the blade spacing 360/Z = " << 360.0 / z_
       << " deg (the key-blade lag needs an integer number of steps per blade)";
    status_ = Status::Make(StatusCode::kInvalidInput, os.str());
    return;
  }
  nrev_ = nb_ * z_;
  status_ = MakeKeyBladeLayout(mesh, &layout_);
  if (!status_.ok()) return;
  const double wake_angle = WakePanelAngle(mesh) * 180.0 / kPi;
  if (std::abs(wake_angle - o.step_deg) > 1e-6 * o.step_deg) {
    std::ostringstream os;
    os << "unsteady: the wake panels span " << wake_angle << " deg but the step is " << o.step_deg
       << " deg (mesh.wake.panel_angle_deg must equal the blade-angle step: one wake panel per step)";
    status_ = Status::Make(StatusCode::kInvalidInput, os.str());
    return;
  }
  const int np = static_cast<int>(mesh.panels.size()), n = layout_.size(), ns = layout_.strips();
  // Per-blade body matrices.
  dipole_.resize(z_);
  source_.resize(z_);
  for (int b = 0; b < z_; ++b) {
    InfluenceColumns cols;
    cols.body.assign(np, -1);
    cols.wake.assign(np, -1);
    cols.body_count = n;
    cols.wake_count = 0;
    for (int p = 0; p < np; ++p)
      if (mesh.panels[p].blade == b && mesh.panels[p].kind != PanelKind::kWake) cols.body[p] = layout_.fold[p];
    KeyBladeMatrices m;
    status_ = AssembleInfluenceColumns(mesh, layout_, cols, &m);
    if (!status_.ok()) return;
    dipole_[b] = std::move(m.dipole);
    source_[b] = std::move(m.source);
    if (b == 0) points_ = m.points;
  }
  // Wake folded by strip and lag.
  {
    InfluenceColumns cols;
    cols.body.assign(np, -1);
    cols.wake.assign(np, -1);
    cols.body_count = 0;
    cols.wake_count = ns * nrev_;
    for (int p = 0; p < np; ++p) {
      const Panel& q = mesh.panels[p];
      if (q.kind != PanelKind::kWake) continue;
      cols.wake[p] = q.strip * nrev_ + Mod(q.chord_index + q.blade * nb_, nrev_);
    }
    KeyBladeMatrices m;
    status_ = AssembleInfluenceColumns(mesh, layout_, cols, &m);
    if (!status_.ok()) return;
    wake_ = std::move(m.wake);
  }
  ScopedEigenSingleThread one;
  {
    Eigen::MatrixXd a = -dipole_[0];
    a.diagonal().array() += 2 * kPi;
    lu_.compute(a);
  }
  dipole_[0].resize(0, 0);
  const Eigen::VectorXd u = lu_.matrixLU().diagonal().cwiseAbs();
  if (!(u.minCoeff() > 1e-12 * u.maxCoeff()) || !u.allFinite()) {
    status_ = Status::Make(StatusCode::kSingular, "unsteady: key-blade matrix 2 pi I - D is singular");
    return;
  }
  Eigen::MatrixXd w0(n, ns);
  for (int m = 0; m < ns; ++m) w0.col(m) = wake_.col(m * nrev_);
  cw_ = lu_.solve(w0);
  setup_seconds_ = Seconds(t0);
}

UnsteadyResult UnsteadyPropellerSolver::Solve(double J, const WakeField& wakef) const {
  UnsteadyResult r;
  if (!status_.ok()) {
    r.status = status_;
    return r;
  }
  if (!(J > 0) || !std::isfinite(J)) {
    r.status = Status::Make(StatusCode::kInvalidInput, "unsteady: advance ratio J must be positive and finite");
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  ScopedEigenSingleThread one;
  const int n = layout_.size(), ns = layout_.strips(), N = nrev_;
  const double rps = 10.0, omega = 2 * kPi * rps, vref = J * rps * diameter_, radius = 0.5 * diameter_;
  const double dtheta = o_.step_deg * kPi / 180.0, dt = dtheta / omega, psi0 = o_.start_angle_deg * kPi / 180.0;
  const double vn2 = rps * diameter_ * rps * diameter_;
  const Vec3 big_omega(-omega, 0, 0);
  r.steps_per_revolution = N;
  r.blades = z_;

  // Inflow (paper eq. 1) and sources sigma = -V_in.n (eq. 16) of every step.
  std::vector<std::vector<Vec3>> vin(N, std::vector<Vec3>(n));
  Eigen::MatrixXd sigma(n, N);
  for (int s = 0; s < N; ++s) {
    const double psi = psi0 + s * dtheta;
    for (int u = 0; u < n; ++u) {
      const Vec3& x = points_[u];
      vin[s][u] = wakef.BladeFrameVelocity(x, psi, radius, vref) - big_omega.cross(x);
      sigma(u, s) = -vin[s][u].dot(mesh_->panels[layout_.unknown_panel[u]].normal);
    }
  }
  if (!sigma.allFinite()) {
    r.status = Status::Make(StatusCode::kInvalidInput, "unsteady: non-finite inflow");
    return r;
  }
  // Source part of the right-hand side of paper eq. 20,
  // rhs_s(:, s) = -sum_b S^b sigma(:, s - b N_b).
  Eigen::MatrixXd rhs_s = Eigen::MatrixXd::Zero(n, N);
  for (int b = 0; b < z_; ++b) {
    Eigen::MatrixXd shifted(n, N);
    for (int s = 0; s < N; ++s) shifted.col(s) = sigma.col(Mod(s - b * nb_, N));
    rhs_s.noalias() -= source_[b] * shifted;
  }

  // Kutta evaluation at step s for potential phi with history phi(s-1), phi(s-2).
  std::vector<Eigen::VectorXd> phi_h(N), cp_h(N);
  Eigen::MatrixXd gamma_h(ns, N);
  struct Eval {
    Eigen::VectorXd cp, jump;
    std::vector<Vec3> q;
    double residual = 0;
    Status st;
  };
  auto evaluate = [&](const Eigen::VectorXd& phi, int s, Eval* e) {
    e->st = SurfaceVelocity(*mesh_, layout_, phi, vin[s], &e->q);
    // Bernoulli in the blade frame (paper eq. 8), dphi/dt by second-order backward differences.
    const Eigen::VectorXd dphidt = (3 * phi - 4 * phi_h[Mod(s - 1, N)] + phi_h[Mod(s - 2, N)]) / (2 * dt);
    e->cp.resize(n);
    for (int u = 0; u < n; ++u) e->cp[u] = (vin[s][u].squaredNorm() - e->q[u].squaredNorm() - 2 * dphidt[u]) / vn2;
    e->jump.resize(ns);
    for (int m = 0; m < ns; ++m) e->jump[m] = e->cp[layout_.te_back[m]] - e->cp[layout_.te_face[m]];
    e->residual = ns ? e->jump.cwiseAbs().maxCoeff() : 0.0;
  };

  // Morino Kutta condition (paper eq. 15): operator (I - K C_w) and the TE difference K.
  Eigen::MatrixXd kc(ns, ns);
  for (int m = 0; m < ns; ++m) kc.row(m) = cw_.row(layout_.te_back[m]) - cw_.row(layout_.te_face[m]);
  const Eigen::PartialPivLU<Eigen::MatrixXd> morino(Eigen::MatrixXd::Identity(ns, ns) - kc);
  auto te_diff = [&](const Eigen::VectorXd& phi) {
    Eigen::VectorXd k(ns);
    for (int m = 0; m < ns; ++m) k[m] = phi[layout_.te_back[m]] - phi[layout_.te_face[m]];
    return k;
  };

  // Steady start in the mean inflow: folded matrices, Morino Kutta.
  {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int b = 1; b < z_; ++b) a -= dipole_[b];
    Eigen::MatrixXd w_fold = Eigen::MatrixXd::Zero(n, ns);
    for (int m = 0; m < ns; ++m)
      for (int d = 0; d < N; ++d) w_fold.col(m) += wake_.col(m * N + d);
    // (A0 - sum_{b>=1} D^b) phi = rhs_mean + W_fold gamma; with A0^-1: (I - A0^-1 sum D^b) phi = ...
    Eigen::MatrixXd lhs = lu_.solve(a);
    lhs.diagonal().array() += 1.0;
    const Eigen::PartialPivLU<Eigen::MatrixXd> steady(lhs);
    const Eigen::VectorXd phi0 = steady.solve(lu_.solve(Eigen::VectorXd(rhs_s.rowwise().mean())));
    const Eigen::MatrixXd cws = steady.solve(lu_.solve(w_fold));
    Eigen::MatrixXd kcs(ns, ns);
    for (int m = 0; m < ns; ++m) kcs.row(m) = cws.row(layout_.te_back[m]) - cws.row(layout_.te_face[m]);
    const Eigen::VectorXd g = Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(ns, ns) - kcs).solve(te_diff(phi0));
    const Eigen::VectorXd phi = phi0 + cws * g;
    for (int s = 0; s < N; ++s) {
      phi_h[s] = phi;
      gamma_h.col(s) = g;
    }
  }

  // Time stepping.
  const double f_scale = 1.0 / (o_.bem.rho * rps * rps * std::pow(diameter_, 4));
  const double q_ref = 0.5 * o_.bem.rho * vn2;
  r.angle_deg.resize(N);
  r.blade.resize(N, 6);
  r.kutta_residual.resize(N);
  r.kutta_iterations.resize(N);
  if (o_.keep_fields) {
    r.phi.resize(N);
    r.cp.resize(N);
    r.panel_force.resize(N);
  }
  Eigen::VectorXd kt_prev = Eigen::VectorXd::Constant(N, std::numeric_limits<double>::quiet_NaN());
  Eigen::MatrixXd jac;  // pressure-Kutta Jacobian d jump / d gamma (kept between steps)
  Eigen::PartialPivLU<Eigen::MatrixXd> jac_lu;
  Eigen::VectorXd hist(ns * N);
  Eval ev, trial;
  bool periodic = false;
  for (int rev = 0; rev < o_.max_revolutions && !periodic; ++rev) {
    for (int s = 0; s < N; ++s) {
      ++r.total_steps;
      // Explicit right-hand side of paper eq. 20: sources, other blades, older wake (the jumps
      // shed earlier, convected along the wake as in eq. 14).
      Eigen::VectorXd rhs = rhs_s.col(s);
      for (int b = 1; b < z_; ++b) rhs.noalias() += dipole_[b] * phi_h[Mod(s - b * nb_, N)];
      for (int m = 0; m < ns; ++m) {
        hist[m * N] = 0.0;
        for (int d = 1; d < N; ++d) hist[m * N + d] = gamma_h(m, Mod(s - d, N));
      }
      rhs.noalias() += wake_ * hist;
      const Eigen::VectorXd phi0 = lu_.solve(rhs);
      Eigen::VectorXd gamma = morino.solve(te_diff(phi0));
      Eigen::VectorXd phi = phi0 + cw_ * gamma;
      evaluate(phi, s, &ev);
      if (!ev.st.ok()) {
        r.status = ev.st;
        return r;
      }
      int it = 0;
      if (o_.bem.kutta == KuttaCondition::kPressure && ns > 0) {
        // Newton with the Jacobian of an earlier step, refreshed (by perturbation) when a step
        // fails or the residual falls by less than half.
        bool refresh = jac.size() == 0, fresh = false;
        while (ev.residual >= o_.bem.kutta_tolerance && it < o_.bem.kutta_max_iterations) {
          ++it;
          if (refresh) {
            const double h = 1e-7 * std::max(gamma.cwiseAbs().maxCoeff(), 1e-6 * vref * diameter_);
            jac.resize(ns, ns);
            for (int k = 0; k < ns; ++k) {
              evaluate(phi + h * cw_.col(k), s, &trial);
              jac.col(k) = (trial.jump - ev.jump) / h;
            }
            jac_lu.compute(jac);
            refresh = false;
            fresh = true;
          }
          const Eigen::VectorXd step = jac_lu.solve(ev.jump);
          bool accepted = false;
          double lambda = 1.0;
          for (int half = 0; half < 6 && !accepted && step.allFinite(); ++half, lambda *= 0.5) {
            const Eigen::VectorXd g2 = gamma - lambda * step;
            const Eigen::VectorXd p2 = phi0 + cw_ * g2;
            evaluate(p2, s, &trial);
            if (trial.st.ok() && trial.residual < ev.residual) {
              accepted = true;
              refresh = trial.residual > 0.5 * ev.residual;
              fresh = false;
              gamma = g2;
              phi = p2;
              std::swap(ev, trial);
            }
          }
          if (!accepted) {
            if (fresh) break;  // even a fresh Jacobian gives no descent
            refresh = true;
          }
        }
      }
      // Forces of the key blade (blade frame; paper eq. 11 per panel, plus friction), then the
      // ship frame.
      Vec3 f = Vec3::Zero(), mo = Vec3::Zero();
      std::vector<Vec3> pf;
      if (o_.keep_fields) pf.assign(n, Vec3::Zero());
      for (int u = 0; u < n; ++u) {
        const Panel& p = mesh_->panels[layout_.unknown_panel[u]];
        if (p.kind != PanelKind::kBlade) continue;
        const Vec3& q = ev.q[u];
        const double qn = q.norm();
        const Vec3 fu = -q_ref * ev.cp[u] * p.area * p.normal +
                        (qn > 0 ? Vec3(0.5 * o_.bem.rho * o_.bem.friction_coefficient * qn * p.area * q) : Vec3::Zero());
        f += fu;
        mo += p.centroid.cross(fu);
        if (o_.keep_fields) pf[u] = fu;
      }
      const double psi = psi0 + s * dtheta;
      const Vec3 fs = ToShipFrame(f, psi), ms = ToShipFrame(mo, psi);
      r.angle_deg[s] = psi * 180.0 / kPi;
      r.blade.row(s) << fs.x() * f_scale, fs.y() * f_scale, fs.z() * f_scale, ms.x() * f_scale / diameter_,
          ms.y() * f_scale / diameter_, ms.z() * f_scale / diameter_;
      r.kutta_residual[s] = ev.residual;
      r.kutta_iterations[s] = it;
      if (o_.keep_fields) {
        r.phi[s] = phi;
        r.cp[s] = ev.cp;
        r.panel_force[s] = std::move(pf);
      }
      phi_h[s] = phi;
      gamma_h.col(s) = gamma;
    }
    r.revolutions = rev + 1;
    const Eigen::VectorXd kt = -r.blade.col(0);
    if (rev > 0) {
      const double change = (kt - kt_prev).cwiseAbs().maxCoeff();
      r.revolution_change.push_back(change);
      periodic = rev + 1 >= o_.min_revolutions && change < o_.periodic_tolerance;
    }
    kt_prev = kt;
  }
  // Bearing forces: blade b at step s carries the key blade's ship-frame load of step s - b N_b.
  r.total = Eigen::MatrixXd::Zero(N, 6);
  for (int s = 0; s < N; ++s)
    for (int b = 0; b < z_; ++b) r.total.row(s) += r.blade.row(Mod(s - b * nb_, N));
  r.kt_blade = -r.blade.col(0);
  r.kq_blade = r.blade.col(3);
  r.kt_total = -r.total.col(0);
  r.kq_total = r.total.col(3);
  r.mean_kt = r.kt_total.mean();
  r.mean_kq = r.kq_total.mean();
  r.seconds_steps = Seconds(t0);
  r.seconds_setup = setup_seconds_;
  if (!r.blade.allFinite()) {
    r.status = Status::Make(StatusCode::kNumericalError, "unsteady: non-finite forces");
  } else if (!periodic) {
    std::ostringstream os;
    os << "unsteady: no periodic state after " << r.revolutions << " revolutions: max |Delta K_T| = "
       << (r.revolution_change.empty() ? std::numeric_limits<double>::quiet_NaN() : r.revolution_change.back())
       << " (tolerance " << o_.periodic_tolerance << ")";
    r.status = Status::Make(StatusCode::kNotConverged, os.str());
  }
  return r;
}

}  // namespace hf

#include "solver/bem/unsteady_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

#include "parametrization/core/timing.hpp"
#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/forces.hpp"
#include "solver/bem/morino_operator.hpp"
#include "solver/bem/pressure_kutta.hpp"
#include "solver/bem/shaft_speed.hpp"
#include "solver/bem/surface_velocity.hpp"

namespace hf {

namespace {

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
       << " deg (the wake panel angle of the mesh must equal the blade-angle step: one wake panel per step)";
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
  status_ = FactorMorinoOperator(dipole_[0], &lu_);
  dipole_[0].resize(0, 0);
  if (!status_.ok()) {
    status_.message = "unsteady: " + status_.message;
    return;
  }
  ScopedEigenSingleThread one;
  Eigen::MatrixXd w0(n, ns);
  for (int m = 0; m < ns; ++m) w0.col(m) = wake_.col(m * nrev_);
  cw_ = lu_.solve(w0);
  setup_seconds_ = Seconds(t0);
}

/// One Solve: inflow, histories and time stepping at one advance ratio in one wake
/// (docs/theory.md 3.2-3.8). Works on the solver's matrices; Eigen single-threaded by the caller.
class UnsteadyPropellerSolver::Run {
 public:
  Run(const UnsteadyPropellerSolver& solver, double J);
  /// Inflow (paper eq. 1) and sources sigma = -V_in.n (eq. 16) of every step, and the source part
  /// of the right-hand side of eq. 20, rhs_s(:, s) = -sum_b S^b sigma(:, s - b N_b).
  Status Inflow(const WakeField& wake);
  /// Histories set to the steady solution in the mean inflow (docs/theory.md 3.7).
  Status SteadyStart();
  /// Revolutions of time steps until K_T is periodic (or max_revolutions); fills the key blade's
  /// columns of *r; *periodic tells whether the periodicity test was met.
  Status Revolutions(UnsteadyResult* r, bool* periodic);

 private:
  /// Flow of one trial potential at step s: surface velocity, C_p and its TE jump.
  struct Eval {
    Eigen::VectorXd cp, jump;
    std::vector<Vec3> q;
    double residual = 0;
    Status st;
  };
  void Evaluate(const Eigen::VectorXd& phi, int s, Eval* e) const;
  /// Step s (docs/theory.md 3.3-3.5): explicit right-hand side, Morino start, pressure Kutta.
  /// Leaves the accepted flow in ev_; *phi, *gamma its potential and shed jumps.
  Status Step(int s, Eigen::VectorXd* phi, Eigen::VectorXd* gamma, int* iterations);
  /// Key-blade forces of step s from ev_ into row s of r->blade (and the fields when kept).
  void Record(int s, const Eigen::VectorXd& phi, int iterations, UnsteadyResult* r) const;

  const UnsteadyPropellerSolver& u_;
  const int n_, ns_, N_;
  const double rps_ = kSolverRps, omega_, vref_, dtheta_, dt_, psi0_, vn2_;
  std::vector<std::vector<Vec3>> vin_;
  Eigen::MatrixXd rhs_s_;
  std::vector<Eigen::VectorXd> phi_h_;  ///< phi of the last N steps
  Eigen::MatrixXd gamma_h_;             ///< shed jumps of the last N steps, Ns x N
  Eigen::VectorXd hist_;                ///< the wake's explicit jumps, column m N + d
  MorinoKutta morino_;
  PressureKutta kutta_;                 ///< Jacobian kept from step to step
  Eval ev_, trial_;
};

namespace {

PressureKuttaOptions UnsteadyKuttaOptions(const SteadyOptions& bem, double vref, double diameter) {
  PressureKuttaOptions ko;
  ko.tolerance = bem.kutta_tolerance;
  ko.max_iterations = bem.kutta_max_iterations;
  ko.refresh_ratio = 0.5;
  ko.perturbation_floor = 1e-6 * vref * diameter;
  ko.pivoting = Pivoting::kPartial;
  return ko;
}

}  // namespace

UnsteadyPropellerSolver::Run::Run(const UnsteadyPropellerSolver& u, double J)
    : u_(u),
      n_(u.layout_.size()),
      ns_(u.layout_.strips()),
      N_(u.nrev_),
      omega_(2 * kPi * rps_),
      vref_(J * rps_ * u.diameter_),
      dtheta_(u.o_.step_deg * kPi / 180.0),
      dt_(dtheta_ / omega_),
      psi0_(u.o_.start_angle_deg * kPi / 180.0),
      vn2_(rps_ * u.diameter_ * rps_ * u.diameter_),
      phi_h_(N_),
      gamma_h_(ns_, N_),
      hist_(ns_ * N_),
      morino_(Pivoting::kPartial),
      kutta_(u.cw_, UnsteadyKuttaOptions(u.o_.bem, vref_, u.diameter_)) {}

Status UnsteadyPropellerSolver::Run::Inflow(const WakeField& wake) {
  const double radius = 0.5 * u_.diameter_;
  const Vec3 big_omega(-omega_, 0, 0);
  vin_.assign(N_, std::vector<Vec3>(n_));
  Eigen::MatrixXd sigma(n_, N_);
  for (int s = 0; s < N_; ++s) {
    const double psi = psi0_ + s * dtheta_;
    for (int u = 0; u < n_; ++u) {
      const Vec3& x = u_.points_[u];
      vin_[s][u] = wake.BladeFrameVelocity(x, psi, radius, vref_) - big_omega.cross(x);
      sigma(u, s) = -vin_[s][u].dot(u_.mesh_->panels[u_.layout_.unknown_panel[u]].normal);
    }
  }
  if (!sigma.allFinite()) return Status::Make(StatusCode::kInvalidInput, "unsteady: non-finite inflow");
  rhs_s_ = Eigen::MatrixXd::Zero(n_, N_);
  for (int b = 0; b < u_.z_; ++b) {
    Eigen::MatrixXd shifted(n_, N_);
    for (int s = 0; s < N_; ++s) shifted.col(s) = sigma.col(Mod(s - b * u_.nb_, N_));
    rhs_s_.noalias() -= u_.source_[b] * shifted;
  }
  return Status::Ok();
}

Status UnsteadyPropellerSolver::Run::SteadyStart() {
  // Folded matrices: (A0 - sum_{b>=1} D^b) phi = rhs_mean + W_fold gamma, multiplied by A0^-1:
  // (I - A0^-1 sum D^b) phi = ...; Morino Kutta condition on the folded wake response.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int b = 1; b < u_.z_; ++b) a -= u_.dipole_[b];
  Eigen::MatrixXd w_fold = Eigen::MatrixXd::Zero(n_, ns_);
  for (int m = 0; m < ns_; ++m)
    for (int d = 0; d < N_; ++d) w_fold.col(m) += u_.wake_.col(m * N_ + d);
  Eigen::MatrixXd lhs = u_.lu_.solve(a);
  lhs.diagonal().array() += 1.0;
  const Eigen::PartialPivLU<Eigen::MatrixXd> steady(lhs);
  const Eigen::VectorXd phi0 = steady.solve(u_.lu_.solve(Eigen::VectorXd(rhs_s_.rowwise().mean())));
  const Eigen::MatrixXd cws = steady.solve(u_.lu_.solve(w_fold));
  MorinoKutta morino(Pivoting::kPartial);
  Status st = morino.Factor(u_.layout_, cws);
  if (!st.ok()) return Status::Make(st.code, "unsteady start: " + st.message);
  const Eigen::VectorXd g = morino.Solve(phi0);
  const Eigen::VectorXd phi = phi0 + cws * g;
  for (int s = 0; s < N_; ++s) {
    phi_h_[s] = phi;
    gamma_h_.col(s) = g;
  }
  // The Morino Kutta operator of the time steps (d = 0 wake columns, implicit).
  st = morino_.Factor(u_.layout_, u_.cw_);
  if (!st.ok()) return Status::Make(st.code, "unsteady: " + st.message);
  return Status::Ok();
}

void UnsteadyPropellerSolver::Run::Evaluate(const Eigen::VectorXd& phi, int s, Eval* e) const {
  const KeyBladeLayout& layout = u_.layout_;
  e->st = SurfaceVelocity(*u_.mesh_, layout, phi, vin_[s], &e->q);
  // Bernoulli in the blade frame (paper eq. 8), dphi/dt by second-order backward differences.
  const Eigen::VectorXd dphidt = (3 * phi - 4 * phi_h_[Mod(s - 1, N_)] + phi_h_[Mod(s - 2, N_)]) / (2 * dt_);
  e->cp.resize(n_);
  for (int u = 0; u < n_; ++u) e->cp[u] = (vin_[s][u].squaredNorm() - e->q[u].squaredNorm() - 2 * dphidt[u]) / vn2_;
  e->jump.resize(ns_);
  for (int m = 0; m < ns_; ++m) e->jump[m] = e->cp[layout.te_back[m]] - e->cp[layout.te_face[m]];
  e->residual = ns_ ? e->jump.cwiseAbs().maxCoeff() : 0.0;
}

Status UnsteadyPropellerSolver::Run::Step(int s, Eigen::VectorXd* phi, Eigen::VectorXd* gamma, int* iterations) {
  // Explicit right-hand side of paper eq. 20: sources, other blades, older wake (the jumps shed
  // earlier, convected along the wake as in eq. 14).
  Eigen::VectorXd rhs = rhs_s_.col(s);
  for (int b = 1; b < u_.z_; ++b) rhs.noalias() += u_.dipole_[b] * phi_h_[Mod(s - b * u_.nb_, N_)];
  for (int m = 0; m < ns_; ++m) {
    hist_[m * N_] = 0.0;
    for (int d = 1; d < N_; ++d) hist_[m * N_ + d] = gamma_h_(m, Mod(s - d, N_));
  }
  rhs.noalias() += u_.wake_ * hist_;
  const Eigen::VectorXd phi0 = u_.lu_.solve(rhs);
  *gamma = morino_.Solve(phi0);
  *phi = phi0 + u_.cw_ * *gamma;
  Evaluate(*phi, s, &ev_);
  *iterations = 0;
  if (!ev_.st.ok()) return ev_.st;
  if (u_.o_.bem.kutta != KuttaCondition::kPressure || ns_ == 0) return Status::Ok();
  // Pressure Kutta condition (pressure_kutta.hpp); not meeting the tolerance at a step is not an
  // error here: the step's residual is reported in UnsteadyResult::kutta_residual.
  const KuttaFlow te_flow{[&](const Eigen::VectorXd& p, Eigen::VectorXd* jump) {
                         Evaluate(p, s, &trial_);
                         *jump = trial_.jump;
                         return trial_.st;
                       },
                       [&] { std::swap(ev_, trial_); }};
  KuttaIterate x{*gamma, *phi, ev_.jump, ev_.residual};
  const Status st = kutta_.Iterate(phi0, te_flow, &x, iterations);
  *gamma = std::move(x.delta_phi);
  *phi = std::move(x.phi);
  if (!st.ok() && st.code != StatusCode::kNotConverged) return Status::Make(st.code, "unsteady: " + st.message);
  return Status::Ok();
}

void UnsteadyPropellerSolver::Run::Record(int s, const Eigen::VectorXd& phi, int iterations, UnsteadyResult* r) const {
  // Forces of the key blade (forces.hpp, blade frame), then the ship frame.
  const SteadyOptions& bem = u_.o_.bem;
  const bool keep = u_.o_.keep_fields;
  std::vector<Vec3> pressure, friction;
  const BladeForces f = IntegrateBladeForces(*u_.mesh_, u_.layout_, ev_.cp, ev_.q, 0.5 * bem.rho * vn2_, bem.rho,
                                             bem.friction_coefficient, keep ? &pressure : nullptr,
                                             keep ? &friction : nullptr);
  const double f_scale = 1.0 / (bem.rho * rps_ * rps_ * std::pow(u_.diameter_, 4)), d = u_.diameter_;
  const double psi = psi0_ + s * dtheta_;
  const Vec3 fs = ToShipFrame(f.force_viscous, psi), ms = ToShipFrame(f.moment_viscous, psi);
  r->angle_deg[s] = psi * 180.0 / kPi;
  r->blade.row(s) << fs.x() * f_scale, fs.y() * f_scale, fs.z() * f_scale, ms.x() * f_scale / d,
      ms.y() * f_scale / d, ms.z() * f_scale / d;
  r->kutta_residual[s] = ev_.residual;
  r->kutta_iterations[s] = iterations;
  if (keep) {
    for (int u = 0; u < n_; ++u) pressure[u] += friction[u];
    r->phi[s] = phi;
    r->cp[s] = ev_.cp;
    r->panel_force[s] = std::move(pressure);
  }
}

Status UnsteadyPropellerSolver::Run::Revolutions(UnsteadyResult* r, bool* periodic) {
  r->angle_deg.resize(N_);
  r->blade.resize(N_, 6);
  r->kutta_residual.resize(N_);
  r->kutta_iterations.resize(N_);
  if (u_.o_.keep_fields) {
    r->phi.resize(N_);
    r->cp.resize(N_);
    r->panel_force.resize(N_);
  }
  Eigen::VectorXd kt_prev = Eigen::VectorXd::Constant(N_, std::numeric_limits<double>::quiet_NaN());
  Eigen::VectorXd phi, gamma;
  *periodic = false;
  for (int rev = 0; rev < u_.o_.max_revolutions && !*periodic; ++rev) {
    for (int s = 0; s < N_; ++s) {
      ++r->total_steps;
      int iterations = 0;
      const Status st = Step(s, &phi, &gamma, &iterations);
      if (!st.ok()) return st;
      Record(s, phi, iterations, r);
      phi_h_[s] = phi;
      gamma_h_.col(s) = gamma;
    }
    r->revolutions = rev + 1;
    const Eigen::VectorXd kt = -r->blade.col(0);
    if (rev > 0) {
      const double change = (kt - kt_prev).cwiseAbs().maxCoeff();
      r->revolution_change.push_back(change);
      *periodic = rev + 1 >= u_.o_.min_revolutions && change < u_.o_.periodic_tolerance;
    }
    kt_prev = kt;
  }
  return Status::Ok();
}

UnsteadyResult UnsteadyPropellerSolver::Solve(double J, const WakeField& wake) const {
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
  const int N = nrev_;
  r.steps_per_revolution = N;
  r.blades = z_;
  Run run(*this, J);
  bool periodic = false;
  r.status = run.Inflow(wake);
  if (r.status.ok()) r.status = run.SteadyStart();
  if (r.status.ok()) r.status = run.Revolutions(&r, &periodic);
  if (!r.status.ok()) return r;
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

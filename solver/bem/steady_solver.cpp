#include "solver/bem/steady_solver.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "solver/bem/surface_velocity.hpp"

namespace hf {

namespace {


double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SteadyLiftingSolver::SteadyLiftingSolver(const PanelMesh& mesh) : mesh_(&mesh) {
  // Degenerate input first: a panel of zero (or non-finite) area has no normal and would give NaN
  // influence coefficients. Collapsed-edge panels (triangles) have a positive area and are fine.
  double max_area = 0;
  for (const Panel& p : mesh.panels) max_area = std::max(max_area, std::isfinite(p.area) ? p.area : 0.0);
  for (std::size_t i = 0; i < mesh.panels.size(); ++i) {
    const Panel& p = mesh.panels[i];
    if (p.kind == PanelKind::kWake || p.blade == 0 || p.kind == PanelKind::kHub) {
      if (!(std::isfinite(p.area) && p.area > 1e-12 * max_area)) {
        std::ostringstream os;
        os << "panel " << i << " (kind " << static_cast<int>(p.kind) << ", blade " << p.blade << ", strip " << p.strip
           << ", index " << p.chord_index << ") has zero area " << p.area << " m^2: degenerate geometry";
        status_ = Status::Make(StatusCode::kInvalidInput, os.str());
        return;
      }
    }
  }
  status_ = MakeKeyBladeLayout(mesh, &layout_);
  if (!status_.ok()) return;
  auto t0 = std::chrono::steady_clock::now();
  status_ = AssembleKeyBladeMatrices(mesh, layout_, &matrices_);
  assembly_seconds_ = Seconds(t0);
  if (!status_.ok()) return;
  t0 = std::chrono::steady_clock::now();
  const int n = layout_.size();
  // A = 2 pi I - D (paper eq. 21), built in place of the dipole matrix's copy; single-threaded LU
  // (docs/conventions.md 9.7).
  const int threads = Eigen::nbThreads();
  Eigen::setNbThreads(1);
  {
    Eigen::MatrixXd a = -matrices_.dipole;
    a.diagonal().array() += 2 * kPi;
    lu_.compute(a);
  }
  const Eigen::VectorXd u = lu_.matrixLU().diagonal().cwiseAbs();
  if (!(u.minCoeff() > 1e-12 * u.maxCoeff()) || !u.allFinite()) {
    Eigen::setNbThreads(threads);
    status_ = Status::Make(StatusCode::kSingular, "key-blade matrix 2 pi I - D is singular");
    return;
  }
  c_ = lu_.solve(matrices_.wake);
  Eigen::setNbThreads(threads);
  factor_seconds_ = Seconds(t0);
  if (!c_.allFinite()) status_ = Status::Make(StatusCode::kNumericalError, "A^-1 W not finite");
  (void)n;
}

void SteadyLiftingSolver::Evaluate(const Eigen::VectorXd& phi, const std::vector<Vec3>& v_in,
                                   double v_ref, SteadyFlow* flow, Status* st) const {
  *st = SurfaceVelocity(*mesh_, layout_, phi, v_in, &flow->velocity);
  const int n = layout_.size(), ns = layout_.strips();
  flow->cp.resize(n);
  const double inv = 1.0 / (v_ref * v_ref);
  // Steady Bernoulli in the blade frame (paper eq. 8 without dphi/dt).
  for (int u = 0; u < n; ++u) flow->cp[u] = (v_in[u].squaredNorm() - flow->velocity[u].squaredNorm()) * inv;
  flow->te_cp_jump.resize(ns);
  for (int m = 0; m < ns; ++m) flow->te_cp_jump[m] = flow->cp[layout_.te_back[m]] - flow->cp[layout_.te_face[m]];
  flow->kutta_residual = ns > 0 ? flow->te_cp_jump.cwiseAbs().maxCoeff() : 0.0;
  if (st->ok() && !(flow->cp.allFinite()))
    *st = Status::Make(StatusCode::kNumericalError, "non-finite pressure coefficient");
}

Status SteadyLiftingSolver::Solve(const std::vector<Vec3>& v_in, double v_ref,
                                  const SteadyOptions& options, SteadyFlow* flow) const {
  SteadyFlow& f = *flow;
  f = SteadyFlow{};
  auto fail = [&](Status s) {
    f.status = s;
    return s;
  };
  if (!status_.ok()) return fail(status_);
  const int n = layout_.size(), ns = layout_.strips();
  if (static_cast<int>(v_in.size()) != n)
    return fail(Status::Make(StatusCode::kInvalidInput, "inflow size differs from the number of unknowns"));
  if (!(v_ref > 0) || !std::isfinite(v_ref))
    return fail(Status::Make(StatusCode::kInvalidInput, "reference speed must be positive"));
  // Kinematic condition on the blade and hub, sigma = dphi/dn = -V_in.n (paper eq. 16).
  f.sigma.resize(n);
  for (int u = 0; u < n; ++u) {
    if (!v_in[u].allFinite()) return fail(Status::Make(StatusCode::kInvalidInput, "non-finite inflow"));
    f.sigma[u] = -v_in[u].dot(mesh_->panels[layout_.unknown_panel[u]].normal);
  }
  const int threads = Eigen::nbThreads();
  Eigen::setNbThreads(1);
  const Eigen::VectorXd phi0 = lu_.solve(-(matrices_.source * f.sigma));
  Eigen::setNbThreads(threads);
  // Morino Kutta condition (paper eq. 15): (I - K C) dphi = K phi0.
  Eigen::MatrixXd kc(ns, ns);
  Eigen::VectorXd kphi0(ns);
  for (int m = 0; m < ns; ++m) {
    kc.row(m) = c_.row(layout_.te_back[m]) - c_.row(layout_.te_face[m]);
    kphi0[m] = phi0[layout_.te_back[m]] - phi0[layout_.te_face[m]];
  }
  const Eigen::MatrixXd lhs = Eigen::MatrixXd::Identity(ns, ns) - kc;
  Eigen::FullPivLU<Eigen::MatrixXd> small(lhs);
  if (!small.isInvertible())
    return fail(Status::Make(StatusCode::kSingular, "Morino Kutta system I - K C is singular"));
  f.delta_phi = small.solve(kphi0);
  f.phi = phi0 + c_ * f.delta_phi;
  Status st;
  Evaluate(f.phi, v_in, v_ref, &f, &st);
  if (!st.ok()) return fail(st);

  if (options.kutta == KuttaCondition::kPressure && ns > 0) {
    SteadyFlow trial;
    int it = 0;
    while (f.kutta_residual >= options.kutta_tolerance && it < options.kutta_max_iterations) {
      ++it;
      // Jacobian J_mk = dR_m / d dphi_k by forward perturbation (phi + h C_k: no new solve).
      const double h = 1e-7 * std::max(f.delta_phi.cwiseAbs().maxCoeff(), 1e-6 * v_ref);
      Eigen::MatrixXd jac(ns, ns);
      for (int k = 0; k < ns; ++k) {
        Evaluate(f.phi + h * c_.col(k), v_in, v_ref, &trial, &st);
        if (!st.ok()) return fail(st);
        jac.col(k) = (trial.te_cp_jump - f.te_cp_jump) / h;
      }
      Eigen::FullPivLU<Eigen::MatrixXd> jlu(jac);
      if (!jlu.isInvertible())
        return fail(Status::Make(StatusCode::kSingular, "pressure-Kutta Jacobian is singular"));
      const Eigen::VectorXd step = jlu.solve(f.te_cp_jump);
      if (!step.allFinite())
        return fail(Status::Make(StatusCode::kNumericalError, "non-finite pressure-Kutta step"));
      // Step halving while the residual grows.
      double lambda = 1.0;
      bool accepted = false;
      for (int half = 0; half < 8 && !accepted; ++half, lambda *= 0.5) {
        const Eigen::VectorXd dphi = f.delta_phi - lambda * step;
        const Eigen::VectorXd phi = phi0 + c_ * dphi;
        Evaluate(phi, v_in, v_ref, &trial, &st);
        if (st.ok() && trial.kutta_residual < f.kutta_residual) {
          f.delta_phi = dphi;
          f.phi = phi;
          f.velocity = trial.velocity;
          f.cp = trial.cp;
          f.te_cp_jump = trial.te_cp_jump;
          f.kutta_residual = trial.kutta_residual;
          accepted = true;
        }
      }
      if (!accepted) break;
    }
    f.kutta_iterations = it;
    if (f.kutta_residual >= options.kutta_tolerance) {
      std::ostringstream os;
      os << "pressure Kutta condition not met: max |dCp_TE| = " << f.kutta_residual << " after " << it
         << " Newton iterations (tolerance " << options.kutta_tolerance << ")";
      f.status = Status::Make(StatusCode::kNotConverged, os.str());
    }
  }

  // Forces on the key blade's surface panels: -(p - p0) S n (paper eq. 11, per panel) + friction.
  const double q_ref = 0.5 * options.rho * v_ref * v_ref;
  f.panel_force_pressure.assign(n, Vec3::Zero());
  f.panel_force_friction.assign(n, Vec3::Zero());
  for (int u = 0; u < n; ++u) {
    const Panel& p = mesh_->panels[layout_.unknown_panel[u]];
    if (p.kind != PanelKind::kBlade) continue;
    const Vec3 fp = -q_ref * f.cp[u] * p.area * p.normal;
    const Vec3& q = f.velocity[u];
    const double qn = q.norm();
    const Vec3 ff = qn > 0 ? Vec3(0.5 * options.rho * options.friction_coefficient * qn * p.area * q)
                           : Vec3::Zero();
    f.panel_force_pressure[u] = fp;
    f.panel_force_friction[u] = ff;
    f.force_inviscid += fp;
    f.moment_inviscid += p.centroid.cross(fp);
    f.force_viscous += fp + ff;
    f.moment_viscous += p.centroid.cross(fp + ff);
  }
  return f.status;
}

SteadyPropellerSolver::SteadyPropellerSolver(const PanelMesh& mesh, double diameter)
    : solver_(mesh), diameter_(diameter), blades_(mesh.blades) {}

Status SteadyPropellerSolver::Solve(double J, const SteadyOptions& options, OpenWaterPoint* point) const {
  OpenWaterPoint& p = *point;
  p = OpenWaterPoint{};
  p.J = J;
  if (!(J > 0) || !std::isfinite(J)) {
    p.status = Status::Make(StatusCode::kInvalidInput, "advance ratio J must be positive and finite");
    return p.status;
  }
  const double n_rps = 10.0, omega = 2 * kPi * n_rps, va = J * n_rps * diameter_;
  const Vec3 big_omega(-omega, 0, 0);
  const auto& pts = solver_.matrices().points;
  // Inflow in the blade-fixed frame, V_in = V_A e_x - Omega x x (paper eq. 1, uniform wake).
  std::vector<Vec3> v_in(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) v_in[i] = Vec3(va, 0, 0) - big_omega.cross(pts[i]);
  p.status = solver_.Solve(v_in, n_rps * diameter_, options, &p.flow);
  if (!p.status.ok() && p.status.code != StatusCode::kNotConverged) return p.status;
  const double kt_scale = 1.0 / (options.rho * n_rps * n_rps * std::pow(diameter_, 4));
  const double kq_scale = kt_scale / diameter_;
  p.kt_inviscid = -blades_ * p.flow.force_inviscid.x() * kt_scale;
  p.kq_inviscid = blades_ * p.flow.moment_inviscid.x() * kq_scale;
  p.kt = -blades_ * p.flow.force_viscous.x() * kt_scale;
  p.kq = blades_ * p.flow.moment_viscous.x() * kq_scale;
  p.eta_inviscid = p.kq_inviscid != 0 ? J * p.kt_inviscid / (2 * kPi * p.kq_inviscid) : 0.0;
  p.eta = p.kq != 0 ? J * p.kt / (2 * kPi * p.kq) : 0.0;
  return p.status;
}

}  // namespace hf

#include "solver/bem/steady_solver.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "parametrization/core/timing.hpp"
#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/forces.hpp"
#include "solver/bem/morino_operator.hpp"
#include "solver/bem/pressure_kutta.hpp"
#include "solver/bem/shaft_speed.hpp"
#include "solver/bem/surface_velocity.hpp"

namespace hf {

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
  // A = 2 pi I - D (paper eq. 21) and C = A^-1 W on one Eigen thread (docs/conventions.md 9.7).
  status_ = FactorMorinoOperator(matrices_.dipole, &lu_);
  if (!status_.ok()) return;
  {
    ScopedEigenSingleThread one;
    c_ = lu_.solve(matrices_.wake);
  }
  factor_seconds_ = Seconds(t0);
  if (!c_.allFinite()) status_ = Status::Make(StatusCode::kNumericalError, "A^-1 W not finite");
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

Status SteadyLiftingSolver::ExplicitPotential(const std::vector<Vec3>& v_in, Eigen::VectorXd* sigma,
                                              Eigen::VectorXd* phi0) const {
  const int n = layout_.size();
  if (static_cast<int>(v_in.size()) != n)
    return Status::Make(StatusCode::kInvalidInput, "inflow size differs from the number of unknowns");
  // Kinematic condition on the blade and hub, sigma = dphi/dn = -V_in.n (paper eq. 16).
  sigma->resize(n);
  for (int u = 0; u < n; ++u) {
    if (!v_in[u].allFinite()) return Status::Make(StatusCode::kInvalidInput, "non-finite inflow");
    (*sigma)[u] = -v_in[u].dot(mesh_->panels[layout_.unknown_panel[u]].normal);
  }
  ScopedEigenSingleThread one;
  *phi0 = lu_.solve(-(matrices_.source * *sigma));
  return Status::Ok();
}

PressureKuttaOptions SteadyLiftingSolver::KuttaOptions(const SteadyOptions& options, double v_ref) {
  PressureKuttaOptions ko;
  ko.tolerance = options.kutta_tolerance;
  ko.max_iterations = options.kutta_max_iterations;
  ko.refresh_ratio = 0.0;
  ko.perturbation_floor = 1e-6 * v_ref;
  ko.pivoting = Pivoting::kFull;
  return ko;
}

Status SteadyLiftingSolver::SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c,
                                       const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
                                       SteadyFlow* flow, PressureKutta* kutta) const {
  SteadyFlow& f = *flow;
  const int ns = layout_.strips();
  // Morino Kutta condition (paper eq. 15): (I - K C) dphi = K phi0.
  MorinoKutta morino(Pivoting::kFull);
  Status st = morino.Factor(layout_, c);
  if (!st.ok()) return f.status = st;
  f.delta_phi = morino.Solve(phi0);
  f.phi = phi0 + c * f.delta_phi;
  Evaluate(f.phi, v_in, v_ref, &f, &st);
  if (!st.ok()) return f.status = st;
  f.kutta_iterations = 0;
  if (options.kutta == KuttaCondition::kPressure && ns > 0) {
    // Pressure Kutta condition (pressure_kutta.hpp): a new Jacobian at every iteration, or the
    // caller's iteration with the Jacobian it carries.
    SteadyFlow trial;
    const KuttaFlow te_flow{[&](const Eigen::VectorXd& phi, Eigen::VectorXd* jump) {
                           Status s;
                           Evaluate(phi, v_in, v_ref, &trial, &s);
                           *jump = trial.te_cp_jump;
                           return s;
                         },
                         [&] {
                           std::swap(f.velocity, trial.velocity);
                           std::swap(f.cp, trial.cp);
                         }};
    KuttaIterate x{f.delta_phi, f.phi, f.te_cp_jump, f.kutta_residual};
    if (kutta) {
      kutta->set_wake_response(c);
      st = kutta->Iterate(phi0, te_flow, &x, &f.kutta_iterations);
    } else {
      st = PressureKutta(c, KuttaOptions(options, v_ref)).Iterate(phi0, te_flow, &x, &f.kutta_iterations);
    }
    f.delta_phi = std::move(x.delta_phi);
    f.phi = std::move(x.phi);
    f.te_cp_jump = std::move(x.jump);
    f.kutta_residual = x.residual;
    if (st.code == StatusCode::kNotConverged) f.status = st;
    else if (!st.ok()) return f.status = st;
  }
  return f.status;
}

void SteadyLiftingSolver::IntegrateForces(double v_ref, const SteadyOptions& options, SteadyFlow* flow,
                                          const Eigen::VectorXd* cavity_fraction) const {
  SteadyFlow& f = *flow;
  const BladeForces sums = IntegrateBladeForces(*mesh_, layout_, f.cp, f.velocity, 0.5 * options.rho * v_ref * v_ref,
                                                options.rho, options.friction_coefficient, &f.panel_force_pressure,
                                                &f.panel_force_friction, cavity_fraction);
  f.force_inviscid = sums.force_inviscid;
  f.moment_inviscid = sums.moment_inviscid;
  f.force_viscous = sums.force_viscous;
  f.moment_viscous = sums.moment_viscous;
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
  if (!(v_ref > 0) || !std::isfinite(v_ref))
    return fail(Status::Make(StatusCode::kInvalidInput, "reference speed must be positive"));
  Eigen::VectorXd phi0;
  Status st = ExplicitPotential(v_in, &f.sigma, &phi0);
  if (!st.ok()) return fail(st);
  st = SolveKutta(phi0, c_, v_in, v_ref, options, &f);
  if (!st.ok() && st.code != StatusCode::kNotConverged) return fail(st);
  // Forces on the key blade's surface panels (forces.hpp).
  IntegrateForces(v_ref, options, &f);
  return f.status;
}

SteadyPropellerSolver::SteadyPropellerSolver(const PanelMesh& mesh, double diameter)
    : solver_(mesh), diameter_(diameter), blades_(mesh.blades) {}

std::vector<Vec3> SteadyPropellerSolver::InflowAt(double J, const std::vector<Vec3>& points) const {
  const double n_rps = kSolverRps, omega = 2 * kPi * n_rps, va = J * n_rps * diameter_;
  const Vec3 big_omega(-omega, 0, 0);
  // Inflow in the blade-fixed frame, V_in = V_A e_x - Omega x x (paper eq. 1, uniform wake).
  std::vector<Vec3> v_in(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) v_in[i] = Vec3(va, 0, 0) - big_omega.cross(points[i]);
  return v_in;
}

std::vector<Vec3> SteadyPropellerSolver::Inflow(double J, double* v_ref) const {
  *v_ref = kSolverRps * diameter_;
  return InflowAt(J, solver_.matrices().points);
}

void SteadyPropellerSolver::Coefficients(double rho, OpenWaterPoint* point) const {
  OpenWaterPoint& p = *point;
  const double n_rps = kSolverRps, J = p.J;
  const double kt_scale = 1.0 / (rho * n_rps * n_rps * std::pow(diameter_, 4));
  const double kq_scale = kt_scale / diameter_;
  p.kt_inviscid = -blades_ * p.flow.force_inviscid.x() * kt_scale;
  p.kq_inviscid = blades_ * p.flow.moment_inviscid.x() * kq_scale;
  p.kt = -blades_ * p.flow.force_viscous.x() * kt_scale;
  p.kq = blades_ * p.flow.moment_viscous.x() * kq_scale;
  p.eta_inviscid = p.kq_inviscid != 0 ? J * p.kt_inviscid / (2 * kPi * p.kq_inviscid) : 0.0;
  p.eta = p.kq != 0 ? J * p.kt / (2 * kPi * p.kq) : 0.0;
}

Status SteadyPropellerSolver::Solve(double J, const SteadyOptions& options, OpenWaterPoint* point) const {
  OpenWaterPoint& p = *point;
  p = OpenWaterPoint{};
  p.J = J;
  if (!(J > 0) || !std::isfinite(J)) {
    p.status = Status::Make(StatusCode::kInvalidInput, "advance ratio J must be positive and finite");
    return p.status;
  }
  double v_ref = 0;
  const std::vector<Vec3> v_in = Inflow(J, &v_ref);
  p.status = solver_.Solve(v_in, v_ref, options, &p.flow);
  if (!p.status.ok() && p.status.code != StatusCode::kNotConverged) return p.status;
  Coefficients(options.rho, &p);
  return p.status;
}

}  // namespace hf

#include "solver/bem/steady_cavity.hpp"

#include <cmath>

#include "solver/bem/eigen_threads.hpp"

namespace hf {

SteadyCavityHost::SteadyCavityHost(const SteadyLiftingSolver& solver) : solver_(&solver) {
  const PanelMesh& mesh = solver.mesh();
  const KeyBladeLayout& lay = solver.layout();
  const int n = lay.size(), kk = lay.ring;
  surface_.chord_tangent.assign(n, Vec3::Zero());
  surface_.span_tangent.assign(n, Vec3::Zero());
  surface_.point.resize(n);
  surface_.area.resize(n);
  for (int u = 0; u < n; ++u) {
    const Panel& p = mesh.panels[lay.unknown_panel[u]];
    surface_.point[u] = p.centroid;
    surface_.area[u] = p.area;
  }
  if (kk < 8 || kk % 2 != 0) return;  // no ring grid to cavitate on
  surface_.rings.resize(lay.spanwise);
  for (int j = 0; j < lay.spanwise; ++j) {
    CavityRing& r = surface_.rings[j];
    r.unknown.resize(kk);
    r.edge.assign(kk + 1, 0.0);
    r.centre.resize(kk);
    r.le_edge = kk / 2;
    for (int k = 0; k < kk; ++k) {
      const int u = lay.grid[static_cast<std::size_t>(j) * kk + k];
      const Panel& p = mesh.panels[lay.unknown_panel[u]];
      r.unknown[k] = u;
      surface_.chord_tangent[u] = p.tangent_chord;
      surface_.span_tangent[u] = p.tangent_span;
      // chordwise edges: nodes 0-3 (towards ring node k) and 1-2 (towards k + 1)
      const Vec3 m0 = 0.5 * (mesh.nodes[p.nodes[0]] + mesh.nodes[p.nodes[3]]);
      const Vec3 m1 = 0.5 * (mesh.nodes[p.nodes[1]] + mesh.nodes[p.nodes[2]]);
      const double a = (p.centroid - m0).norm(), b = (m1 - p.centroid).norm();
      r.centre[k] = r.edge[k] + a;
      r.edge[k + 1] = r.edge[k] + a + b;
    }
  }
  BuildWakeCells();
}

void SteadyCavityHost::SetFlow(const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
                               std::vector<Vec3> wake_inflow) {
  v_in_ = v_in;
  v_ref_ = v_ref;
  options_ = options;
  wake_inflow_ = std::move(wake_inflow);
  PressureKuttaOptions ko = SteadyLiftingSolver::KuttaOptions(options, v_ref);
  ko.refresh_ratio = 0.5;
  kutta_ = std::make_unique<PressureKutta>(solver_->wake_response(), ko);
}

Eigen::MatrixXd SteadyCavityHost::SourceResponse(const std::vector<int>& unknowns) const {
  const Eigen::MatrixXd& s = solver_->matrices().source;
  Eigen::MatrixXd cols(s.rows(), static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t j = 0; j < unknowns.size(); ++j) cols.col(static_cast<Eigen::Index>(j)) = s.col(unknowns[j]);
  ScopedEigenSingleThread one;
  return solver_->lu().solve(cols);
}

CavityKuttaSolution SteadyCavityHost::SolveKutta(const Eigen::VectorXd& phi0, const Eigen::MatrixXd& c) const {
  SteadyFlow f;
  CavityKuttaSolution out;
  out.status = solver_->SolveKutta(phi0, c, v_in_, v_ref_, options_, &f, kutta_.get());
  out.phi = std::move(f.phi);
  out.delta_phi = std::move(f.delta_phi);
  out.velocity = std::move(f.velocity);
  out.iterations = f.kutta_iterations;
  out.residual = f.kutta_residual;
  return out;
}

Status SolveSteadyCavity(const SteadyLiftingSolver& solver, SteadyCavityHost* host, CavitySolver* cavity,
                         const std::vector<Vec3>& v_in, double v_ref, const SteadyOptions& options,
                         const CavityOptions& cavity_options, CavitatingSteadyFlow* out,
                         const std::vector<Vec3>* wake_inflow) {
  CavitatingSteadyFlow& r = *out;
  r = CavitatingSteadyFlow{};
  if (wake_inflow && !wake_inflow->empty()) {
    const CavityWake* cells = host->cavity_wake();
    if (static_cast<int>(wake_inflow->size()) != (cells ? cells->size() : 0))
      return Status::Make(StatusCode::kInvalidInput, "wake inflow size differs from the number of wake cells");
  }
  Status st = solver.Solve(v_in, v_ref, options, &r.wetted);
  if (!st.ok() && st.code != StatusCode::kNotConverged) return st;
  const PanelMesh& mesh = solver.mesh();
  const KeyBladeLayout& lay = solver.layout();
  for (int u = 0; u < lay.size(); ++u)
    if (mesh.panels[lay.unknown_panel[u]].kind == PanelKind::kBlade) r.cp_min_wetted = std::min(r.cp_min_wetted, r.wetted.cp[u]);
  Eigen::VectorXd sigma, phi0;
  st = solver.ExplicitPotential(v_in, &sigma, &phi0);
  if (!st.ok()) return st;
  host->SetFlow(v_in, v_ref, options, wake_inflow ? *wake_inflow : std::vector<Vec3>{});
  CavityKuttaSolution start;
  start.phi = r.wetted.phi;
  start.delta_phi = r.wetted.delta_phi;
  start.velocity = r.wetted.velocity;
  const Status cs = cavity->Solve(v_in, v_ref, sigma, phi0, start, r.wetted.cp, cavity_options, &r.cavity);
  if (!cs.ok() && cs.code != StatusCode::kNotConverged) return cs;
  SteadyFlow& f = r.flow;
  f.status = cs;
  f.phi = r.cavity.phi;
  f.sigma = r.cavity.sigma;
  f.delta_phi = r.cavity.delta_phi;
  f.velocity = r.cavity.velocity;
  f.cp = r.cavity.cp;
  f.kutta_iterations = r.cavity.kutta_iterations;
  f.kutta_residual = r.cavity.kutta_residual;
  const int ns = lay.strips();
  f.te_cp_jump.resize(ns);
  for (int m = 0; m < ns; ++m) f.te_cp_jump[m] = f.cp[lay.te_back[m]] - f.cp[lay.te_face[m]];
  solver.IntegrateForces(v_ref, options, &f, &r.cavity.cavity_fraction);
  return cs;
}

CavitatingPropellerSolver::CavitatingPropellerSolver(const SteadyPropellerSolver& propeller)
    : propeller_(&propeller), host_(propeller.lifting()), cavity_(host_) {}

Status CavitatingPropellerSolver::Solve(double J, const SteadyOptions& options, const CavityOptions& cavity_options,
                                        OpenWaterPoint* wetted, OpenWaterPoint* cavitating, CavitatingFlow* cavity) {
  *wetted = OpenWaterPoint{};
  *cavitating = OpenWaterPoint{};
  wetted->J = cavitating->J = J;
  if (!(J > 0) || !std::isfinite(J)) {
    cavitating->status = wetted->status =
        Status::Make(StatusCode::kInvalidInput, "advance ratio J must be positive and finite");
    return cavitating->status;
  }
  if (!propeller_->status().ok()) return cavitating->status = wetted->status = propeller_->status();
  double v_ref = 0;
  const std::vector<Vec3> v_in = propeller_->Inflow(J, &v_ref);
  const CavityWake* cells = host_.cavity_wake();
  const std::vector<Vec3> wake_in = cells ? propeller_->InflowAt(J, cells->point) : std::vector<Vec3>{};
  CavitatingSteadyFlow r;
  const Status st = SolveSteadyCavity(propeller_->lifting(), &host_, &cavity_, v_in, v_ref, options, cavity_options, &r,
                                      cells ? &wake_in : nullptr);
  wetted->flow = std::move(r.wetted);
  wetted->status = wetted->flow.status;
  propeller_->Coefficients(options.rho, wetted);
  *cavity = std::move(r.cavity);
  cavitating->status = st;
  if (!st.ok() && st.code != StatusCode::kNotConverged) return st;
  cavitating->flow = std::move(r.flow);
  propeller_->Coefficients(options.rho, cavitating);
  return st;
}

}  // namespace hf

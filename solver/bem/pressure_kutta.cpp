#include "solver/bem/pressure_kutta.hpp"

#include <algorithm>
#include <sstream>


namespace hf {

Status PressureKutta::Refresh(const KuttaFlow& flow, const KuttaIterate& x) {
  const int ns = static_cast<int>(x.delta_phi.size());
  const double h = 1e-7 * std::max(x.delta_phi.cwiseAbs().maxCoeff(), o_.perturbation_floor);
  jac_.resize(ns, ns);
  Eigen::VectorXd jump;
  for (int k = 0; k < ns; ++k) {
    const Status st = flow.trial(x.phi + h * c_->col(k), &jump);
    if (!st.ok()) return st;
    jac_.col(k) = (jump - x.jump) / h;
  }
  have_jacobian_ = lu_.Compute(jac_);
  if (!have_jacobian_) return Status::Make(StatusCode::kSingular, "pressure-Kutta Jacobian is singular");
  return Status::Ok();
}

Status PressureKutta::Iterate(const Eigen::VectorXd& phi0, const KuttaFlow& flow, KuttaIterate* x, int* iterations) {
  int& it = *iterations;
  it = 0;
  bool refresh = !have_jacobian_, fresh = false;
  Eigen::VectorXd jump;
  while (x->residual >= o_.tolerance && it < o_.max_iterations) {
    ++it;
    if (refresh) {
      const Status st = Refresh(flow, *x);
      if (!st.ok()) return st;
      refresh = false;
      fresh = true;
    }
    const Eigen::VectorXd step = lu_.Solve(x->jump);
    if (!step.allFinite()) return Status::Make(StatusCode::kNumericalError, "non-finite pressure-Kutta step");
    bool accepted = false;
    double lambda = 1.0;
    for (int trial = 0; trial < kStepTrials && !accepted; ++trial, lambda *= 0.5) {
      Eigen::VectorXd delta_phi = x->delta_phi - lambda * step;
      Eigen::VectorXd phi = phi0 + *c_ * delta_phi;
      const Status st = flow.trial(phi, &jump);
      const double residual = st.ok() ? jump.cwiseAbs().maxCoeff() : 0.0;
      if (st.ok() && residual < x->residual) {
        accepted = true;
        refresh = o_.refresh_ratio <= 0 || residual > o_.refresh_ratio * x->residual;
        fresh = false;
        x->delta_phi = std::move(delta_phi);
        x->phi = std::move(phi);
        std::swap(x->jump, jump);
        x->residual = residual;
        flow.accept();
      }
    }
    if (!accepted) {
      if (fresh) break;  // even a fresh Jacobian gives no descent
      refresh = true;
    }
  }
  if (x->residual >= o_.tolerance) {
    std::ostringstream os;
    os << "pressure Kutta condition not met: max |dCp_TE| = " << x->residual << " after " << it
       << " Newton iterations (tolerance " << o_.tolerance << ")";
    return Status::Make(StatusCode::kNotConverged, os.str());
  }
  return Status::Ok();
}

}  // namespace hf

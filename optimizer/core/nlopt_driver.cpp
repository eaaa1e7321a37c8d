#include "optimizer/core/nlopt_driver.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <exception>
#include <sstream>
#include <vector>

#include "optimizer/core/evaluation_session.hpp"
#include "parametrization/core/error.hpp"

namespace hf {

namespace {

nlopt::algorithm ToNlopt(NloptDriver::Algorithm a) {
  switch (a) {
    case NloptDriver::Algorithm::kSlsqp: return nlopt::LD_SLSQP;
    case NloptDriver::Algorithm::kMma: return nlopt::LD_MMA;
    case NloptDriver::Algorithm::kCcsaq: return nlopt::LD_CCSAQ;
    case NloptDriver::Algorithm::kCobyla: return nlopt::LN_COBYLA;
    case NloptDriver::Algorithm::kBobyqa: return nlopt::LN_BOBYQA;
  }
  return nlopt::LD_SLSQP;
}

/// What the C callbacks receive as `void* data`.
struct CallbackData {
  EvaluationSession* session;
  nlopt::opt* opt;
};

/// Asks NLopt to stop; never throws (nlopt::opt::force_stop may, in principle, through mythrow).
void ForceStop(nlopt::opt* opt) noexcept {
  try {
    opt->force_stop();
  } catch (...) {
  }
}

double Objective(unsigned n, const double* z, double* grad, void* data) noexcept {
  auto* d = static_cast<CallbackData*>(data);
  const Evaluation* e = d->session->Evaluate(z, grad != nullptr);
  if (d->session->stop_requested()) {
    ForceStop(d->opt);
    if (grad) std::fill(grad, grad + n, 0.0);
    return HUGE_VAL;  // NLopt stops after this call; an infinite value is never taken as its best point
  }
  if (e == nullptr) {  // rejected point
    if (grad) std::copy(d->session->LastGradient().data(), d->session->LastGradient().data() + n, grad);
    return d->session->RejectedObjective();
  }
  if (grad) std::copy(e->grad_f.data(), e->grad_f.data() + n, grad);
  return e->f;
}

/// NLopt's Jacobian layout: grad[i * n + k] = d c_i / d z_k.
void CopyJacobian(const Eigen::MatrixXd& J, unsigned n, double* grad) {
  for (Eigen::Index i = 0; i < J.rows(); ++i) {
    for (unsigned k = 0; k < n; ++k) grad[i * n + k] = J(i, k);
  }
}

void Inequalities(unsigned m, double* result, unsigned n, const double* z, double* grad, void* data) noexcept {
  auto* d = static_cast<CallbackData*>(data);
  const Evaluation* e = d->session->Evaluate(z, grad != nullptr);
  if (d->session->stop_requested()) {
    ForceStop(d->opt);
    std::fill(result, result + m, HUGE_VAL);
    if (grad) std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
    return;
  }
  if (e == nullptr) {
    d->session->RejectedInequalities(result);
    if (grad) CopyJacobian(d->session->LastInequalityJacobian(), n, grad);
    return;
  }
  std::copy(e->g.data(), e->g.data() + m, result);
  if (grad) CopyJacobian(e->jac_g, n, grad);
}

void Equalities(unsigned p, double* result, unsigned n, const double* z, double* grad, void* data) noexcept {
  auto* d = static_cast<CallbackData*>(data);
  const Evaluation* e = d->session->Evaluate(z, grad != nullptr);
  if (d->session->stop_requested()) {
    ForceStop(d->opt);
    std::fill(result, result + p, HUGE_VAL);
    if (grad) std::fill(grad, grad + static_cast<size_t>(p) * n, 0.0);
    return;
  }
  if (e == nullptr) {
    d->session->RejectedEqualities(result);
    if (grad) CopyJacobian(d->session->LastEqualityJacobian(), n, grad);
    return;
  }
  std::copy(e->h.data(), e->h.data() + p, result);
  if (grad) CopyJacobian(e->jac_h, n, grad);
}

std::vector<double> ToStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

std::string NloptDriver::name() const {
  switch (algorithm_) {
    case Algorithm::kSlsqp: return "nlopt:LD_SLSQP";
    case Algorithm::kMma: return "nlopt:LD_MMA";
    case Algorithm::kCcsaq: return "nlopt:LD_CCSAQ";
    case Algorithm::kCobyla: return "nlopt:LN_COBYLA";
    case Algorithm::kBobyqa: return "nlopt:LN_BOBYQA";
  }
  return "nlopt:?";
}

bool NloptDriver::uses_gradients() const {
  return algorithm_ == Algorithm::kSlsqp || algorithm_ == Algorithm::kMma || algorithm_ == Algorithm::kCcsaq;
}

void NloptDriver::CheckSupported(const ProblemDefinition& d) const {
  if ((algorithm_ == Algorithm::kMma || algorithm_ == Algorithm::kCcsaq) && d.p() > 0) {
    HF_INPUT_CHECK(false, "optimizer.driver",
                   name() << " handles inequality constraints only, and the problem has " << d.p()
                          << " equality constraint(s) (first: '" << d.equality_names[0]
                          << "'); use nlopt:LD_SLSQP, nlopt:LN_COBYLA or ipopt, or write the equality as an"
                             " inequality");
  }
  if (algorithm_ == Algorithm::kBobyqa && d.m() + d.p() > 0) {
    HF_INPUT_CHECK(false, "optimizer.driver",
                   name() << " handles bound constraints only, and the problem has " << d.m()
                          << " inequality and " << d.p()
                          << " equality constraint(s); use nlopt:LN_COBYLA (derivative-free) or a gradient driver");
  }
}

DriverOutcome NloptDriver::Run(EvaluationSession& session, const DriverOptions& options) {
  const unsigned n = static_cast<unsigned>(session.num_free());
  const int m = session.num_inequalities(), p = session.num_equalities();
  nlopt::opt opt(ToNlopt(algorithm_), n);
  CallbackData data{&session, &opt};
  opt.set_lower_bounds(ToStd(session.lower()));  // +-inf stays +-inf (HUGE_VAL)
  opt.set_upper_bounds(ToStd(session.upper()));
  opt.set_min_objective(Objective, &data);
  double tol = options.nlopt_constraint_tol;
  if (tol == 0.0) {  // automatic (DriverOptions::nlopt_constraint_tol)
    const bool ccsa = algorithm_ == Algorithm::kMma || algorithm_ == Algorithm::kCcsaq;
    tol = ccsa ? 1e-6 : 1e-8;
  }
  if (m > 0) opt.add_inequality_mconstraint(Inequalities, &data, std::vector<double>(m, tol));
  if (p > 0) opt.add_equality_mconstraint(Equalities, &data, std::vector<double>(p, tol));
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_ftol_abs(options.ftol_abs);
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_xtol_abs(options.xtol_rel);  // z is O(1): the same figure as an absolute step
  opt.set_maxeval(options.max_evaluations);

  std::vector<double> z = ToStd(session.start());
  // Derivative-free algorithms: an explicit first step in z. NLopt's default shrinks it to 0.75 x
  // the distance to a bound when the start lies near one (1e-8 from a bound gives a 1e-8 step).
  if (!uses_gradients()) opt.set_initial_step(std::vector<double>(n, options.initial_step));
  double f = HUGE_VAL;
  std::string thrown;
  try {
    opt.optimize(z, f);  // throws for the failure codes (roundoff_limited, forced_stop, ...)
  } catch (const std::exception& ex) {
    thrown = ex.what();
  } catch (...) {
    thrown = "exception of unknown type";
  }
  DriverOutcome out;
  const int code = static_cast<int>(opt.last_optimize_result());
  const char* errmsg = opt.get_errmsg();
  std::string detail = errmsg ? errmsg : "";
  if (detail.empty() && !thrown.empty() && code != NLOPT_FORCED_STOP) detail = thrown;
  out.status = NloptResultToStatus(code, detail);
  out.code = NloptResultName(code);
  out.z = Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size()));
  return out;
}

std::string NloptResultName(int code) {
  switch (code) {
    case NLOPT_FAILURE: return "NLOPT_FAILURE";
    case NLOPT_INVALID_ARGS: return "NLOPT_INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP: return "NLOPT_FORCED_STOP";
    case NLOPT_SUCCESS: return "NLOPT_SUCCESS";
    case NLOPT_STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED: return "NLOPT_FTOL_REACHED";
    case NLOPT_XTOL_REACHED: return "NLOPT_XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
    default: return "NLOPT_UNKNOWN_" + std::to_string(code);
  }
}

Status NloptResultToStatus(int code, const std::string& errmsg) {
  StatusCode c = StatusCode::kFailure;
  std::string what;
  switch (code) {
    case NLOPT_SUCCESS: c = StatusCode::kOk; what = "NLopt: success"; break;
    case NLOPT_STOPVAL_REACHED: c = StatusCode::kOk; what = "NLopt: objective reached the stop value"; break;
    case NLOPT_FTOL_REACHED:
      c = StatusCode::kOk;
      what = "NLopt: converged, the change of f fell below ftol_rel / ftol_abs";
      break;
    case NLOPT_XTOL_REACHED: c = StatusCode::kOk; what = "NLopt: converged, the step in x fell below xtol"; break;
    case NLOPT_MAXEVAL_REACHED:
      c = StatusCode::kNotConverged;
      what = "NLopt: maximum number of evaluations reached before the tolerances";
      break;
    case NLOPT_MAXTIME_REACHED:
      c = StatusCode::kNotConverged;
      what = "NLopt: maximum time reached before the tolerances";
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      c = StatusCode::kNumericalError;
      what = "NLopt: roundoff-limited, progress stopped by rounding errors (the point may still be optimal: see"
             " feasible and max_violation)";
      break;
    case NLOPT_INVALID_ARGS: c = StatusCode::kInvalidInput; what = "NLopt: invalid arguments"; break;
    case NLOPT_OUT_OF_MEMORY: c = StatusCode::kFailure; what = "NLopt: out of memory"; break;
    case NLOPT_FORCED_STOP: c = StatusCode::kFailure; what = "NLopt: forced stop"; break;
    case NLOPT_FAILURE: c = StatusCode::kFailure; what = "NLopt: generic failure"; break;
    default: c = StatusCode::kFailure; what = "NLopt: unknown result code " + std::to_string(code); break;
  }
  if (!errmsg.empty()) what += " (" + errmsg + ")";
  return Status::Make(c, what);
}

}  // namespace hf

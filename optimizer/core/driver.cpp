#include "optimizer/core/driver.hpp"

#include <cmath>
#include <exception>
#include <sstream>

#include "optimizer/core/evaluation_session.hpp"
#include "optimizer/core/reduced_problem.hpp"
#include "parametrization/core/error.hpp"

namespace hf {

bool DriverOptions::Validate(std::string* why) const {
  std::ostringstream os;
  auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!nonneg(ftol_rel)) {
    os << "DriverOptions::ftol_rel = " << ftol_rel << ". Violated: ftol_rel >= 0";
  } else if (!nonneg(ftol_abs)) {
    os << "DriverOptions::ftol_abs = " << ftol_abs << ". Violated: ftol_abs >= 0";
  } else if (!nonneg(xtol_rel)) {
    os << "DriverOptions::xtol_rel = " << xtol_rel << ". Violated: xtol_rel >= 0";
  } else if (!(initial_step > 0.0 && initial_step <= 0.5)) {
    os << "DriverOptions::initial_step = " << initial_step << ". Violated: 0 < initial_step <= 0.5";
  } else if (max_evaluations <= 0) {
    os << "DriverOptions::max_evaluations = " << max_evaluations << ". Violated: max_evaluations > 0";
  } else if (max_iterations <= 0) {
    os << "DriverOptions::max_iterations = " << max_iterations << ". Violated: max_iterations > 0";
  } else if (!positive(ipopt_tol)) {
    os << "DriverOptions::ipopt_tol = " << ipopt_tol << ". Violated: ipopt_tol > 0";
  } else if (!positive(constraint_tolerance)) {
    os << "DriverOptions::constraint_tolerance = " << constraint_tolerance << ". Violated: constraint_tolerance > 0";
  } else if (!nonneg(nlopt_constraint_tol)) {
    os << "DriverOptions::nlopt_constraint_tol = " << nlopt_constraint_tol << ". Violated: nlopt_constraint_tol >= 0";
  } else if (!positive(ipopt_constr_viol_tol)) {
    os << "DriverOptions::ipopt_constr_viol_tol = " << ipopt_constr_viol_tol << ". Violated: ipopt_constr_viol_tol > 0";
  } else if (max_consecutive_failures < 1) {
    os << "DriverOptions::max_consecutive_failures = " << max_consecutive_failures
       << ". Violated: max_consecutive_failures >= 1";
  } else {
    return true;
  }
  if (why) *why = os.str();
  return false;
}

std::string DriverResult::BriefReport() const {
  std::ostringstream os;
  os.precision(10);
  os << driver << ": " << StatusName(status.code) << ", f = " << f << ", max violation = " << max_violation
     << (feasible ? " (feasible)" : " (infeasible)") << ", " << evaluations << " evaluations (" << gradient_evaluations
     << " with gradients, " << failed_evaluations << " failed)";
  if (iterations >= 0) os << ", " << iterations << " iterations";
  os << ". " << status.message;
  return os.str();
}

namespace {

/// Bound excess of x in original units and the name of the worst variable.
Violation BoundViolation(const Eigen::VectorXd& x, const ProblemDefinition& d) {
  Violation v;
  for (int i = 0; i < d.n(); ++i) {
    const double excess = std::max(d.variables[i].lower - x[i], x[i] - d.variables[i].upper);
    if (excess > v.max) {
      v.max = excess;
      v.worst = "bounds of " + d.variables[i].name;
    }
  }
  return v;
}

}  // namespace

DriverResult Driver::Minimize(Problem& problem, const DriverOptions& options) {
  std::string why;
  HF_INPUT_CHECK(options.Validate(&why), "optimizer", why);
  ReducedProblem reduced(problem);  // validates the problem (hf::InputError)
  const ProblemDefinition& def = reduced.original();
  CheckSupported(def);

  DriverResult result;
  result.driver = name();
  result.warnings = reduced.start_warnings();
  EvaluationSession session(reduced, options);
  using Entry = EvaluationSession::Entry;

  // 3. The start point: a failed (or throwing) start leaves nothing to optimise from.
  Status status;
  Eigen::VectorXd z_final = session.start();
  bool run_driver = reduced.num_free() > 0;
  if (session.Evaluate(session.start().data(), uses_gradients() && run_driver) == nullptr) {
    const Status s = session.stop_requested() ? session.stop_status() : session.history().back().status;
    status = Status::Make(s.code, "the evaluation at the start point failed: " + s.message);
    result.driver_code = "not_run";
    result.driver_message = "the driver was not run";
    run_driver = false;
  } else if (!run_driver) {
    result.driver_code = "not_run";
    result.driver_message = "all variables are fixed: the start point was evaluated, no optimisation was run";
    status = Status::Make(StatusCode::kOk, result.driver_message);
  }

  // 4-5. The algorithm, with a last safety net (the wrappers catch inside their callbacks).
  if (run_driver) {
    DriverOutcome outcome;
    try {
      outcome = Run(session, options);
    } catch (const std::exception& ex) {
      outcome.status = Status::Make(StatusCode::kFailure, std::string("driver error: ") + ex.what());
      outcome.code = "exception";
    } catch (...) {
      outcome.status = Status::Make(StatusCode::kFailure, "driver error: exception of unknown type");
      outcome.code = "exception";
    }
    result.driver_code = outcome.code;
    result.driver_message = outcome.status.message;
    result.iterations = outcome.iterations;
    // A stop asked by hydroflex (exception, repeated failures, evaluation limit) explains the run
    // better than the library's "forced stop" / "user requested stop".
    status = session.stop_requested() ? session.stop_status() : outcome.status;
    if (outcome.z.size() == reduced.num_free() && outcome.z.allFinite()) {
      z_final = outcome.z;
    } else {
      z_final.resize(0);
    }
  }

  // 6. Values at the returned point: from the run's history, else one more evaluation.
  const Entry* entry = z_final.size() ? session.Find(z_final) : nullptr;
  // No further evaluation after a stop (it may throw again): the best evaluated point is taken.
  if (entry == nullptr && z_final.size() && !session.stop_requested()) {
    if (session.Evaluate(z_final.data(), false) != nullptr) entry = session.Find(z_final);
  }
  if (entry == nullptr || !entry->status.ok()) {
    const int k = session.best_feasible() >= 0 ? session.best_feasible() : session.least_infeasible();
    if (k >= 0) {
      if (run_driver) {
        result.warnings.push_back(std::string("the driver's final point ") +
                                  (entry ? "failed to evaluate" : "was not evaluated") +
                                  "; reporting the best point evaluated instead");
      }
      entry = &session.history()[k];
    } else {
      entry = nullptr;  // no successful evaluation at all
    }
  }

  if (entry != nullptr) {
    result.x = reduced.ToOriginal(entry->z);
    result.f = entry->f;
    result.g = entry->g;
    result.h = entry->h;
    Evaluation values;
    values.g = entry->g;
    values.h = entry->h;
    Violation v = ConstraintViolation(values, def);
    const Violation vb = BoundViolation(result.x, def);
    if (vb.max > v.max) v = vb;
    result.max_violation = v.max;
    result.worst_constraint = v.worst;
    result.feasible = v.max <= options.constraint_tolerance;
  } else {
    result.x = reduced.ToOriginal(session.start());
    result.feasible = false;
  }
  if (session.best_feasible() >= 0) {
    const Entry& b = session.history()[session.best_feasible()];
    result.has_best_feasible = true;
    result.best_feasible_x = reduced.ToOriginal(b.z);
    result.best_feasible_f = b.f;
  }

  // The verdict: ok only if the driver converged and the point is feasible.
  std::ostringstream feas;
  feas.precision(6);
  if (entry == nullptr) {
    feas << "no successful evaluation";
  } else if (result.feasible) {
    feas << "final point feasible (max violation " << result.max_violation << " <= " << options.constraint_tolerance
         << ")";
  } else {
    feas << "final point infeasible: '" << result.worst_constraint << "' violated by " << result.max_violation << " > "
         << options.constraint_tolerance;
    if (!result.has_best_feasible) {
      feas << "; no feasible point was found during the run";
    } else {
      feas.precision(10);
      feas << "; the best feasible point evaluated has f = " << result.best_feasible_f;
    }
  }
  if (status.ok() && !result.feasible) {
    const std::string lead =
        run_driver ? "the driver reported success (" + result.driver_message + ") but the " : std::string("the ");
    status = Status::Make(StatusCode::kFailure, lead + feas.str());
  } else if (status.ok()) {
    status.message = (status.message.empty() ? std::string() : status.message + "; ") + feas.str();
  } else {
    status.message += "; " + feas.str();
  }
  if (session.failures() > 0) {
    std::ostringstream w;
    w << session.failures() << " evaluation(s) failed and were rejected; a driver (COBYLA in particular) may stop "
      << "at the edge of a failing region and report convergence there";
    result.warnings.push_back(w.str());
  }
  result.status = status;
  result.evaluations = session.cache().evaluations();
  result.gradient_evaluations = session.cache().gradient_evaluations();
  result.failed_evaluations = session.failures();
  return result;
}

}  // namespace hf

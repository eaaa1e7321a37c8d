#include "optimizer/core/evaluation_session.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

namespace hf {

std::string FormatVector(const Eigen::VectorXd& v) {
  std::ostringstream os;
  os.precision(10);
  os << "[";
  for (Eigen::Index i = 0; i < v.size() && i < 8; ++i) os << (i ? ", " : "") << v[i];
  if (v.size() > 8) os << ", ...";
  os << "]";
  return os.str();
}

namespace {
/// The reduced problem's definition (the original was validated by ReducedProblem).
ProblemDefinition ReducedDefinition(const ReducedProblem& r) {
  ProblemDefinition d;
  d.variables = r.Variables();
  d.inequality_names = r.original().inequality_names;
  d.equality_names = r.original().equality_names;
  return d;
}
}  // namespace

EvaluationSession::EvaluationSession(ReducedProblem& reduced, const DriverOptions& options)
    : reduced_(reduced), options_(options), cache_(reduced, ReducedDefinition(reduced)) {
  const std::vector<DesignVariable>& vars = cache_.definition().variables;
  const int n = num_free(), m = num_inequalities(), p = num_equalities();
  lower_.resize(n);
  upper_.resize(n);
  z0_.resize(n);
  for (int k = 0; k < n; ++k) {
    lower_[k] = vars[k].lower;
    upper_[k] = vars[k].upper;
    z0_[k] = vars[k].start;
  }
  z_scratch_.resize(n);
  g_worst_.setZero(m);
  h_worst_.setZero(p);
  last_grad_f_.setZero(n);
  last_jac_g_.setZero(m, n);
  last_jac_h_.setZero(p, n);
}

void EvaluationSession::RequestStop(Status why) noexcept {
  if (stop_requested_) return;
  stop_requested_ = true;
  stop_status_ = std::move(why);
}

const Evaluation* EvaluationSession::Evaluate(const double* z, bool with_gradients) noexcept {
  if (options_.interrupt && options_.interrupt->load())
    RequestStop(Status::Make(StatusCode::kInterrupted, "interrupted on request (Ctrl-C): every evaluation so far is kept"));
  if (stop_requested_) return nullptr;
  try {
    for (int k = 0; k < num_free(); ++k) z_scratch_[k] = z[k];
    const int calls_before = cache_.calls();
    Status s;
    const Evaluation& e = cache_.Get(z_scratch_, with_gradients, &s);
    const bool new_call = cache_.calls() != calls_before;
    if (!s.ok()) {
      if (new_call) {
        ++failures_;
        ++consecutive_failures_;
        Entry entry;
        entry.z = z_scratch_;
        entry.status = s;
        history_.push_back(std::move(entry));
        if (consecutive_failures_ >= options_.max_consecutive_failures) {
          std::ostringstream os;
          os << consecutive_failures_ << " consecutive failed evaluations (max_consecutive_failures = "
             << options_.max_consecutive_failures << "); last at x = " << FormatVector(reduced_.ToOriginal(z_scratch_))
             << ": " << s.message;
          RequestStop(Status::Make(s.code, os.str()));
        }
      }
      return nullptr;
    }
    if (new_call) {
      consecutive_failures_ = 0;
      const Violation v = ConstraintViolation(e, cache_.definition());
      Entry entry{z_scratch_, s, e.f, e.g, e.h, v.max};
      history_.push_back(std::move(entry));
      const int idx = static_cast<int>(history_.size()) - 1;
      if (v.max <= options_.constraint_tolerance &&
          (best_feasible_ < 0 || e.f < history_[best_feasible_].f)) {
        best_feasible_ = idx;
      }
      if (least_infeasible_ < 0 || v.max < history_[least_infeasible_].violation) least_infeasible_ = idx;
      if (!have_success_) {
        f_worst_ = e.f;
        g_worst_ = e.g;
        h_worst_ = e.h.cwiseAbs();
        have_success_ = true;
      } else {
        f_worst_ = std::max(f_worst_, e.f);
        g_worst_ = g_worst_.cwiseMax(e.g);
        h_worst_ = h_worst_.cwiseMax(e.h.cwiseAbs());
      }
      if (e.has_gradients) {
        last_grad_f_ = e.grad_f;
        last_jac_g_ = e.jac_g;
        last_jac_h_ = e.jac_h;
      }
    }
    return &e;
  } catch (const std::exception& ex) {
    std::ostringstream os;
    os << "exception during the evaluation at x = " << FormatVector(reduced_.ToOriginal(z_scratch_)) << ": "
       << ex.what();
    RequestStop(Status::Make(StatusCode::kFailure, os.str()));
  } catch (...) {
    std::ostringstream os;
    os << "exception of unknown type during the evaluation at x = "
       << FormatVector(reduced_.ToOriginal(z_scratch_));
    RequestStop(Status::Make(StatusCode::kFailure, os.str()));
  }
  return nullptr;
}

double EvaluationSession::RejectedObjective() const {
  if (!have_success_) return 1e30;  // not reached: the start point is evaluated first
  return f_worst_ + std::max(1.0, std::abs(f_worst_));
}

void EvaluationSession::RejectedInequalities(double* g) const {
  for (int i = 0; i < num_inequalities(); ++i) g[i] = std::max(g_worst_[i], 0.0) + 1.0;
}

void EvaluationSession::RejectedEqualities(double* h) const {
  for (int j = 0; j < num_equalities(); ++j) h[j] = h_worst_[j] + 1.0;
}

const EvaluationSession::Entry* EvaluationSession::Find(const Eigen::VectorXd& z) const {
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    if (it->z.size() == z.size() && it->z == z) return &*it;
  }
  return nullptr;
}

}  // namespace hf

#include "optimizer/core/problem.hpp"

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

std::string IndexedName(const char* base, int i) {
  std::ostringstream os;
  os << base << "[" << i << "]";
  return os.str();
}

void CheckUniqueNames(const std::vector<std::string>& names, const std::string& key_prefix, const char* what) {
  std::set<std::string> seen;
  for (const std::string& s : names) {
    HF_INPUT_CHECK(seen.insert(s).second, key_prefix + s, "duplicate " << what << " name '" << s << "'");
  }
}

/// First non-finite entry of v, or -1.
int FirstNonFinite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

ProblemDefinition ValidateProblem(const Problem& problem) {
  ProblemDefinition d;
  d.variables = problem.Variables();
  d.inequality_names = problem.InequalityNames();
  d.equality_names = problem.EqualityNames();
  HF_INPUT_CHECK(!d.variables.empty(), "design_variables", "the problem has no design variables");
  for (int i = 0; i < d.n(); ++i) {
    DesignVariable& v = d.variables[i];
    if (v.name.empty()) v.name = IndexedName("x", i);
    const std::string key = "design_variables." + v.name;
    HF_INPUT_CHECK(!std::isnan(v.lower) && !std::isnan(v.upper), key,
                   "variable '" << v.name << "' (index " << i << ") has a NaN bound: lower = " << v.lower
                                << ", upper = " << v.upper);
    HF_INPUT_CHECK(v.lower <= v.upper, key,
                   "variable '" << v.name << "' (index " << i << "): lower bound " << v.lower
                                << " is above upper bound " << v.upper);
    HF_INPUT_CHECK(v.lower < std::numeric_limits<double>::infinity() &&
                       v.upper > -std::numeric_limits<double>::infinity(),
                   key,
                   "variable '" << v.name << "' (index " << i << "): bounds [" << v.lower << ", " << v.upper
                                << "] leave no finite value");
    HF_INPUT_CHECK(std::isfinite(v.start), key,
                   "variable '" << v.name << "' (index " << i << ") has a non-finite start value " << v.start);
    HF_INPUT_CHECK(std::isfinite(v.scale) && v.scale >= 0.0, key,
                   "variable '" << v.name << "' (index " << i << "): scale = " << v.scale
                                << ". Violated: scale >= 0 (0 = automatic)");
  }
  for (int i = 0; i < d.m(); ++i) {
    if (d.inequality_names[i].empty()) d.inequality_names[i] = IndexedName("g", i);
  }
  for (int j = 0; j < d.p(); ++j) {
    if (d.equality_names[j].empty()) d.equality_names[j] = IndexedName("h", j);
  }
  std::vector<std::string> var_names;
  for (const DesignVariable& v : d.variables) var_names.push_back(v.name);
  CheckUniqueNames(var_names, "design_variables.", "design variable");
  std::vector<std::string> con_names = d.inequality_names;
  con_names.insert(con_names.end(), d.equality_names.begin(), d.equality_names.end());
  CheckUniqueNames(con_names, "constraints.", "constraint");
  return d;
}

void PrepareEvaluation(int n, int m, int p, bool with_gradients, Evaluation* e) {
  e->f = 0.0;
  e->g.setZero(m);
  e->h.setZero(p);
  if (with_gradients) {
    e->grad_f.setZero(n);
    e->jac_g.setZero(m, n);
    e->jac_h.setZero(p, n);
  } else {
    e->grad_f.resize(0);
    e->jac_g.resize(0, 0);
    e->jac_h.resize(0, 0);
  }
  e->has_gradients = with_gradients;
}

EvaluationCache::EvaluationCache(Problem& problem) : problem_(problem), definition_(ValidateProblem(problem)) {}

EvaluationCache::EvaluationCache(Problem& problem, ProblemDefinition definition)
    : problem_(problem), definition_(std::move(definition)) {}

const Evaluation& EvaluationCache::Get(const Eigen::VectorXd& x, bool with_gradients, Status* status) {
  const int n = definition_.n(), m = definition_.m(), p = definition_.p();
  HF_VERIFY(x.size() == n, "EvaluationCache: x has " << x.size() << " entries, the problem " << n);
  const bool same_x = valid_ && x_.size() == x.size() &&
                      std::memcmp(x_.data(), x.data(), sizeof(double) * static_cast<size_t>(n)) == 0;
  if (same_x && (eval_.has_gradients || !with_gradients || !status_.ok())) {
    // A failed point is not retried with gradients: the values failed already.
    ++hits_;
    if (status) *status = status_;
    return eval_;
  }
  if (!same_x) ++evaluations_;
  if (with_gradients) ++gradient_evaluations_;
  ++calls_;
  valid_ = false;
  PrepareEvaluation(n, m, p, with_gradients, &eval_);
  x_ = x;
  Status s = problem_.Evaluate(x, with_gradients, &eval_);  // may throw: the cache stays invalid
  HF_VERIFY(eval_.g.size() == m && eval_.h.size() == p,
            "Problem::Evaluate changed the constraint sizes: g " << eval_.g.size() << " (expected " << m << "), h "
                                                                 << eval_.h.size() << " (expected " << p << ")");
  if (with_gradients) {
    HF_VERIFY(eval_.grad_f.size() == n && eval_.jac_g.rows() == m && eval_.jac_g.cols() == n &&
                  eval_.jac_h.rows() == p && eval_.jac_h.cols() == n,
              "Problem::Evaluate changed the derivative sizes");
  }
  if (s.ok()) {
    std::string bad;
    int k = -1;
    if (!std::isfinite(eval_.f)) {
      bad = "objective";
    } else if ((k = FirstNonFinite(eval_.g)) >= 0) {
      bad = "inequality constraint '" + definition_.inequality_names[k] + "'";
    } else if ((k = FirstNonFinite(eval_.h)) >= 0) {
      bad = "equality constraint '" + definition_.equality_names[k] + "'";
    } else if (with_gradients) {
      if (!eval_.grad_f.allFinite()) {
        bad = "objective gradient";
      } else if (!eval_.jac_g.allFinite()) {
        bad = "inequality constraint Jacobian";
      } else if (!eval_.jac_h.allFinite()) {
        bad = "equality constraint Jacobian";
      }
    }
    if (!bad.empty()) s = Status::Make(StatusCode::kNumericalError, "non-finite " + bad + " value");
  }
  if (!s.ok()) ++failures_;
  status_ = s;
  valid_ = true;
  if (observer_) observer_(x_, eval_, status_);
  if (status) *status = status_;
  return eval_;
}

Violation ConstraintViolation(const Evaluation& e, const ProblemDefinition& definition) {
  Violation v;
  for (Eigen::Index i = 0; i < e.g.size(); ++i) {
    if (e.g[i] > v.max) {
      v.max = e.g[i];
      v.worst = definition.inequality_names[i];
    }
  }
  for (Eigen::Index j = 0; j < e.h.size(); ++j) {
    if (std::abs(e.h[j]) > v.max) {
      v.max = std::abs(e.h[j]);
      v.worst = definition.equality_names[j];
    }
  }
  return v;
}

}  // namespace hf

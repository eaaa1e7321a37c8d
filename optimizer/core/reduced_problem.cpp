#include "optimizer/core/reduced_problem.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {
bool BothFinite(const DesignVariable& v) { return std::isfinite(v.lower) && std::isfinite(v.upper); }
}  // namespace

ReducedProblem::ReducedProblem(Problem& original)
    : original_problem_(original), definition_(ValidateProblem(original)) {
  const int n = definition_.n();
  x0_.resize(n);
  for (int i = 0; i < n; ++i) {
    const DesignVariable& v = definition_.variables[i];
    double x0 = std::clamp(v.start, v.lower, v.upper);
    if (v.fixed()) x0 = v.lower;
    if (x0 != v.start) {
      std::ostringstream os;
      os << "variable '" << v.name << "': start " << v.start
         << (v.fixed() ? " set to its fixed value " : " moved onto its bound ") << x0;
      start_warnings_.push_back(os.str());
    }
    x0_[i] = x0;
    if (!v.fixed()) free_.push_back(i);
  }
  const int nf = num_free();
  offset_.resize(nf);
  dx_dz_.resize(nf);
  for (int k = 0; k < nf; ++k) {
    const DesignVariable& v = definition_.variables[free_[k]];
    if (BothFinite(v)) {
      offset_[k] = v.lower;
      dx_dz_[k] = v.upper - v.lower;
    } else {
      offset_[k] = 0.0;
      dx_dz_[k] = v.scale > 0.0 ? v.scale : std::max(1.0, std::abs(x0_[free_[k]]));
    }
  }
}

std::vector<DesignVariable> ReducedProblem::Variables() const {
  std::vector<DesignVariable> out;
  const Eigen::VectorXd z0 = ToReduced(x0_);
  for (int k = 0; k < num_free(); ++k) {
    const DesignVariable& v = definition_.variables[free_[k]];
    DesignVariable r;
    r.name = v.name;
    if (BothFinite(v)) {
      r.lower = 0.0;
      r.upper = 1.0;
    } else {
      r.lower = v.lower / dx_dz_[k];  // +-inf stays infinite
      r.upper = v.upper / dx_dz_[k];
    }
    r.start = std::clamp(z0[k], r.lower, r.upper);
    r.scale = 1.0;
    out.push_back(r);
  }
  return out;
}

Eigen::VectorXd ReducedProblem::ToOriginal(const Eigen::VectorXd& z) const {
  HF_VERIFY(z.size() == num_free(), "ReducedProblem: z has " << z.size() << " entries, expected " << num_free());
  Eigen::VectorXd x = x0_;
  for (int k = 0; k < num_free(); ++k) {
    const DesignVariable& v = definition_.variables[free_[k]];
    // (1 - z) l + z u is exact at both ends (z = 0 -> l, z = 1 -> u), unlike l + z (u - l).
    double xi = BothFinite(v) ? (1.0 - z[k]) * v.lower + z[k] * v.upper : z[k] * dx_dz_[k];
    x[free_[k]] = std::clamp(xi, v.lower, v.upper);
  }
  return x;
}

Eigen::VectorXd ReducedProblem::ToReduced(const Eigen::VectorXd& x) const {
  HF_VERIFY(x.size() == definition_.n(),
            "ReducedProblem: x has " << x.size() << " entries, expected " << definition_.n());
  Eigen::VectorXd z(num_free());
  for (int k = 0; k < num_free(); ++k) z[k] = (x[free_[k]] - offset_[k]) / dx_dz_[k];
  return z;
}

Status ReducedProblem::Evaluate(const Eigen::VectorXd& z, bool with_gradients, Evaluation* out) {
  const int n = definition_.n(), m = definition_.m(), p = definition_.p(), nf = num_free();
  PrepareEvaluation(n, m, p, with_gradients, &full_);
  Status s = original_problem_.Evaluate(ToOriginal(z), with_gradients, &full_);
  HF_VERIFY(full_.g.size() == m && full_.h.size() == p, "Problem::Evaluate changed the constraint sizes");
  out->f = full_.f;
  out->g = full_.g;
  out->h = full_.h;
  if (with_gradients) {
    HF_VERIFY(full_.grad_f.size() == n && full_.jac_g.rows() == m && full_.jac_g.cols() == n &&
                  full_.jac_h.rows() == p && full_.jac_h.cols() == n,
              "Problem::Evaluate changed the derivative sizes");
    out->grad_f.resize(nf);
    out->jac_g.resize(m, nf);
    out->jac_h.resize(p, nf);
    for (int k = 0; k < nf; ++k) {
      const int i = free_[k];
      out->grad_f[k] = full_.grad_f[i] * dx_dz_[k];
      out->jac_g.col(k) = full_.jac_g.col(i) * dx_dz_[k];
      out->jac_h.col(k) = full_.jac_h.col(i) * dx_dz_[k];
    }
  }
  out->has_gradients = with_gradients;
  return s;
}

}  // namespace hf

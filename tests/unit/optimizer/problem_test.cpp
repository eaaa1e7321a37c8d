// Problem definition checks, EvaluationCache and ReducedProblem (scaling, fixed variables).
#include <gtest/gtest.h>

#include <cmath>

#include "optimizer/core/optimize.hpp"
#include "optimizer/core/problem.hpp"
#include "optimizer/core/reduced_problem.hpp"
#include "parametrization/core/error.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::FunctionProblem;
using test::kInf;

using test::InputErrorOf;

FunctionProblem Quadratic(std::vector<DesignVariable> vars) {
  // f = sum_i (i + 1) x_i^2, g_0 = x_0 + x_last - 1.
  return FunctionProblem(vars, {"sum"}, {}, [](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    const int n = static_cast<int>(x.size());
    e->f = 0.0;
    for (int i = 0; i < n; ++i) e->f += (i + 1) * x[i] * x[i];
    e->g[0] = x[0] + x[n - 1] - 1.0;
    if (grad) {
      for (int i = 0; i < n; ++i) e->grad_f[i] = 2.0 * (i + 1) * x[i];
      e->jac_g(0, 0) += 1.0;
      e->jac_g(0, n - 1) += 1.0;
    }
    return Status::Ok();
  });
}

TEST(ProblemDefinition, LowerAboveUpperNamesTheVariable) {
  FunctionProblem p = Quadratic({{"pitch", 0.0, 1.0, 0.5}, {"skew", 2.0, 1.0, 1.5}});
  std::string key;
  const std::string msg = InputErrorOf([&] { ValidateProblem(p); }, &key);
  // Reference: the message names the variable, its index and both bounds; the key is its path.
  EXPECT_NE(msg.find("'skew'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("index 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lower bound 2 is above upper bound 1"), std::string::npos) << msg;
  EXPECT_EQ(key, "design_variables.skew");
}

TEST(ProblemDefinition, OtherInvalidDefinitions) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    FunctionProblem p = Quadratic({{"a", nan, 1.0, 0.5}});
    EXPECT_NE(InputErrorOf([&] { ValidateProblem(p); }).find("NaN bound"), std::string::npos);
  }
  {
    FunctionProblem p = Quadratic({{"a", 0.0, 1.0, nan}});
    EXPECT_NE(InputErrorOf([&] { ValidateProblem(p); }).find("non-finite start"), std::string::npos);
  }
  {
    FunctionProblem p = Quadratic({{"a", 0.0, 1.0, 0.5}, {"a", 0.0, 1.0, 0.5}});
    EXPECT_NE(InputErrorOf([&] { ValidateProblem(p); }).find("duplicate design variable name 'a'"), std::string::npos);
  }
  {
    FunctionProblem p = Quadratic({{"a", kInf, kInf, 0.5}});
    EXPECT_NE(InputErrorOf([&] { ValidateProblem(p); }).find("no finite value"), std::string::npos);
  }
  {
    FunctionProblem p = Quadratic({});
    EXPECT_NE(InputErrorOf([&] { ValidateProblem(p); }).find("no design variables"), std::string::npos);
  }
}

TEST(ProblemDefinition, DefaultNames) {
  FunctionProblem p({{"", 0.0, 1.0, 0.5}, {"", 0.0, 1.0, 0.5}}, {"", ""}, {""},
                    [](const Eigen::VectorXd&, bool, Evaluation*) { return Status::Ok(); });
  const ProblemDefinition d = ValidateProblem(p);
  EXPECT_EQ(d.variables[1].name, "x[1]");
  EXPECT_EQ(d.inequality_names[1], "g[1]");
  EXPECT_EQ(d.equality_names[0], "h[0]");
}

TEST(EvaluationCache, OneEvaluationPerPointWhenFAndGAreAskedSeparately) {
  FunctionProblem p = Quadratic({{"a", -1.0, 1.0, 0.5}, {"b", -1.0, 1.0, 0.5}});
  EvaluationCache cache(p);
  const Eigen::Vector2d x(0.25, -0.5);
  Status s;
  // A driver asks f, then g, then f again at the same x: one call of Problem::Evaluate.
  EXPECT_DOUBLE_EQ(cache.Get(x, false, &s).f, 0.25 * 0.25 + 2 * 0.25);  // exact: 0.3125
  EXPECT_DOUBLE_EQ(cache.Get(x, false, &s).g[0], 0.25 - 0.5 - 1.0);
  cache.Get(x, false, &s);
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(p.calls, 1);  // reference: one evaluation per distinct x
  EXPECT_EQ(cache.evaluations(), 1);
  EXPECT_EQ(cache.hits(), 2);
  // Gradients at the same x: one more call (values had no derivatives), not a new point.
  const Evaluation& e = cache.Get(x, true, &s);
  EXPECT_DOUBLE_EQ(e.grad_f[1], -2.0);  // 2 * 2 * (-0.5), exact
  EXPECT_EQ(p.calls, 2);
  EXPECT_EQ(cache.evaluations(), 1);
  EXPECT_EQ(cache.gradient_evaluations(), 1);
  // Values, then gradients again at this x: served from the cache.
  cache.Get(x, false, &s);
  cache.Get(x, true, &s);
  EXPECT_EQ(p.calls, 2);
  // Gradients first at a new x: f, g and derivatives together, one call; values-only asks are hits.
  const Eigen::Vector2d y(0.1, 0.2);
  cache.Get(y, true, &s);
  cache.Get(y, false, &s);
  EXPECT_EQ(p.calls, 3);
  EXPECT_EQ(cache.evaluations(), 2);
}

TEST(EvaluationCache, ThroughADriverEachPointIsEvaluatedOnce) {
  // NLopt's MMA asks for f (with gradient) and then for g (with Jacobian) at every point, through
  // two callbacks: the problem is evaluated once per point.
  FunctionProblem p = test::Hs76();
  const DriverResult r = Optimize(p, "nlopt:LD_MMA");
  EXPECT_EQ(p.calls, r.evaluations);
  EXPECT_EQ(r.gradient_evaluations, r.evaluations);
}

TEST(EvaluationCache, NonFiniteValuesBecomeANumericalError) {
  FunctionProblem p({{"a", -1.0, 1.0, 0.5}}, {"stress"}, {}, [](const Eigen::VectorXd& x, bool, Evaluation* e) {
    e->f = x[0];
    e->g[0] = x[0] > 0.0 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    return Status::Ok();
  });
  EvaluationCache cache(p);
  Status s;
  cache.Get(Eigen::VectorXd::Constant(1, 0.5), false, &s);
  EXPECT_EQ(s.code, StatusCode::kNumericalError);
  EXPECT_NE(s.message.find("'stress'"), std::string::npos) << s.message;
  EXPECT_EQ(cache.failures(), 1);
  // The failed point is not retried when gradients are asked at it.
  cache.Get(Eigen::VectorXd::Constant(1, 0.5), true, &s);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(p.calls, 1);
}

TEST(ReducedProblem, ScalesToUnitIntervalAndRemovesFixedVariables) {
  // x1 fixed (lo = hi = 2), x0 in [-2, 6], x2 with one infinite bound and start 4 (scale 4).
  FunctionProblem p = Quadratic({{"x0", -2.0, 6.0, 0.0}, {"x1", 2.0, 2.0, 5.0}, {"x2", 0.0, kInf, 4.0}});
  ReducedProblem r(p);
  ASSERT_EQ(r.num_free(), 2);
  EXPECT_EQ(r.free_indices(), (std::vector<int>{0, 2}));
  const std::vector<DesignVariable> v = r.Variables();
  EXPECT_EQ(v[0].name, "x0");
  EXPECT_EQ(v[1].name, "x2");
  // Reference: z = (x - lo) / (hi - lo) = (0 + 2) / 8 = 0.25 for x0; z = x / max(1, |x0|) = 1 for x2.
  EXPECT_DOUBLE_EQ(v[0].lower, 0.0);
  EXPECT_DOUBLE_EQ(v[0].upper, 1.0);
  EXPECT_DOUBLE_EQ(v[0].start, 0.25);
  EXPECT_DOUBLE_EQ(v[1].lower, 0.0);
  EXPECT_EQ(v[1].upper, kInf);
  EXPECT_DOUBLE_EQ(v[1].start, 1.0);
  // The fixed variable's start (5) was replaced by its value, with a warning naming it.
  ASSERT_EQ(r.start_warnings().size(), 1u);
  EXPECT_NE(r.start_warnings()[0].find("'x1'"), std::string::npos);
  // Map back: fixed value restored, ends exact.
  const Eigen::VectorXd x = r.ToOriginal(Eigen::Vector2d(1.0, 0.5));
  EXPECT_EQ(x[0], 6.0);  // exact at z = 1
  EXPECT_EQ(x[1], 2.0);  // the fixed value
  EXPECT_DOUBLE_EQ(x[2], 2.0);
  EXPECT_EQ(r.ToOriginal(Eigen::Vector2d(0.0, 0.0))[0], -2.0);  // exact at z = 0
  // Round trip (rounding only).
  const Eigen::Vector2d z(0.3, 0.7);
  EXPECT_LT((r.ToReduced(r.ToOriginal(z)) - z).norm(), 1e-15);
  // The original problem is never evaluated outside its bounds.
  EXPECT_EQ(r.ToOriginal(Eigen::Vector2d(1.0 + 1e-9, -1e-9))[0], 6.0);
  EXPECT_EQ(r.ToOriginal(Eigen::Vector2d(1.0 + 1e-9, -1e-9))[2], 0.0);
}

TEST(ReducedProblem, ChainRuleGradientsAgreeWithCentralDifferences) {
  FunctionProblem p = Quadratic({{"x0", -2.0, 6.0, 1.0}, {"x1", 2.0, 2.0, 2.0}, {"x2", -kInf, kInf, -3.0}});
  ReducedProblem r(p);
  const Eigen::Vector2d z(0.4, -0.8);
  Evaluation e;
  PrepareEvaluation(2, 1, 0, true, &e);
  ASSERT_TRUE(r.Evaluate(z, true, &e).ok());
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d zp = z, zm = z;
    zp[k] += h;
    zm[k] -= h;
    Evaluation ep, em;
    PrepareEvaluation(2, 1, 0, false, &ep);
    PrepareEvaluation(2, 1, 0, false, &em);
    r.Evaluate(zp, false, &ep);
    r.Evaluate(zm, false, &em);
    // Reference: central difference, truncation error 0 for a quadratic, rounding ~ 1e-16 |f| / h.
    EXPECT_NEAR(e.grad_f[k], (ep.f - em.f) / (2 * h), 1e-7 * std::max(1.0, std::abs(e.grad_f[k])));
    EXPECT_NEAR(e.jac_g(0, k), (ep.g[0] - em.g[0]) / (2 * h), 1e-7 * std::max(1.0, std::abs(e.jac_g(0, k))));
  }
}

TEST(ReducedProblem, StartOutsideTheBoundsIsProjectedWithAWarning) {
  FunctionProblem p = Quadratic({{"chord", 0.1, 0.5, 0.7}});
  ReducedProblem r(p);
  EXPECT_DOUBLE_EQ(r.start()[0], 0.5);
  ASSERT_EQ(r.start_warnings().size(), 1u);
  EXPECT_NE(r.start_warnings()[0].find("moved onto its bound 0.5"), std::string::npos) << r.start_warnings()[0];
}

}  // namespace
}  // namespace hf

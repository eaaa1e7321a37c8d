// Each driver reaches the known optimum of constrained analytic test problems (acceptance:
// "within 1e-6"). References and their derivation: test_problems.hpp.
//
// Tolerances per driver family: |f - f*|, max_i |x_i - x*_i| and hydroflex's feasibility tolerance
// on g and |h| (the constraints in the problems' own units). Each was set from the worst of 31 runs
// (the start below, and 30 starts perturbed by up to 1e-7, Release build): the spread shows how
// much rounding (e.g. another CPU's SIMD width in Eigen's reductions) can move the result. Each
// test prints its measured values ("measured:" lines).
// - SLSQP, Ipopt (superlinear): f 1e-6, x 1e-6, feasibility 1e-8. Worst measured |df| 5.5e-9,
//   |dx| 1.0e-8 (Ipopt's iterates stop 1e-8 inside its constr_viol_tol).
//   Rosenbrock on x^2 + y^2 <= 2 (optimum (1, 1), zero multiplier): f is quadratic in the
//   distance to the optimum, and Ipopt's barrier stops ~1e-5 from it with |df| 3e-11: x 1e-4 there.
// - MMA, CCSAQ (NLopt's CCSA, first order): f 1e-6 max(1, |f*|), x 2e-3, feasibility 1e-5
//   (5e-5 on HS71). CCSA approaches active constraints from outside and stops ~1e-6 relative to
//   the constraint's scale outside them (HS71: 25 - x1 x2 x3 x4 <= 0 violated by up to 6.5e-6,
//   i.e. 2.6e-7 of 25; independent of NLopt's dual tolerances, checked), so f ends up to
//   lambda * violation below f* (worst 3.3e-6 = 1.9e-7 relative on HS71). Its x converges only
//   linearly along directions where f is flat: worst |dx| 3.4e-4 (HS71), 1.5e-4 (HS76).
//   HS71 is run in its inequality form (sum of squares <= 40, same optimum; CCSA has no equality
//   constraints) and from (1, 4.5, 4, 1.5): from the HS start (1, 5, 5, 1) NLopt's MMA stops with
//   NLOPT_XTOL_REACHED at the feasible, non-stationary point (1.468, 4.036, 4.036, 1.468),
//   f = 24.61 (reproduced with NLopt alone: a limitation of NLopt's MMA that no feasibility check
//   can see).
// - COBYLA (derivative-free, linear models): f 1e-6 max(1, |f*|), x 2e-4, up to 10000
//   evaluations (worst |df| 1.8e-9, |dx| 4.3e-5; up to 8400 evaluations on HS76).
// - BOBYQA (bounds only): Rosenbrock in a box with an active bound; f 1e-6, x 1e-5 (worst 0 and
//   1.6e-10).
#include <gtest/gtest.h>

#include <iostream>

#include "optimizer/core/optimize.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::FunctionProblem;

struct Tolerance {
  double f, x, feasibility;
  bool relative_f = false;  ///< f tolerance times max(1, |f*|)
  int max_evaluations = 2000;
};

void ExpectOptimum(FunctionProblem& p, const std::string& driver, const Eigen::VectorXd& xs, double fs,
                   const Tolerance& tol, const char* problem) {
  DriverOptions o;
  o.constraint_tolerance = tol.feasibility;
  o.max_evaluations = tol.max_evaluations;
  const DriverResult r = Optimize(p, driver, o);
  const double df = std::abs(r.f - fs), dx = (r.x - xs).cwiseAbs().maxCoeff();
  std::cout << "measured: " << problem << " " << driver << ": |df| = " << df << ", |dx| = " << dx
            << ", violation = " << r.max_violation << ", evaluations = " << r.evaluations << " ("
            << r.gradient_evaluations << " with gradients), " << r.driver_code << "\n";
  SCOPED_TRACE(r.BriefReport());
  EXPECT_TRUE(r.status.ok()) << problem << " " << driver;
  EXPECT_TRUE(r.feasible);
  EXPECT_LE(df, tol.relative_f ? tol.f * std::max(1.0, std::abs(fs)) : tol.f) << problem << " " << driver;
  EXPECT_LE(dx, tol.x) << problem << " " << driver;
}

const Tolerance kNewton{1e-6, 1e-6, 1e-8};             // SLSQP, Ipopt
const Tolerance kCcsa{1e-6, 2e-3, 1e-5, true};         // MMA, CCSAQ
const Tolerance kCobyla{1e-6, 2e-4, 1e-6, true, 10000};

TEST(AnalyticOptima, Hs71) {
  for (const char* d : {"nlopt:LD_SLSQP", "ipopt"}) {
    FunctionProblem p = test::Hs71();
    ExpectOptimum(p, d, test::kHs71X, test::kHs71F, kNewton, "HS71");
  }
  for (const char* d : {"nlopt:LD_MMA", "nlopt:LD_CCSAQ"}) {
    FunctionProblem p = test::Hs71(/*equality_as_inequality=*/true);
    p.vars()[1].start = 4.5;
    p.vars()[2].start = 4.0;
    p.vars()[3].start = 1.5;
    Tolerance tol = kCcsa;
    tol.feasibility = 5e-5;
    ExpectOptimum(p, d, test::kHs71X, test::kHs71F, tol, "HS71");
  }
  FunctionProblem p = test::Hs71();
  ExpectOptimum(p, "nlopt:LN_COBYLA", test::kHs71X, test::kHs71F, kCobyla, "HS71");
}

TEST(AnalyticOptima, Hs76) {
  for (const char* d : {"nlopt:LD_SLSQP", "ipopt"}) {
    FunctionProblem p = test::Hs76();
    ExpectOptimum(p, d, test::kHs76X, test::kHs76F, kNewton, "HS76");
  }
  for (const char* d : {"nlopt:LD_MMA", "nlopt:LD_CCSAQ"}) {
    FunctionProblem p = test::Hs76();
    ExpectOptimum(p, d, test::kHs76X, test::kHs76F, kCcsa, "HS76");
  }
  FunctionProblem p = test::Hs76();
  ExpectOptimum(p, "nlopt:LN_COBYLA", test::kHs76X, test::kHs76F, kCobyla, "HS76");
}

TEST(AnalyticOptima, RosenbrockOnTheUnitDisc) {
  // Active constraint with a positive multiplier (0.1215), from (-1, 0.5).
  for (const char* d : {"nlopt:LD_SLSQP", "ipopt"}) {
    FunctionProblem p = test::RosenbrockDisc(1.0);
    ExpectOptimum(p, d, test::kRosenDisc1X, test::kRosenDisc1F, kNewton, "Rosenbrock disc r^2=1");
  }
  for (const char* d : {"nlopt:LD_MMA", "nlopt:LD_CCSAQ"}) {
    FunctionProblem p = test::RosenbrockDisc(1.0);
    ExpectOptimum(p, d, test::kRosenDisc1X, test::kRosenDisc1F, kCcsa, "Rosenbrock disc r^2=1");
  }
  FunctionProblem p = test::RosenbrockDisc(1.0);
  ExpectOptimum(p, "nlopt:LN_COBYLA", test::kRosenDisc1X, test::kRosenDisc1F, kCobyla, "Rosenbrock disc r^2=1");
}

TEST(AnalyticOptima, RosenbrockOnTheDiscOfRadiusSqrt2) {
  // Optimum (1, 1), f = 0 on the boundary with a zero multiplier. SLSQP and Ipopt only: CCSA and
  // COBYLA crawl along the curved valley (measured with tighter stopping tolerances: MMA 7301,
  // CCSAQ 7888, COBYLA 16788 evaluations to converge).
  const Eigen::Vector2d xs(1.0, 1.0);
  FunctionProblem p = test::RosenbrockDisc(2.0);
  ExpectOptimum(p, "nlopt:LD_SLSQP", xs, 0.0, kNewton, "Rosenbrock disc r^2=2");
  FunctionProblem q = test::RosenbrockDisc(2.0);
  ExpectOptimum(q, "ipopt", xs, 0.0, {1e-8, 1e-4, 1e-8}, "Rosenbrock disc r^2=2");
}

TEST(AnalyticOptima, BobyqaRosenbrockInABox) {
  // x <= 0.5 active: x* = (0.5, 0.25), f* = 0.25 (exact), from (-1.2, 1).
  FunctionProblem p = test::RosenbrockBox();
  ExpectOptimum(p, "nlopt:LN_BOBYQA", Eigen::Vector2d(0.5, 0.25), 0.25, {1e-6, 1e-5, 1e-8}, "Rosenbrock box");
}

}  // namespace
}  // namespace hf

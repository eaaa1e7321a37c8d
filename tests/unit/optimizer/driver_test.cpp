// Driver robustness: names, bad input, status mapping, failed evaluations, exceptions, fixed
// variables, infeasible starts and problems, evaluation limits.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "optimizer/core/ipopt_driver.hpp"
#include "optimizer/core/nlopt_driver.hpp"
#include "optimizer/core/optimize.hpp"
#include "parametrization/core/error.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::FunctionProblem;

const std::vector<std::string> kConstrainedDrivers = {"nlopt:LD_SLSQP", "nlopt:LD_MMA", "nlopt:LD_CCSAQ",
                                                      "nlopt:LN_COBYLA", "ipopt"};

using test::InputErrorOf;

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// f = (x - 2)^2 + (y - 1)^2 on [0, 3]^2 with x + y <= 2.5 (if constrained).
// Optimum: constrained (1.75, 0.75), f = 0.125 (projection of (2, 1) on x + y = 2.5);
// unconstrained (2, 1), f = 0. `fails(x)` marks where the evaluation does not converge.
FunctionProblem QuadraticWithFailures(bool constrained, std::function<bool(const Eigen::VectorXd&)> fails,
                                      Eigen::Vector2d start = Eigen::Vector2d(0.2, 2.2)) {
  std::vector<DesignVariable> v = {{"x", 0.0, 3.0, start[0]}, {"y", 0.0, 3.0, start[1]}};
  std::vector<std::string> ineq;
  if (constrained) ineq.push_back("sum");
  return FunctionProblem(v, ineq, {}, [constrained, fails](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    if (fails && fails(x)) return Status::Make(StatusCode::kNotConverged, "coupled solve did not converge (test)");
    e->f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
    if (constrained) e->g[0] = x[0] + x[1] - 2.5;
    if (grad) {
      e->grad_f << 2 * (x[0] - 2), 2 * (x[1] - 1);
      if (constrained) e->jac_g << 1, 1;
    }
    return Status::Ok();
  });
}

// ----------------------------------------------------------------------------------- names, input

TEST(DriverNames, KnownNamesAndCaseInsensitivity) {
  for (const std::string& name : DriverNames()) EXPECT_EQ(MakeDriver(name)->name(), name);
  EXPECT_EQ(MakeDriver("NLOPT:ld_slsqp")->name(), "nlopt:LD_SLSQP");
  EXPECT_EQ(MakeDriver("IPOPT")->name(), "ipopt");
}

TEST(DriverNames, UnknownNameListsTheValidOnes) {
  std::string key;
  const std::string msg = InputErrorOf([] { MakeDriver("nlopt:LD_LBFGS"); }, &key);
  EXPECT_EQ(key, "optimizer.driver");
  EXPECT_TRUE(Contains(msg, "unknown optimisation driver 'nlopt:LD_LBFGS'")) << msg;
  for (const std::string& name : DriverNames()) EXPECT_TRUE(Contains(msg, name)) << msg;
}

TEST(DriverInput, LowerAboveUpperIsAnInputErrorBeforeAnyEvaluation) {
  FunctionProblem p = test::Hs71();
  p.vars()[2].lower = 6.0;  // above its upper bound 5
  for (const std::string& d : DriverNames()) {
    const std::string msg = InputErrorOf([&] { Optimize(p, d); });
    EXPECT_TRUE(Contains(msg, "'x3'") && Contains(msg, "lower bound 6 is above upper bound 5")) << d << ": " << msg;
  }
  EXPECT_EQ(p.calls, 0);
}

TEST(DriverInput, BobyqaRefusesConstraintsAndMmaRefusesEqualities) {
  FunctionProblem hs71 = test::Hs71();  // 1 inequality, 1 equality
  std::string msg = InputErrorOf([&] { Optimize(hs71, "nlopt:LN_BOBYQA"); });
  EXPECT_TRUE(Contains(msg, "bound constraints only") && Contains(msg, "1 inequality and 1 equality")) << msg;
  for (const char* d : {"nlopt:LD_MMA", "nlopt:LD_CCSAQ"}) {
    msg = InputErrorOf([&] { Optimize(hs71, d); });
    EXPECT_TRUE(Contains(msg, "inequality constraints only") && Contains(msg, "'sum_of_squares'")) << msg;
  }
  EXPECT_EQ(hs71.calls, 0);
}

TEST(DriverInput, InvalidOptionsNameTheField) {
  FunctionProblem p = test::Hs76();
  DriverOptions o;
  o.ftol_rel = -1.0;
  EXPECT_TRUE(Contains(InputErrorOf([&] { Optimize(p, "ipopt", o); }), "DriverOptions::ftol_rel = -1"));
  o = {};
  o.max_consecutive_failures = 0;
  EXPECT_TRUE(Contains(InputErrorOf([&] { Optimize(p, "nlopt:LD_SLSQP", o); }), "max_consecutive_failures"));
}

// ----------------------------------------------------------------------------------- status maps

TEST(StatusMapping, EveryNloptCode) {
  // Reference: nlopt.h of NLopt 2.7 (codes -5..-1 and 1..6).
  struct Row {
    int code;
    StatusCode status;
    const char* name;
  };
  const Row rows[] = {
      {1, StatusCode::kOk, "NLOPT_SUCCESS"},
      {2, StatusCode::kOk, "NLOPT_STOPVAL_REACHED"},
      {3, StatusCode::kOk, "NLOPT_FTOL_REACHED"},
      {4, StatusCode::kOk, "NLOPT_XTOL_REACHED"},
      {5, StatusCode::kNotConverged, "NLOPT_MAXEVAL_REACHED"},
      {6, StatusCode::kNotConverged, "NLOPT_MAXTIME_REACHED"},
      {-1, StatusCode::kFailure, "NLOPT_FAILURE"},
      {-2, StatusCode::kInvalidInput, "NLOPT_INVALID_ARGS"},
      {-3, StatusCode::kFailure, "NLOPT_OUT_OF_MEMORY"},
      {-4, StatusCode::kNumericalError, "NLOPT_ROUNDOFF_LIMITED"},
      {-5, StatusCode::kFailure, "NLOPT_FORCED_STOP"},
      {42, StatusCode::kFailure, "NLOPT_UNKNOWN_42"},
  };
  for (const Row& r : rows) {
    const Status s = NloptResultToStatus(r.code, "detail");
    EXPECT_EQ(s.code, r.status) << r.code;
    EXPECT_EQ(NloptResultName(r.code), r.name);
    EXPECT_TRUE(Contains(s.message, "NLopt") && Contains(s.message, "(detail)")) << s.message;
  }
}

TEST(StatusMapping, EveryIpoptCode) {
  // Reference: IpReturnCodes_inc.h of Ipopt 3.11.9 (19 codes).
  struct Row {
    int code;
    StatusCode status;
    const char* name;
  };
  const Row rows[] = {
      {0, StatusCode::kOk, "Solve_Succeeded"},
      {1, StatusCode::kOk, "Solved_To_Acceptable_Level"},
      {2, StatusCode::kFailure, "Infeasible_Problem_Detected"},
      {3, StatusCode::kNumericalError, "Search_Direction_Becomes_Too_Small"},
      {4, StatusCode::kNumericalError, "Diverging_Iterates"},
      {5, StatusCode::kNotConverged, "User_Requested_Stop"},
      {6, StatusCode::kOk, "Feasible_Point_Found"},
      {-1, StatusCode::kNotConverged, "Maximum_Iterations_Exceeded"},
      {-2, StatusCode::kNumericalError, "Restoration_Failed"},
      {-3, StatusCode::kNumericalError, "Error_In_Step_Computation"},
      {-4, StatusCode::kNotConverged, "Maximum_CpuTime_Exceeded"},
      {-10, StatusCode::kInvalidInput, "Not_Enough_Degrees_Of_Freedom"},
      {-11, StatusCode::kInvalidInput, "Invalid_Problem_Definition"},
      {-12, StatusCode::kInvalidInput, "Invalid_Option"},
      {-13, StatusCode::kNumericalError, "Invalid_Number_Detected"},
      {-100, StatusCode::kFailure, "Unrecoverable_Exception"},
      {-101, StatusCode::kFailure, "NonIpopt_Exception_Thrown"},
      {-102, StatusCode::kFailure, "Insufficient_Memory"},
      {-199, StatusCode::kFailure, "Internal_Error"},
      {7, StatusCode::kFailure, "Unknown_7"},
  };
  for (const Row& r : rows) {
    const Status s = IpoptStatusToStatus(r.code);
    EXPECT_EQ(s.code, r.status) << r.code;
    EXPECT_EQ(IpoptStatusName(r.code), r.name);
    EXPECT_TRUE(Contains(s.message, r.name)) << s.message;
  }
}

// ----------------------------------------------------------------------------- failed evaluations

TEST(FailedEvaluations, ARegionThatFailsIsSurvived) {
  // Evaluations fail (kNotConverged) in regions placed on the drivers' paths from (0.2, 2.2)
  // (found by tracing them): beyond the optima (x > 2.05 or y < 0.45; constrained optimum
  // (1.75, 0.75), unconstrained (2, 1)), and two small patches on the first steps of COBYLA and
  // BOBYQA. Each driver must meet failures (checked, else the test would prove nothing) and still
  // converge. (Larger failing regions on COBYLA's path trap it: see AFailingWallStopsCleanly.)
  auto fails = [](const Eigen::VectorXd& x) {
    return x[0] > 2.05 || x[1] < 0.45 || (x[0] > 0.45 && x[0] < 0.55 && x[1] > 2.1 && x[1] < 2.3) ||
           (std::abs(x[0] - 0.3) < 0.02 && std::abs(x[1] - 2.2) < 0.02);
  };
  // Stop on the x tolerance only: COBYLA's f test (between the best values of successive
  // trust-region radii) sometimes stops it 5e-3 short here (measured, Debug build), which is
  // unrelated to the failures.
  DriverOptions o;
  o.ftol_rel = 0.0;
  for (const std::string& d : DriverNames()) {
    const bool constrained = d != "nlopt:LN_BOBYQA";
    FunctionProblem p = QuadraticWithFailures(constrained, fails);
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_GT(r.failed_evaluations, 0) << d;
    EXPECT_TRUE(r.status.ok()) << d;
    EXPECT_TRUE(r.feasible);
    ASSERT_FALSE(r.warnings.empty()) << d;
    EXPECT_TRUE(Contains(r.warnings.back(), "evaluation(s) failed")) << r.warnings.back();
    const Eigen::Vector2d xs = constrained ? Eigen::Vector2d(1.75, 0.75) : Eigen::Vector2d(2.0, 1.0);
    // Reference: exact optimum (projection of (2, 1) on x + y = 2.5). Tolerance 5e-5: this test is
    // about surviving failures; measured worst 7e-6 (CCSAQ, which stops on its x tolerance while
    // approaching the constraint; COBYLA 6e-6), the others <= 2e-7.
    EXPECT_LT((r.x - xs).cwiseAbs().maxCoeff(), 5e-5) << d;
  }
}

TEST(FailedEvaluations, LargerFailingRegionsStopCleanly) {
  // (a) A band 1.0 < x < 1.2 across the whole domain between the start and the optimum; (b) the
  // overshoot region of ARegionThatFailsIsSurvived plus a disc of radius 0.15 around the midpoint
  // of start and optimum. A driver may cross such a region or be stopped by it (rejected values
  // make it a wall); either way it returns a status, never throws, reports a successful
  // evaluation, and warns when evaluations failed. Measured: in (b) COBYLA is trapped (21 failed
  // evaluations, stops 0.85 from the optimum reporting NLOPT_XTOL_REACHED: "converged" next to
  // failed evaluations deserves suspicion, hence the warning); the others cross both.
  const std::function<bool(const Eigen::VectorXd&)> regions[] = {
      [](const Eigen::VectorXd& x) { return x[0] > 1.0 && x[0] < 1.2; },
      [](const Eigen::VectorXd& x) {
        return x[0] > 2.05 || x[1] < 0.45 || (x - Eigen::Vector2d(0.975, 1.475)).norm() < 0.15;
      }};
  for (const auto& fails : regions) {
    for (const std::string& d : DriverNames()) {
      FunctionProblem p = QuadraticWithFailures(d != "nlopt:LN_BOBYQA", fails);
      DriverResult r;
      ASSERT_NO_THROW(r = Optimize(p, d)) << d;
      SCOPED_TRACE(r.BriefReport());
      EXPECT_TRUE(std::isfinite(r.f)) << d;
      EXPECT_FALSE(fails(r.x)) << d;
      EXPECT_TRUE(r.feasible) << d;
      if (r.failed_evaluations > 0) {
        ASSERT_FALSE(r.warnings.empty()) << d;
        EXPECT_TRUE(Contains(r.warnings.back(), "evaluation(s) failed")) << d;
      }
    }
  }
}

TEST(FailedEvaluations, RepeatedFailuresStopTheRunWithTheirStatus) {
  // Only the start point evaluates; everything else fails: after 5 failures in a row the run stops
  // with the failure's code, and the start point is the result.
  const Eigen::Vector2d start(0.5, 0.5);
  auto fails = [start](const Eigen::VectorXd& x) { return x[0] != start[0] || x[1] != start[1]; };
  DriverOptions o;
  o.max_consecutive_failures = 5;
  for (const std::string& d : DriverNames()) {
    FunctionProblem p = QuadraticWithFailures(d != "nlopt:LN_BOBYQA", fails, start);
    DriverResult r;
    ASSERT_NO_THROW(r = Optimize(p, d, o)) << d;
    SCOPED_TRACE(r.BriefReport());
    EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << d;
    EXPECT_TRUE(Contains(r.status.message, "5 consecutive failed evaluations")) << d;
    EXPECT_TRUE(Contains(r.status.message, "coupled solve did not converge (test)")) << d;
    EXPECT_EQ(r.failed_evaluations, 5) << d;
    EXPECT_EQ(r.x, Eigen::VectorXd(start)) << d;
    EXPECT_DOUBLE_EQ(r.f, 2.5) << d;  // (0.5 - 2)^2 + (0.5 - 1)^2
  }
}

TEST(FailedEvaluations, FailedStartPointEndsTheRunWithItsStatus) {
  for (const std::string& d : DriverNames()) {
    FunctionProblem p = QuadraticWithFailures(false, [](const Eigen::VectorXd&) { return true; });
    const DriverResult r = Optimize(p, d);
    EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << d;
    EXPECT_TRUE(Contains(r.status.message, "the evaluation at the start point failed")) << r.status.message;
    EXPECT_EQ(r.evaluations, 1) << d;
    EXPECT_FALSE(r.feasible);
    EXPECT_EQ(r.driver_code, "not_run");
  }
}

// ------------------------------------------------------------------------------------- exceptions

TEST(Exceptions, AnExceptionInTheObjectiveDoesNotEscape) {
  for (const std::string& d : DriverNames()) {
    for (bool standard : {true, false}) {
      FunctionProblem p = QuadraticWithFailures(d != "nlopt:LN_BOBYQA", {});
      auto inner = p.fn();
      int calls = 0;
      p.fn() = [inner, &calls, standard](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
        if (++calls == 4) {
          if (standard) throw std::runtime_error("mesh generator crashed");
          throw 42;  // not a std::exception
        }
        return inner(x, grad, e);
      };
      DriverResult r;
      ASSERT_NO_THROW(r = Optimize(p, d)) << d;
      SCOPED_TRACE(r.BriefReport());
      EXPECT_EQ(r.status.code, StatusCode::kFailure) << d;
      EXPECT_TRUE(Contains(r.status.message, standard ? "exception during the evaluation at x = ["
                                                      : "exception of unknown type during the evaluation"))
          << d;
      if (standard) {
        EXPECT_TRUE(Contains(r.status.message, "mesh generator crashed")) << d;
      }
      EXPECT_EQ(calls, 4) << d << ": no evaluation after the exception";
      // The best point evaluated before the exception is reported, with its values.
      EXPECT_TRUE(std::isfinite(r.f)) << d;
      EXPECT_EQ(r.x.size(), 2);
    }
  }
}

TEST(Exceptions, AnExceptionAtTheStartPoint) {
  for (const std::string& d : DriverNames()) {
    FunctionProblem p = QuadraticWithFailures(false, {});
    p.fn() = [](const Eigen::VectorXd&, bool, Evaluation*) -> Status { throw Error("broken precondition"); };
    DriverResult r;
    ASSERT_NO_THROW(r = Optimize(p, d)) << d;
    EXPECT_EQ(r.status.code, StatusCode::kFailure);
    EXPECT_TRUE(Contains(r.status.message, "start point failed") && Contains(r.status.message, "broken precondition"))
        << r.status.message;
  }
}

// -------------------------------------------------------------------------------- fixed variables

TEST(FixedVariables, AreRemovedAndRestored) {
  // HS71 with x1 fixed at 1 (its optimal value, lo = hi = 1): the same optimum; the problem never
  // sees another x1; the result has all four variables.
  for (const char* d : {"nlopt:LD_SLSQP", "nlopt:LN_COBYLA", "ipopt"}) {
    FunctionProblem p = test::Hs71();
    p.vars()[0].upper = 1.0;
    auto inner = p.fn();
    bool other_x1 = false;
    p.fn() = [inner, &other_x1](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
      if (x[0] != 1.0) other_x1 = true;
      return inner(x, grad, e);
    };
    DriverOptions o;
    o.constraint_tolerance = 1e-8;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_TRUE(r.status.ok()) << d;
    EXPECT_FALSE(other_x1) << d;
    ASSERT_EQ(r.x.size(), 4);
    EXPECT_EQ(r.x[0], 1.0);
    // Reference: HS71 (test_problems.hpp); tolerance as in the optimum tests.
    EXPECT_NEAR(r.f, test::kHs71F, 1e-6) << d;
    EXPECT_LT((r.x - test::kHs71X).cwiseAbs().maxCoeff(), 1e-5) << d;
  }
}

TEST(FixedVariables, AllFixedEvaluatesTheStartOnly) {
  FunctionProblem p = test::Hs76();
  for (DesignVariable& v : p.vars()) v.lower = v.upper = v.start;
  const DriverResult r = Optimize(p, "nlopt:LD_SLSQP");
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(Contains(r.status.message, "all variables are fixed"));
  EXPECT_EQ(r.evaluations, 1);
  // f(0.5, ..., 0.5) = 0.25 + 0.125 + 0.25 + 0.125 - 0.25 + 0.25 - 0.5 - 1.5 + 0.5 - 0.5 = -1.25
  EXPECT_DOUBLE_EQ(r.f, -1.25);
}

// ---------------------------------------------------------------------------- infeasible starts

TEST(Infeasibility, InfeasibleStartReachesTheOptimum) {
  // HS76 from (3, 3, 3, 3): c1 = 10, c2 = 11 (violated). Reference x* = (3/11, 23/11, 0, 6/11).
  DriverOptions o;
  o.max_evaluations = 10000;  // COBYLA: up to 8400 from starts near this one (analytic_optima_test)
  for (const std::string& d : kConstrainedDrivers) {
    FunctionProblem p = test::Hs76(3.0);
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_TRUE(r.status.ok()) << d;
    EXPECT_TRUE(r.feasible) << d;
    // Tolerances of analytic_optima_test (f 1e-6 max(1, |f*|), x that of CCSA, the loosest).
    EXPECT_NEAR(r.f, test::kHs76F, 1e-6 * std::abs(test::kHs76F)) << d;
    EXPECT_LT((r.x - test::kHs76X).cwiseAbs().maxCoeff(), 2e-3) << d;
  }
}

TEST(Infeasibility, NoFeasiblePointIsReportedAsSuch) {
  // Two disjoint discs: x^2 + y^2 <= 1 and (x - 3)^2 + y^2 <= 1 (gap of 1 between them).
  for (const std::string& d : kConstrainedDrivers) {
    FunctionProblem p({{"x", -2.0, 5.0, 1.5}, {"y", -2.0, 2.0, 0.5}}, {"disc_a", "disc_b"}, {},
                      [](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
                        e->f = x[1];
                        e->g << x.squaredNorm() - 1.0, (x[0] - 3) * (x[0] - 3) + x[1] * x[1] - 1.0;
                        if (grad) {
                          e->grad_f << 0, 1;
                          e->jac_g << 2 * x[0], 2 * x[1], 2 * (x[0] - 3), 2 * x[1];
                        }
                        return Status::Ok();
                      });
    DriverOptions o;
    o.max_evaluations = 300;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_FALSE(r.status.ok()) << d;
    EXPECT_FALSE(r.feasible) << d;
    EXPECT_FALSE(r.has_best_feasible) << d;
    // Reference: the smallest possible max violation is 0.25 (at x = 1.5, y = 0: 1.5^2 - 1).
    EXPECT_GE(r.max_violation, 0.25 - 1e-9) << d;
    EXPECT_TRUE(Contains(r.status.message, "no feasible point was found")) << d;
  }
}

// -------------------------------------------------------------------------------- derivative-free

TEST(DerivativeFree, StartNextToABound) {
  // NLopt's default first step is 0.75 x the distance to a nearby bound; hydroflex sets it to
  // DriverOptions::initial_step (0.1 of the range). Measured with NLopt's default: COBYLA failed
  // on 27 of 30 HS71 starts perturbed by 1e-7 from (1, 5, 5, 1), some 12 outside a constraint.
  FunctionProblem hs71 = test::Hs71();
  hs71.vars()[0].start = 1.0 + 1e-9;
  hs71.vars()[1].start = 5.0 - 1e-9;
  hs71.vars()[2].start = 5.0 - 1e-9;
  hs71.vars()[3].start = 1.0 + 1e-9;
  DriverResult r = Optimize(hs71, "nlopt:LN_COBYLA");
  EXPECT_TRUE(r.status.ok()) << r.BriefReport();
  EXPECT_NEAR(r.f, test::kHs71F, 1e-6 * test::kHs71F);  // tolerance of analytic_optima_test
  FunctionProblem box = test::RosenbrockBox();
  box.vars()[0].start = 0.5 - 1e-9;  // next to the active bound x <= 0.5
  box.vars()[1].start = 0.3;
  r = Optimize(box, "nlopt:LN_BOBYQA");
  EXPECT_TRUE(r.status.ok()) << r.BriefReport();
  EXPECT_NEAR(r.f, 0.25, 1e-6);  // exact optimum (0.5, 0.25)
}

// ------------------------------------------------------------------------ hydroflex's own verdict

TEST(FeasibilityCheck, IsIndependentOfTheDriversVerdict) {
  // Measured behaviours of NLopt 2.7.1, used to show that hydroflex judges the point itself.
  // (a) SLSQP with tol 1e-10 on HS71 ends NLOPT_ROUNDOFF_LIMITED (a failure code) at an accurate,
  //     feasible point: the status says so, and feasible / f / x are still right.
  {
    FunctionProblem p = test::Hs71();
    DriverOptions o;
    o.nlopt_constraint_tol = 1e-10;
    o.constraint_tolerance = 1e-8;
    const DriverResult r = Optimize(p, "nlopt:LD_SLSQP", o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_EQ(r.driver_code, "NLOPT_ROUNDOFF_LIMITED");
    EXPECT_EQ(r.status.code, StatusCode::kNumericalError);
    EXPECT_TRUE(r.feasible);
    EXPECT_TRUE(Contains(r.status.message, "final point feasible"));
    EXPECT_NEAR(r.f, test::kHs71F, 1e-6);  // reference: test_problems.hpp (measured |df| 4e-9)
  }
  // (b) MMA on HS76 reports NLOPT_XTOL_REACHED (success) at a point violating c1 by ~1e-7: with a
  //     feasibility tolerance of 1e-8 hydroflex turns that into a failure naming the constraint.
  {
    FunctionProblem p = test::Hs76();
    DriverOptions o;
    o.constraint_tolerance = 1e-8;
    const DriverResult r = Optimize(p, "nlopt:LD_MMA", o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_EQ(r.driver_code, "NLOPT_XTOL_REACHED");
    EXPECT_EQ(r.status.code, StatusCode::kFailure);
    EXPECT_FALSE(r.feasible);
    EXPECT_EQ(r.worst_constraint, "c1");
    EXPECT_TRUE(Contains(r.status.message, "the driver reported success")) << r.status.message;
    EXPECT_TRUE(r.has_best_feasible);  // the run did evaluate points feasible to 1e-8
  }
}

// ------------------------------------------------------------------------------ evaluation limits

TEST(EvaluationLimit, MaxEvaluationsIsNotConvergence) {
  for (const char* d : {"nlopt:LD_SLSQP", "nlopt:LN_COBYLA", "ipopt"}) {
    FunctionProblem p = test::Hs71();
    DriverOptions o;
    o.max_evaluations = 5;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(r.BriefReport());
    EXPECT_EQ(r.status.code, StatusCode::kNotConverged) << d;
    // NLopt counts objective calls; Ipopt's limit is checked once per iteration (a few more).
    EXPECT_LE(r.evaluations, 12) << d;
  }
}

TEST(Verbosity, IpoptPrintsNothingByDefault) {
  FunctionProblem p = test::Hs76();
  testing::internal::CaptureStdout();
  const DriverResult r = Optimize(p, "ipopt");
  const std::string out = testing::internal::GetCapturedStdout();
  EXPECT_TRUE(r.status.ok());
  EXPECT_EQ(out, "");
}

}  // namespace
}  // namespace hf

// DriverOptions::interrupt (optimizer/core/driver.hpp): once the flag is set the evaluation under way
// finishes, the next one is refused and the run ends with StatusCode::kInterrupted, the
// evaluations made so far counted and the best of them reported.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "optimizer/core/driver.hpp"
#include "optimizer/core/optimize.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::FunctionProblem;

/// Wraps a problem and sets `flag` at the end of its `after`-th Evaluate call (as a SIGINT handler
/// would during that evaluation). Counts the calls and the distinct points.
class InterruptingProblem final : public Problem {
 public:
  InterruptingProblem(FunctionProblem inner, std::atomic<bool>* flag, int after)
      : inner_(std::move(inner)), flag_(flag), after_(after) {}
  std::vector<DesignVariable> Variables() const override { return inner_.Variables(); }
  std::vector<std::string> InequalityNames() const override { return inner_.InequalityNames(); }
  std::vector<std::string> EqualityNames() const override { return inner_.EqualityNames(); }
  Status Evaluate(const Eigen::VectorXd& x, bool grad, Evaluation* e) override {
    ++calls;
    calls_after_flag += flag_->load() ? 1 : 0;
    points.insert(std::vector<double>(x.data(), x.data() + x.size()));
    const Status s = inner_.Evaluate(x, grad, e);
    if (calls == after_) flag_->store(true);
    return s;
  }
  int calls = 0, calls_after_flag = 0;
  std::set<std::vector<double>> points;

 private:
  FunctionProblem inner_;
  std::atomic<bool>* flag_;
  int after_;
};

TEST(Interrupt, TheRunStopsAfterTheEvaluationUnderWay) {
  // Reference: driver.hpp, DriverOptions::interrupt — after the flag is raised during the 3rd
  // evaluation no further evaluation happens, the status is kInterrupted and the 3 calls are counted
  // (distinct points: Ipopt may ask for f and then for its gradient at one point, two calls).
  for (const std::string d : {"nlopt:LD_SLSQP", "ipopt"}) {
    std::atomic<bool> flag{false};
    InterruptingProblem p(test::Hs71(), &flag, 3);
    DriverOptions o;
    o.interrupt = &flag;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(d + ": " + r.BriefReport());
    EXPECT_EQ(r.status.code, StatusCode::kInterrupted);
    EXPECT_NE(r.status.message.find("interrupted"), std::string::npos) << r.status.message;
    EXPECT_EQ(p.calls, 3);
    EXPECT_EQ(p.calls_after_flag, 0);
    EXPECT_EQ(r.evaluations, static_cast<int>(p.points.size()));
    EXPECT_GE(r.evaluations, 2);
    EXPECT_LE(r.evaluations, 3);
    EXPECT_EQ(r.failed_evaluations, 0);
    // A point evaluated during the run is reported (the best one, or the driver's last accepted).
    ASSERT_EQ(r.x.size(), 4);
    EXPECT_TRUE(std::isfinite(r.f));
    EXPECT_TRUE(p.points.count(std::vector<double>(r.x.data(), r.x.data() + 4)) == 1);
  }
}

TEST(Interrupt, AFlagSetBeforeTheRunRefusesTheStartPoint) {
  // Reference: driver.hpp — the next evaluation is refused; with the flag already up that is the
  // start point, so nothing is evaluated and the run ends interrupted.
  for (const std::string d : {"nlopt:LD_SLSQP", "ipopt"}) {
    std::atomic<bool> flag{true};
    InterruptingProblem p(test::Hs71(), &flag, 1000);
    DriverOptions o;
    o.interrupt = &flag;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(d + ": " + r.BriefReport());
    EXPECT_EQ(r.status.code, StatusCode::kInterrupted);
    EXPECT_EQ(p.calls, 0);
    EXPECT_EQ(r.evaluations, 0);
    EXPECT_FALSE(r.feasible);
  }
}

TEST(Interrupt, AFlagThatStaysDownChangesNothing) {
  // The same run with a flag that is never raised converges as without one (HS71 reference optimum
  // f* = 17.0140172891563; 1e-6 relative: the accuracy driver_test.cpp asks of these drivers).
  for (const std::string d : {"nlopt:LD_SLSQP", "ipopt"}) {
    std::atomic<bool> flag{false};
    FunctionProblem p = test::Hs71();
    DriverOptions o;
    o.interrupt = &flag;
    const DriverResult r = Optimize(p, d, o);
    SCOPED_TRACE(d + ": " + r.BriefReport());
    EXPECT_TRUE(r.status.ok());
    EXPECT_NEAR(r.f, test::kHs71F, 1e-6 * test::kHs71F);
  }
}

}  // namespace
}  // namespace hf

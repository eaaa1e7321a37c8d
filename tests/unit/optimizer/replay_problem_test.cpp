// Resumable runs (optimizer/core/replay_problem.hpp): a run records its evaluations; a resumed run
// replays the record bitwise, computes after it, and stops replaying at the first point that
// differs (diverged()); the sink sees the computed evaluations only.
#include "optimizer/core/replay_problem.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "optimizer/core/optimize.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::FunctionProblem;

/// One driver run through a ReplayProblem: the result, what the sink saw, and the replay counters.
struct ReplayRun {
  DriverResult result;
  std::vector<RecordedEvaluation> sunk;     ///< sink calls, in order
  std::vector<RecordedEvaluation> sequence;  ///< ReplayProblem::sequence()
  int replayed = 0, computed = 0, inner_calls = 0;
  bool diverged = false;
};

ReplayRun RunWithRecord(FunctionProblem problem, const std::string& driver, std::vector<RecordedEvaluation> recorded,
                        DriverOptions options = {}) {
  ReplayRun out;
  ReplayProblem replay(problem, driver, std::move(recorded), [&](const RecordedEvaluation& r) { out.sunk.push_back(r); });
  out.result = Optimize(replay, driver, options);
  out.sequence = replay.sequence();
  out.replayed = replay.replayed();
  out.computed = replay.computed();
  out.diverged = replay.diverged();
  out.inner_calls = problem.calls;
  return out;
}

bool SameX(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.size() == b.size() && (a.array() == b.array()).all(); }

/// Drivers of different kinds: gradient-based NLopt, derivative-free NLopt, Ipopt.
const std::vector<std::string> kDrivers = {"nlopt:LD_SLSQP", "nlopt:LN_COBYLA", "ipopt"};

// ------------------------------------------------------------------------------------ with a driver

TEST(ReplayProblem, AFreshRunComputesAndRecordsEveryEvaluation) {
  // Reference: header — without a record every evaluation is computed and passed to the sink, in
  // order, indexed 0.. and tagged with the run's name; the recorded values are the inner problem's.
  for (const std::string& d : kDrivers) {
    const ReplayRun r = RunWithRecord(test::Hs71(), d, {});
    SCOPED_TRACE(d + ": " + r.result.BriefReport());
    EXPECT_TRUE(r.result.status.ok());
    EXPECT_EQ(r.replayed, 0);
    EXPECT_FALSE(r.diverged);
    EXPECT_EQ(r.computed, r.inner_calls);
    ASSERT_EQ(r.sunk.size(), static_cast<std::size_t>(r.computed));
    ASSERT_EQ(r.sequence.size(), r.sunk.size());
    for (std::size_t i = 0; i < r.sunk.size(); ++i) {
      EXPECT_EQ(r.sunk[i].run, d);
      EXPECT_EQ(r.sunk[i].index, static_cast<int>(i));
      EXPECT_TRUE(SameX(r.sunk[i].x, r.sequence[i].x));
      EXPECT_TRUE(r.sunk[i].status.ok());
      EXPECT_GE(r.sunk[i].seconds, 0.0);
      // The recorded values are those of HS71 at x (exact: the same expression).
      const Eigen::VectorXd& x = r.sunk[i].x;
      EXPECT_EQ(r.sunk[i].values.f, x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]);
      EXPECT_EQ(r.sunk[i].values.has_gradients, r.sunk[i].with_gradients);
    }
  }
}

TEST(ReplayProblem, AFullRecordIsReplayedWithoutComputingAndGivesTheSameResult) {
  // Reference: the drivers are deterministic (header), so replaying the complete record answers
  // every request: no inner evaluation, no sink call, and a bitwise identical result.
  for (const std::string& d : kDrivers) {
    const ReplayRun first = RunWithRecord(test::Hs71(), d, {});
    const ReplayRun again = RunWithRecord(test::Hs71(), d, first.sunk);
    SCOPED_TRACE(d + ": " + again.result.BriefReport());
    EXPECT_EQ(again.inner_calls, 0);
    EXPECT_EQ(again.computed, 0);
    EXPECT_TRUE(again.sunk.empty());
    EXPECT_EQ(again.replayed, static_cast<int>(first.sunk.size()));
    EXPECT_FALSE(again.diverged);
    EXPECT_EQ(again.result.status.code, first.result.status.code);
    EXPECT_TRUE(SameX(again.result.x, first.result.x));
    EXPECT_EQ(again.result.f, first.result.f);
    EXPECT_EQ(again.result.evaluations, first.result.evaluations);
    EXPECT_EQ(again.result.gradient_evaluations, first.result.gradient_evaluations);
  }
}

TEST(ReplayProblem, APartialRecordIsReplayedThenTheRunContinuesAsTheOriginal) {
  // Reference: header — a resumed run replays up to the first point not recorded and computes from
  // there; the whole sequence and the result are bitwise those of the uninterrupted run.
  for (const std::string& d : kDrivers) {
    const ReplayRun first = RunWithRecord(test::Hs71(), d, {});
    ASSERT_GT(first.sunk.size(), 6u) << d;
    const std::size_t k = 5;
    const std::vector<RecordedEvaluation> head(first.sunk.begin(), first.sunk.begin() + k);
    const ReplayRun resumed = RunWithRecord(test::Hs71(), d, head);
    SCOPED_TRACE(d + ": " + resumed.result.BriefReport());
    EXPECT_EQ(resumed.replayed, static_cast<int>(k));
    EXPECT_FALSE(resumed.diverged);
    EXPECT_EQ(resumed.computed, static_cast<int>(first.sunk.size() - k));
    EXPECT_EQ(resumed.inner_calls, resumed.computed);
    ASSERT_EQ(resumed.sunk.size(), first.sunk.size() - k);
    for (std::size_t i = 0; i < resumed.sunk.size(); ++i) {
      EXPECT_EQ(resumed.sunk[i].index, static_cast<int>(k + i));  // indices continue the record
      EXPECT_TRUE(SameX(resumed.sunk[i].x, first.sunk[k + i].x)) << i;
      EXPECT_EQ(resumed.sunk[i].with_gradients, first.sunk[k + i].with_gradients) << i;
    }
    ASSERT_EQ(resumed.sequence.size(), first.sequence.size());
    EXPECT_TRUE(SameX(resumed.result.x, first.result.x));
    EXPECT_EQ(resumed.result.f, first.result.f);
    EXPECT_EQ(resumed.result.status.code, first.result.status.code);
  }
}

TEST(ReplayProblem, ATamperedPointEndsTheReplayAndTheRunStillReachesTheSameResult) {
  // Reference: header — a point that differs from the record ends the replay (diverged), and
  // everything after it is computed: the tampered record cannot change the outcome.
  const ReplayRun first = RunWithRecord(test::Hs71(), "nlopt:LD_SLSQP", {});
  std::vector<RecordedEvaluation> rec = first.sunk;
  ASSERT_GT(rec.size(), 4u);
  rec[3].x[1] += 1e-12;  // one ulp-scale change is enough: the comparison is bitwise
  rec[3].values.f = -1e9;  // a replayed value this wrong would derail SLSQP
  const ReplayRun r = RunWithRecord(test::Hs71(), "nlopt:LD_SLSQP", rec);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.replayed, 3);
  EXPECT_EQ(r.computed, static_cast<int>(first.sunk.size()) - 3);
  EXPECT_EQ(r.inner_calls, r.computed);
  ASSERT_FALSE(r.sunk.empty());
  EXPECT_EQ(r.sunk.front().index, 3);
  EXPECT_TRUE(SameX(r.result.x, first.result.x));
  EXPECT_EQ(r.result.f, first.result.f);
}

TEST(ReplayProblem, ADifferentStartDivergesAtTheFirstEvaluation) {
  // The record of a run from another start (a changed case) is not used at all.
  const ReplayRun first = RunWithRecord(test::Hs76(0.5), "nlopt:LD_SLSQP", {});
  const ReplayRun other = RunWithRecord(test::Hs76(0.6), "nlopt:LD_SLSQP", first.sunk);
  EXPECT_TRUE(other.diverged);
  EXPECT_EQ(other.replayed, 0);
  EXPECT_EQ(other.computed, other.inner_calls);
  EXPECT_EQ(other.sunk.size(), static_cast<std::size_t>(other.computed));
  // It still solves HS76 (reference optimum f* = -103/22; 1e-6: the driver's own accuracy there).
  EXPECT_NEAR(other.result.f, test::kHs76F, 1e-6);
}

// ----------------------------------------------------------------------------- direct evaluations

/// f = x0^2 + 3 x1, g = x0 - x1 with gradients; fails (kNotConverged) when x0 > 10.
FunctionProblem Simple() {
  return FunctionProblem({{"a", -20, 20, 1}, {"b", -20, 20, 2}}, {"c"}, {}, [](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    if (x[0] > 10) return Status::Make(StatusCode::kNotConverged, "did not converge (test)");
    e->f = x[0] * x[0] + 3 * x[1];
    e->g[0] = x[0] - x[1];
    if (grad) {
      e->grad_f << 2 * x[0], 3;
      e->jac_g << 1, -1;
    }
    return Status::Ok();
  });
}

Status Call(Problem& p, const Eigen::Vector2d& x, bool grad, Evaluation* e) {
  PrepareEvaluation(2, 1, 0, grad, e);
  return p.Evaluate(x, grad, e);
}

/// Record of Simple() at the given points (computed by a ReplayProblem without a record).
std::vector<RecordedEvaluation> Record(const std::vector<std::pair<Eigen::Vector2d, bool>>& points) {
  FunctionProblem inner = Simple();
  std::vector<RecordedEvaluation> rec;
  ReplayProblem p(inner, "run", {}, [&](const RecordedEvaluation& r) { rec.push_back(r); });
  Evaluation e;
  for (const auto& [x, grad] : points) Call(p, x, grad, &e);
  return rec;
}

TEST(ReplayProblemDirect, ReplayedValuesStatusAndGradientsAreTheRecordedOnes) {
  // Reference: header, "replays recorded evaluations bitwise": values, derivatives and the status
  // (message included) of a failed point come from the record, not from the inner problem.
  std::vector<RecordedEvaluation> rec = Record({{{1, 2}, true}, {{11, 0}, false}, {{2, 2}, false}});
  ASSERT_EQ(rec.size(), 3u);
  EXPECT_EQ(rec[1].status.code, StatusCode::kNotConverged);
  rec[0].values.f = 123.5;  // marks the value as coming from the record
  rec[0].values.grad_f << 7, 8;
  FunctionProblem inner = Simple();
  int sunk = 0;
  ReplayProblem p(inner, "run", rec, [&](const RecordedEvaluation&) { ++sunk; });
  Evaluation e;
  EXPECT_TRUE(Call(p, {1, 2}, true, &e).ok());
  EXPECT_EQ(e.f, 123.5);
  EXPECT_EQ(e.grad_f, Eigen::Vector2d(7, 8));
  EXPECT_EQ(e.jac_g(0, 1), -1.0);
  EXPECT_TRUE(e.has_gradients);
  const Status s = Call(p, {11, 0}, false, &e);
  EXPECT_EQ(s.code, StatusCode::kNotConverged);
  EXPECT_EQ(s.message, "did not converge (test)");
  EXPECT_TRUE(Call(p, {2, 2}, false, &e).ok());
  EXPECT_EQ(e.f, 10.0);
  EXPECT_EQ(e.grad_f.size(), 0);  // no derivatives handed out for a value-only request
  EXPECT_FALSE(e.has_gradients);
  EXPECT_EQ(inner.calls, 0);
  EXPECT_EQ(sunk, 0);
  EXPECT_EQ(p.replayed(), 3);
  EXPECT_EQ(p.computed(), 0);
  EXPECT_FALSE(p.diverged());
  ASSERT_EQ(p.sequence().size(), 3u);
  EXPECT_EQ(p.sequence()[0].values.f, 123.5);
}

TEST(ReplayProblemDirect, AfterTheRecordEverythingIsComputed) {
  // Reference: header, "computes after the record"; the sink sees only those, indexed after it.
  const std::vector<RecordedEvaluation> rec = Record({{{1, 2}, true}});
  FunctionProblem inner = Simple();
  std::vector<RecordedEvaluation> sunk;
  ReplayProblem p(inner, "run", rec, [&](const RecordedEvaluation& r) { sunk.push_back(r); });
  Evaluation e;
  Call(p, {1, 2}, true, &e);
  EXPECT_TRUE(Call(p, {3, 1}, false, &e).ok());
  EXPECT_EQ(e.f, 12.0);
  EXPECT_EQ(inner.calls, 1);
  ASSERT_EQ(sunk.size(), 1u);
  EXPECT_EQ(sunk[0].index, 1);
  EXPECT_EQ(sunk[0].run, "run");
  EXPECT_EQ(sunk[0].x, Eigen::Vector2d(3, 1));
  EXPECT_EQ(sunk[0].values.f, 12.0);
  EXPECT_FALSE(p.diverged());  // running past the end of the record is not a divergence
  EXPECT_EQ(p.replayed(), 1);
  EXPECT_EQ(p.computed(), 1);
}

TEST(ReplayProblemDirect, ADifferentGradientRequestIsADifferentPoint) {
  // Reference: header, "bitwise equal x and the same gradient request".
  const std::vector<RecordedEvaluation> rec = Record({{{1, 2}, true}});
  FunctionProblem inner = Simple();
  ReplayProblem p(inner, "run", rec, nullptr);  // no sink: allowed
  Evaluation e;
  EXPECT_TRUE(Call(p, {1, 2}, false, &e).ok());
  EXPECT_TRUE(p.diverged());
  EXPECT_EQ(p.replayed(), 0);
  EXPECT_EQ(inner.calls, 1);
}

TEST(ReplayProblemDirect, AfterADivergenceLaterMatchingPointsAreComputedToo) {
  // Reference: header, "a point that differs ... ends the replay: everything after it is computed",
  // even a point that equals its recorded counterpart again.
  const std::vector<RecordedEvaluation> rec = Record({{{1, 2}, false}, {{2, 2}, false}, {{3, 2}, false}});
  FunctionProblem inner = Simple();
  int sunk = 0;
  ReplayProblem p(inner, "run", rec, [&](const RecordedEvaluation&) { ++sunk; });
  Evaluation e;
  Call(p, {1, 2}, false, &e);  // replayed
  Call(p, {2, 5}, false, &e);  // differs: diverges
  Call(p, {3, 2}, false, &e);  // would match rec[2], computed anyway
  EXPECT_TRUE(p.diverged());
  EXPECT_EQ(p.replayed(), 1);
  EXPECT_EQ(p.computed(), 2);
  EXPECT_EQ(inner.calls, 2);
  EXPECT_EQ(sunk, 2);
  ASSERT_EQ(p.sequence().size(), 3u);
  EXPECT_EQ(p.sequence()[2].index, 2);
}

TEST(ReplayProblemDirect, AChangedConstraintCountIsADifferentProblem) {
  // A record with another number of constraints (the case's constraints changed) is not replayed.
  std::vector<RecordedEvaluation> rec = Record({{{1, 2}, false}});
  rec[0].values.g = Eigen::VectorXd::Zero(2);
  FunctionProblem inner = Simple();
  ReplayProblem p(inner, "run", rec, nullptr);
  Evaluation e;
  EXPECT_TRUE(Call(p, {1, 2}, false, &e).ok());
  EXPECT_TRUE(p.diverged());
  EXPECT_EQ(inner.calls, 1);
  EXPECT_EQ(e.g.size(), 1);
  EXPECT_EQ(e.f, 7.0);
}

TEST(ReplayProblemDirect, TheInterfaceIsTheInnerProblems) {
  // Variables and constraint names are forwarded unchanged (the drivers see the same problem).
  FunctionProblem inner = test::Hs71();
  ReplayProblem p(inner, "r", {}, nullptr);
  ASSERT_EQ(p.Variables().size(), 4u);
  EXPECT_EQ(p.Variables()[2].name, "x3");
  EXPECT_EQ(p.Variables()[1].start, 5.0);
  EXPECT_EQ(p.InequalityNames(), (std::vector<std::string>{"product"}));
  EXPECT_EQ(p.EqualityNames(), (std::vector<std::string>{"sum_of_squares"}));
}

}  // namespace
}  // namespace hf

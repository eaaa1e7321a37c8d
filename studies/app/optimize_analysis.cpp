#include "studies/app/optimize_analysis.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "optimizer/core/optimize.hpp"
#include "optimizer/propeller/propeller_problem.hpp"
#include "optimizer/core/replay_problem.hpp"
#include "parametrization/core/finite_output.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/app/optimize_history.hpp"
#include "studies/app/optimize_outputs.hpp"
#include "studies/app/optimize_report.hpp"
#include "studies/app/optimize_setup.hpp"
#include "studies/app/structural_model.hpp"
#include "studies/config/load.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

// --- Ctrl-C ---------------------------------------------------------------------------------------

std::atomic<bool> g_interrupt{false};
/// First Ctrl-C: stop after the evaluation under way and write what the run has (the flag). A second
/// one: the default action (terminate now). signal() and raise() are async-signal-safe.
extern "C" void OnInterrupt(int) {
  if (g_interrupt.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

/// Installs the SIGINT handler for the lifetime of the object (restores the previous one).
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupt.store(false);
    previous_ = std::signal(SIGINT, OnInterrupt);
  }
  ~InterruptGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
};

// --- history and resume ---------------------------------------------------------------------------

/// The history files of the run in ctx.out_dir: with --resume, the recorded evaluations (torn last
/// lines dropped) go to `recorded`; otherwise the files of an earlier run are removed. Returns an
/// invalid_input status when there is nothing to resume.
Status OpenHistory(AnalysisContext& ctx, const PropellerProblem& problem, const ProblemDefinition& def, HistoryFiles* hist,
                   std::map<std::string, std::vector<RecordedEvaluation>>* recorded) {
  hist->csv = ctx.out_dir / "history.csv";
  hist->jsonl = ctx.out_dir / "evaluations.jsonl";
  for (const DesignVariable& v : def.variables) hist->variables.push_back(v.name);
  for (const FrequencyWindow& w : problem.windows()) hist->tracked_modes.push_back(w.mode);
  hist->tolerance = ctx.config.optimize.driver_options.constraint_tolerance;
  if (ctx.resume) {
    if (!std::filesystem::exists(hist->jsonl))
      return Status::Make(StatusCode::kInvalidInput, "--resume: " + hist->jsonl.string() + " does not exist: nothing to resume");
    hist->DropTornLines(ctx.out);
    int count = 0;
    *recorded = ReadRecords(hist->jsonl, def, &count);
    ctx.out << "  resume      : " << count << " recorded evaluations in " << hist->jsonl.string() << "\n";
  } else {
    std::filesystem::remove(hist->jsonl);
    std::filesystem::remove(hist->csv);
  }
  hist->WriteHeaderIfNew(ctx.config.name);
  return Status::Ok();
}

// --- driver runs ------------------------------------------------------------------------------------

/// What the driver runs leave: each result, their records for summary.json, the evaluations
/// replayed from a previous run and those computed.
struct DriverRuns {
  std::vector<DriverResult> results;
  Json runs = Json::array();
  int replayed = 0, computed = 0;
};

/// The progress line of one evaluation on a terminal.
void PrintProgress(const std::string& name, const RecordedEvaluation& r, const PropellerEvaluationRecord& last,
                   const PropellerProblem& problem, const ProblemDefinition& def) {
  const Violation v = r.status.ok() ? ConstraintViolation(r.values, def) : Violation{NAN, ""};
  std::printf("  %-15s %3d%s f %.6f  violation %.2e  K_T %.5f  %s%.2f s\n", name.c_str(), r.index, r.with_gradients ? "g" : " ",
              r.values.f, v.max, last.point.kt,
              last.tracked.empty() || !r.status.ok() ? "" : ("f" + std::to_string(problem.windows()[0].mode) + " " +
                                                              Fmt(last.point.frequencies_hz[last.tracked[0]], 5) + " Hz  ").c_str(),
              r.seconds);
  std::fflush(stdout);
}

/// Runs the case's driver and its compare_driver (if any) from the start, each through a
/// ReplayProblem that replays the recorded evaluations and records the new ones in `hist`.
Status RunDrivers(AnalysisContext& ctx, PropellerProblem& problem, const ProblemDefinition& def, const HistoryFiles& hist,
                  std::map<std::string, std::vector<RecordedEvaluation>>& recorded, DriverRuns* out) {
  const RunConfig& c = ctx.config;
  const bool tty = isatty(fileno(stdout)) != 0;
  PropellerEvaluationRecord last;
  problem.SetObserver([&](const PropellerEvaluationRecord& r) { last = r; });
  const DriverOptions dopt = MakeDriverOptions(c.optimize, &g_interrupt);
  std::vector<std::string> drivers = {c.optimize.driver};
  if (!c.optimize.compare_driver.empty() && c.optimize.compare_driver != c.optimize.driver) drivers.push_back(c.optimize.compare_driver);
  for (const std::string& name : drivers) {
    const auto t0 = std::chrono::steady_clock::now();
    ReplayProblem replay(problem, name, recorded[name], [&](const RecordedEvaluation& r) {
      hist.Append(r, last, def);
      if (tty) PrintProgress(name, r, last, problem, def);
    });
    DriverResult r;
    try {
      r = WithCaseKeys(DriverCaseKeys(c.optimize, name), [&] { return Optimize(replay, name, dopt); });
    } catch (const InputError& e) {
      return Status::Make(StatusCode::kInvalidInput, LocateInputError(c, e).what());
    }
    out->replayed += replay.replayed();
    out->computed += replay.computed();
    ctx.out << "  " << r.BriefReport() << " (" << Fmt(Seconds(t0), 4) << " s"
            << (replay.replayed() ? ", " + std::to_string(replay.replayed()) + " replayed" : "") << ")\n";
    if (r.has_best_feasible && r.best_feasible_f < r.f)
      ctx.out << "                best feasible point of the run (hydroflex's tolerance " << Fmt(dopt.constraint_tolerance, 3)
              << "): f = " << Fmt(r.best_feasible_f, 10) << "\n";
    out->runs.push_back(RunJson(name, r, replay, Seconds(t0)));
    out->results.push_back(r);
    if (r.status.code == StatusCode::kInterrupted) break;
  }
  problem.SetObserver(nullptr);
  return Status::Ok();
}

/// The final design: the best feasible point of the first run (hydroflex's feasibility tolerance).
/// NLopt returns the best point feasible to its own, tighter tolerance, which can be an early
/// iterate when SLSQP converges with a violation of 1e-7.
FinalDesign ChooseFinalDesign(const PropellerProblem& problem, const DriverResult& main) {
  FinalDesign fin;
  fin.x = main.x;
  fin.which = "final point of " + main.driver;
  if (main.has_best_feasible && (!main.feasible || main.best_feasible_f < main.f)) {
    fin.x = main.best_feasible_x;
    fin.which = "best feasible point of " + main.driver + (main.feasible ? " (below the driver's final f)" : " (its final point is infeasible)");
  }
  DesignRequest req;
  req.modes = true;
  req.keep_meshes = true;
  fin.point = EvaluateDesign(problem.setup().design, fin.x, req);
  return fin;
}

}  // namespace

Status OptimizeAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const auto t_start = std::chrono::steady_clock::now();
  std::unique_ptr<PropellerProblem> problem;
  try {
    PropellerProblemSetup start = MakeProblemSetup(c);  // its own errors name the case keys
    problem = WithCaseKeys(ProblemCaseKeys(), [&] { return std::make_unique<PropellerProblem>(std::move(start)); });
  } catch (const InputError& e) {
    return Status::Make(StatusCode::kInvalidInput, LocateInputError(c, e).what());
  } catch (const Error& e) {
    return Status::Make(StatusCode::kFailure, e.what());
  }
  const PropellerProblemSetup& setup = problem->setup();
  const ProblemDefinition def =
      WithCaseKeys(DriverCaseKeys(c.optimize, c.optimize.driver), [&] { return ValidateProblem(*problem); });
  Json o = ProblemJson(c, *problem, def);
  ReportStart(ctx.out, c, *problem, def);

  HistoryFiles hist;
  std::map<std::string, std::vector<RecordedEvaluation>> recorded;
  if (Status st = OpenHistory(ctx, *problem, def, &hist, &recorded); !st.ok()) return st;
  InterruptGuard guard;
  DriverRuns runs;
  if (Status st = RunDrivers(ctx, *problem, def, hist, recorded, &runs); !st.ok()) return st;
  o["runs"] = runs.runs;
  const std::vector<DriverResult>& results = runs.results;
  if (results.size() == 2 && results[0].has_best_feasible && results[1].has_best_feasible)
    o["driver_agreement"] = DriverAgreementJson(results[0], results[1], def);

  const DriverResult& main = results.front();
  const FinalDesign fin = ChooseFinalDesign(*problem, main);
  if (!fin.point.status.ok()) return Status::Make(fin.point.status.code, "optimised design: " + fin.point.status.message);
  AddFinalJson(o, *problem, def, fin, hist.jsonl, main.driver);
  ReportStages(ctx.out, o);
  o["evaluations_computed"] = runs.computed;
  o["evaluations_replayed"] = runs.replayed;

  const Json note = {{"objective", ToName(c.optimize.problem.objective)},
                     {"objective_ratio", problem->Functional(fin.point, setup.objective) / problem->objective_reference()},
                     {"x", VectorJson(fin.x)}};
  const bool plotted = WriteOptimizationFiles(ctx, *problem, fin.point, fin.x, note);
  o["seconds"] = Seconds(t_start);
  ctx.summary["optimize"] = o;
  ReportResult(ctx, *problem, fin, o, plotted, main.status);
  return main.status;
}

}  // namespace hf

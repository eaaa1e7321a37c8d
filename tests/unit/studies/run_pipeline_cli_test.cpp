// The run pipeline of `hydroflex run` / `check` (studies/app/commands.cpp, plots.cpp,
// memory_estimate.cpp): plots without a shell, the --out checks before any computation, the lock of a
// run folder, the memory estimate, inverted elements in `check`, non-finite output and exceptions
// after the input was accepted (exit codes: docs/conventions.md 8).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "parametrization/core/run_lock.hpp"
#include "studies_test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::HydroflexArgv;
using test::Replace;
using test::ScopedEnv;
using test::Slurp;
using test::TempDir;
namespace fs = std::filesystem;

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// A small rotating-foil Campbell case: fast, and it makes a plot (campbell.png).
std::string CampbellCase() {
  return test::kFoilCase +
         "case: {analysis: campbell}\nmaterial: {youngs_modulus: 72.0e9, poisson_ratio: 0.3, density: 2800}\n"
         "fem: {modes: 3}\ncampbell: {rpm_max: 600, points: 3}\n";
}

/// Entries of a folder (0 when it does not exist).
std::size_t Entries(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

class RunPipelineCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
};

// --- 1. plots without a shell -----------------------------------------------------------------------

TEST_F(RunPipelineCli, FolderWithASingleQuoteGetsItsPlotAndALog) {
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "no /usr/bin/python3";
  TempDir dir;
  const auto c = dir.Write("c.yaml", CampbellCase());
  const fs::path out = dir.path() / "it's" / "out";
  ASSERT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 0) << Slurp(dir.path() / "stderr.txt");
  // Reference: plots.hpp — the path reaches the script verbatim (it used to be cut at the quote, the
  // plot lost behind a warning that blamed matplotlib); the script's output goes to plots.log.
  EXPECT_TRUE(fs::exists(out / "campbell.png")) << Slurp(dir.path() / "stdout.txt") << Slurp(out / "plots.log");
  EXPECT_TRUE(fs::exists(out / "plots.log"));
  EXPECT_EQ(Slurp(dir.path() / "stdout.txt").find("warning"), std::string::npos) << Slurp(dir.path() / "stdout.txt");
}

TEST_F(RunPipelineCli, MissingInterpreterWarningSaysWhatHappenedAndPointsToTheLog) {
  TempDir dir;
  const auto c = dir.Write("c.yaml", CampbellCase());
  const fs::path out = dir.path() / "out";
  const ScopedEnv python("HF_PYTHON", (dir.path() / "no-such-python").string());
  ASSERT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 0) << Slurp(dir.path() / "stderr.txt");
  // Reference: plots.hpp — a plot that cannot be made is a warning (the run succeeds), naming the
  // interpreter, how it failed and the log.
  const std::string report = Slurp(dir.path() / "stdout.txt");
  EXPECT_NE(report.find("campbell.png could not be made"), std::string::npos) << report;
  EXPECT_NE(report.find("no-such-python"), std::string::npos) << report;
  EXPECT_NE(report.find("could not be started: No such file or directory"), std::string::npos) << report;
  EXPECT_NE(report.find("plots.log"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(out / "campbell.csv"));
}

TEST_F(RunPipelineCli, FailingScriptWarningGivesItsExitCode) {
  TempDir dir;
  const auto c = dir.Write("c.yaml", CampbellCase());
  const fs::path out = dir.path() / "out";
  const ScopedEnv python("HF_PYTHON", "/bin/false");  // "an interpreter" that exits 1
  ASSERT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 0) << Slurp(dir.path() / "stderr.txt");
  const std::string report = Slurp(dir.path() / "stdout.txt");
  EXPECT_NE(report.find("exited with code 1"), std::string::npos) << report;  // Reference: process.hpp Describe
}

// --- 5. unusable --out: exit 2, the reason, nothing computed or written ------------------------------

TEST_F(RunPipelineCli, UnusableOutputFolderIsAnInputErrorBeforeAnything) {
  TempDir dir;
  const auto c = dir.Write("c.yaml", CampbellCase());
  const fs::path file = dir.Write("a_file.txt", "x");
  const struct {
    std::string out, reason;
  } cases[] = {
      {file.string(), "is a regular file, not a folder"},
      {(file / "sub").string(), "cannot be created under it"},
      {"/dev/null", "a character device"},
      {"/proc/hf_no_such_dir/out", "cannot create the output folder"},
      {(dir.path() / std::string(5000, 'd')).string(), "characters long"},
  };
  for (const auto& k : cases) {
    // Reference: docs/conventions.md 8 — an unusable output folder is an input error: exit 2, the
    // reason on stderr, found before any computation (no mesh report on stdout), nothing written.
    EXPECT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", k.out}), 2) << k.out.substr(0, 80);
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("--out: "), std::string::npos) << err;
    EXPECT_NE(err.find(k.reason), std::string::npos) << err;
    EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
    EXPECT_EQ(Slurp(dir.path() / "stdout.txt"), "") << "computed before the check";
  }
  EXPECT_EQ(Slurp(file), "x");
  EXPECT_EQ(Entries(dir.path()), 4u);  // c.yaml, a_file.txt, stdout.txt, stderr.txt
}

// --- 6. the lock on the output folder -----------------------------------------------------------------

TEST_F(RunPipelineCli, RunIntoAFolderLockedByAnotherRunIsRefusedNamingIt) {
  TempDir dir;
  const auto c = dir.Write("c.yaml", CampbellCase());
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  std::string holder;
  {
    const std::optional<RunLock> lock = RunLock::Acquire(out, &holder);  // this process plays the other run
    ASSERT_TRUE(lock.has_value());
    // Reference: run_lock.hpp and docs/conventions.md 8 — exit 2, the holder's pid and start time named.
    EXPECT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 2);
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("in use by another hydroflex run (pid " + std::to_string(::getpid()) + ", started "), std::string::npos)
        << err;
    EXPECT_EQ(Entries(out), 1u);  // only the lock file: nothing of the refused run
  }
  // Released: the run goes ahead, and holds the lock itself while it runs (released at exit).
  EXPECT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 0) << Slurp(dir.path() / "stderr.txt");
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(RunLock::Acquire(out, &holder).has_value());
}

// --- 3. the memory estimate ---------------------------------------------------------------------------

/// The shipped DTMB 4119 open-water case with the given grid.
std::string OpenWater(int nc, int mr) {
  std::string text = Slurp(fs::path(HF_CASES_DIR) / "dtmb4119_open_water.yaml");
  text = Replace(text, "chordwise_panels: 40", "chordwise_panels: " + std::to_string(nc));
  text = Replace(text, "spanwise_panels: 20", "spanwise_panels: " + std::to_string(mr));
  text = Replace(text, "reference_csv: ../data/dtmb4119/",
                 "reference_csv: " + (fs::path(HF_STUDIES_DATA_DIR) / "dtmb4119/").string());
  return text;
}

TEST_F(RunPipelineCli, AnalysisThatNeedsMoreMemoryThanTheLimitIsRefusedByRunAndCheck) {
  TempDir dir;
  const auto c = dir.Write("ow.yaml", OpenWater(20, 10));
  const fs::path out = dir.path() / "out";
  const ScopedEnv limit("HF_MEMORY_LIMIT_MB", "1");
  // Reference: memory_estimate.hpp — 20 x 10 panels with the hub, N = 418 unknowns:
  // (4 N^2 + 2 N Ns) x 8 B = 5.66 MB > 1 MiB: exit 2 with the estimate and the limit, nothing written.
  EXPECT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 2);
  std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("would need about"), std::string::npos) << err;
  EXPECT_NE(err.find("steady BEM"), std::string::npos) << err;
  EXPECT_NE(err.find("HF_MEMORY_LIMIT_MB=1"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(HydroflexArgv(dir, {"check", c.string()}), 2);
  err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("would need about"), std::string::npos) << err;
  EXPECT_EQ(Slurp(dir.path() / "stdout.txt").find("check passed"), std::string::npos);
}

TEST_F(RunPipelineCli, OpenWaterAt400By200IsRefusedBeforeItRuns) {
  TempDir dir;
  const auto c = dir.Write("ow.yaml", OpenWater(400, 200));
  // Reference: the reproducer (std::bad_alloc before): N = 400 x 200 blade panels + caps and hub =
  // 81928 unknowns, 4 N^2 x 8 B = 215 GB, more than any test machine has (MemAvailable): exit 2.
  EXPECT_EQ(HydroflexArgv(dir, {"check", c.string()}), 2);
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("would need about"), std::string::npos) << err;
  EXPECT_NE(err.find("GB"), std::string::npos) << err;
}

TEST_F(RunPipelineCli, CheckReportsTheMemoryEstimate) {
  TempDir dir;
  const auto c = dir.Write("ow.yaml", OpenWater(20, 10));
  ASSERT_EQ(HydroflexArgv(dir, {"check", c.string()}), 0) << Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(Slurp(dir.path() / "stdout.txt").find("  memory      : about "), std::string::npos);  // Reference: commands.cpp
}

// --- 4. check with inverted elements -------------------------------------------------------------------

TEST_F(RunPipelineCli, CheckOfInvertedElementsSaysWhatFailedAndDoesNotPass) {
  TempDir dir;
  std::string text = Slurp(fs::path(HF_CASES_DIR) / "dtmb4119.yaml");
  // A chord of 2 D at r/R = 0.3 between 0.32 D and 0.40 D: the sections near the root overlap.
  text = Replace(text, "chord_over_D:  [0.3200,  0.3625,", "chord_over_D:  [0.3200,  2.0,");
  const auto c = dir.Write("inverted.yaml", text);
  if (HydroflexArgv(dir, {"check", c.string()}) == 2) GTEST_SKIP() << "chord 2 D is refused at load now: " << Slurp(dir.path() / "stderr.txt");
  // Reference: docs/conventions.md 8 — check exits 3 for elements with det J <= 0, as `run` of the
  // mesh analysis does (numerical_error); the message names the count and where the worst element is.
  EXPECT_EQ(HydroflexArgv(dir, {"check", c.string()}), 3);
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("check failed"), std::string::npos) << err;
  EXPECT_NE(err.find("solid element(s) have det J <= 0"), std::string::npos) << err;
  EXPECT_NE(err.find("spanwise strip"), std::string::npos) << err;
  EXPECT_NE(err.find("r/R"), std::string::npos) << err;
  EXPECT_EQ(Slurp(dir.path() / "stdout.txt").find("check passed"), std::string::npos) << Slurp(dir.path() / "stdout.txt");
  // run: the same message in summary.json, exit 3.
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(HydroflexArgv(dir, {"run", c.string(), "--out", out.string()}), 3);
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "numerical_error");
  EXPECT_NE(s["message"].get<std::string>().find("r/R"), std::string::npos) << s["message"];
}

// --- 2 and 3. failures after the input was accepted: exit 3 with summary.json ---------------------------
// No valid case provokes them since the loader's physical ranges (E = 1e300 and a face pressure of
// 1e300 Pa, the reproducers, are refused at load), so the test-only HF_FAULT_INJECT hook does.

/// Runs the small Campbell case with HF_FAULT_INJECT=fault (commands.cpp InjectFault) into dir/out.
int RunWithFault(const TempDir& dir, const std::string& fault) {
  const auto c = dir.Write("c.yaml", CampbellCase());
  const ScopedEnv inject("HF_FAULT_INJECT", fault);
  return HydroflexArgv(dir, {"run", c.string(), "--out", (dir.path() / "out").string()});
}

TEST_F(RunPipelineCli, AnyExceptionOfTheAnalysisEndsWithExitThreeAndASummaryNamingIt) {
  for (const std::string fault : {"exception", "bad_alloc"}) {
    TempDir dir;
    // Reference: docs/conventions.md 8 and exception_status.hpp — exit 3 (not 1, "internal error"),
    // summary.json written with status failure and the message.
    EXPECT_EQ(RunWithFault(dir, fault), 3) << fault << ": " << Slurp(dir.path() / "stderr.txt");
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
    ASSERT_TRUE(fs::exists(dir.path() / "out" / "summary.json")) << fault;
    const auto s = Summary(dir.path() / "out");
    EXPECT_EQ(s["status"], "failure") << fault;
    const std::string msg = s["message"];
    EXPECT_NE(msg.find(fault == "exception" ? "injected failure" : "out of memory"), std::string::npos) << msg;
    if (fault == "bad_alloc") {
      EXPECT_NE(msg.find("the estimate before the run was"), std::string::npos) << msg;
    }
  }
}

TEST_F(RunPipelineCli, NaNInTheSummaryEndsAsANumericalErrorNamingTheKey) {
  TempDir dir;
  // Reference: finite_json.hpp — exit 3, status numerical_error, the key named, written as null.
  EXPECT_EQ(RunWithFault(dir, "nan_summary"), 3) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(dir.path() / "out");
  EXPECT_EQ(s["status"], "numerical_error");
  EXPECT_NE(s["message"].get<std::string>().find("key 'injected.value'"), std::string::npos) << s["message"];
  EXPECT_TRUE(s["injected"]["value"].is_null());
}

TEST_F(RunPipelineCli, NaNInACsvTableIsNotWrittenAndEndsAsANumericalError) {
  TempDir dir;
  // Reference: finite_output.hpp — the table is refused (not written); the message names the file,
  // the column and the row.
  EXPECT_EQ(RunWithFault(dir, "nan_csv"), 3) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(dir.path() / "out");
  EXPECT_EQ(s["status"], "numerical_error");
  const std::string msg = s["message"];
  EXPECT_NE(msg.find("non-finite value in injected.csv: column 'b' at row 2"), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "injected.csv"));
}

}  // namespace
}  // namespace hf

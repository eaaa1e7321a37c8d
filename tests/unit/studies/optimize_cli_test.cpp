// `hydroflex run` of `analysis: optimize` (studies/app/optimize_analysis.hpp, commands.hpp): a small
// frequency-avoidance run stopped by max_evaluations leaves its documented files, its best design is
// a valid case, and `--resume` replays the recorded evaluations (and continues after a partial
// record); resuming without a run, or with a changed case, is an input error (exit 2).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "studies/config/load.hpp"
#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::Replace;
using test::Slurp;
using test::TempDir;
namespace fs = std::filesystem;

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// studies/frequency_avoidance.yaml made small: 20 x 10 panels, 4 modes, mode 1 tracked, one
/// variable (thickness scale), 3 evaluations, no compare driver, no VTU files (~6 s per run).
std::string SmallOptimizeCase() {
  std::string t = Slurp(fs::path(HF_CASES_DIR).parent_path() / "frequency_avoidance.yaml");
  t = Replace(t, "chordwise_panels: 40", "chordwise_panels: 20");
  t = Replace(t, "spanwise_panels: 20", "spanwise_panels: 10");
  t = Replace(t, "fem:\n  modes: 6", "fem:\n  modes: 4");
  t = Replace(t, "  compare_driver: ipopt\n", "");
  t = Replace(t, "max_evaluations: 40", "max_evaluations: 3");
  t = Replace(t, "    modes: [1, 2, 3]", "    modes: [1]");
  t = Replace(t, "    - {name: thickness_root, quantity: thickness, index: 0, mode: scale, lower: 0.7, upper: 1.6}\n", "");
  t = Replace(t, "    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}\n", "");
  return t + "output:\n  vtu: false\n";
}

/// Lines of a text file.
std::vector<std::string> Lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void WriteLines(const fs::path& p, const std::vector<std::string>& lines) {
  std::ofstream out(p);
  for (const std::string& l : lines) out << l << "\n";
}

/// history.csv: the '#' comment lines, the header, then data rows.
struct History {
  std::vector<std::string> comments, rows;
  std::string header;
};
History ReadHistory(const fs::path& p) {
  History h;
  for (const std::string& l : Lines(p)) {
    if (!l.empty() && l[0] == '#') h.comments.push_back(l);
    else if (h.header.empty()) h.header = l;
    else if (!l.empty()) h.rows.push_back(l);
  }
  return h;
}

/// Cells of one CSV row.
std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> c;
  std::stringstream s(row);
  for (std::string x; std::getline(s, x, ',');) c.push_back(x);
  return c;
}

/// The exit code the summary's status implies (commands.hpp): ok 0, invalid_input 2, interrupted
/// 130, any other numerical status 3.
int ExpectedExit(const std::string& status) {
  if (status == "ok") return 0;
  if (status == "invalid_input") return 2;
  if (status == "interrupted") return 130;
  return 3;
}

class OptimizeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
    // One OpenMP thread in the hydroflex processes (ctest sets the same): with more, the FEM load
    // vector is summed over threads in completion order (Assembler::AssembleVector), the evaluations
    // differ in the last bits from run to run, and a resumed run could not be compared exactly.
    const char* prev = std::getenv("OMP_NUM_THREADS");
    had_threads_ = prev != nullptr;
    if (prev) threads_ = prev;
    ::setenv("OMP_NUM_THREADS", "1", 1);
  }
  void TearDown() override {
    if (had_threads_) {
      ::setenv("OMP_NUM_THREADS", threads_.c_str(), 1);
    } else {
      ::unsetenv("OMP_NUM_THREADS");
    }
  }
  bool had_threads_ = false;
  std::string threads_;
  static std::string Run(const fs::path& c, const fs::path& out, bool resume = false) {
    return "run '" + c.string() + "' --out '" + out.string() + "'" + (resume ? " --resume" : "");
  }
};

TEST_F(OptimizeCli, RunWritesItsFilesAndResumeReplaysTheRecord) {
  // Reference: optimize_analysis.hpp (the files of a run), commands.hpp (exit codes), replay_problem.hpp
  // (a resumed run replays bitwise: the same points and result, so x and f are compared exactly).
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", SmallOptimizeCase());
  const fs::path out = dir.path() / "out";

  // --- the run -----------------------------------------------------------------------------------
  const int rc = Hydroflex(dir, Run(c, out));
  ASSERT_TRUE(fs::exists(out / "summary.json")) << Slurp(dir.path() / "stderr.txt");
  const nlohmann::json s = Summary(out);
  const std::string status = s["status"];
  // Stopped by max_evaluations (not_converged, exit 3) or converged within 3 evaluations (exit 0).
  EXPECT_TRUE(status == "ok" || status == "not_converged") << status << ": " << s["message"];
  EXPECT_EQ(rc, ExpectedExit(status)) << Slurp(dir.path() / "stderr.txt");
  EXPECT_EQ(s["analysis"], "optimize");
  ASSERT_TRUE(s.contains("optimize"));
  const nlohmann::json& o = s["optimize"];
  for (const char* key : {"runs", "start", "final", "separation_final", "evaluations_computed", "evaluations_replayed"})
    EXPECT_TRUE(o.contains(key)) << key;
  ASSERT_EQ(o["runs"].size(), 1u);  // no compare_driver
  const nlohmann::json& run = o["runs"][0];
  EXPECT_EQ(run["driver"], "nlopt:LD_SLSQP");
  EXPECT_EQ(run["status"], status);
  const int n = run["evaluations"];
  EXPECT_GE(n, 1);
  // NLopt's maxeval counts objective calls (3); Driver::Minimize may add one final-point evaluation.
  EXPECT_LE(n, 4);
  EXPECT_EQ(o["evaluations_computed"], n);
  EXPECT_EQ(o["evaluations_replayed"], 0);
  EXPECT_EQ(run["replayed_evaluations"], 0);
  // Separation of every computed mode (4) from the excitations, for the final design.
  ASSERT_EQ(o["separation_final"].size(), 4u);
  EXPECT_EQ(o["separation_final"][0]["mode"], 1);
  EXPECT_TRUE(o["separation_final"][0].contains("separation"));
  EXPECT_EQ(o["start"]["x"], nlohmann::json::array({1.0}));
  EXPECT_EQ(o["final"]["x"].size(), 1u);

  // history.csv: comment lines, the header with the variable and the tracked mode, one row per evaluation.
  const History h = ReadHistory(out / "history.csv");
  EXPECT_EQ(h.header.rfind("run,index,gradients,status,seconds,thickness,f,max_violation,grad_norm,KT,mass_kg,ks,max_stress_pa,f1_hz", 0), 0u)
      << h.header;
  ASSERT_EQ(h.rows.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::vector<std::string> cells = Cells(h.rows[i]);
    ASSERT_GE(cells.size(), 6u);
    EXPECT_EQ(cells[0], "nlopt:LD_SLSQP");
    EXPECT_EQ(cells[1], std::to_string(i));
    EXPECT_EQ(cells[2], "1");  // SLSQP asks for gradients at every point
    EXPECT_EQ(cells[3], "ok");
  }
  EXPECT_EQ(Cells(h.rows[0])[5], "1");  // the start: thickness scale 1
  // evaluations.jsonl: the same evaluations, lossless.
  const std::vector<std::string> jsonl = Lines(out / "evaluations.jsonl");
  ASSERT_EQ(jsonl.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const nlohmann::json j = nlohmann::json::parse(jsonl[i]);
    EXPECT_EQ(j["index"], i);
    EXPECT_EQ(j["run"], "nlopt:LD_SLSQP");
    EXPECT_TRUE(j.contains("grad_f"));
  }
  // The other documented files (no VTU: output.vtu false).
  for (const char* f : {"config.resolved.yaml", "best_design.yaml", "campbell.csv", "distributions.csv", "stress_start.csv",
                        "stress_final.csv"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "solid_final.vtu"));
  const test::CsvTable campbell = test::ReadCsv(out / "campbell.csv");
  EXPECT_EQ(campbell.rows.size(), 7u);  // 6 speeds 0.25 .. 1.2 rpm_max and the design rpm
  EXPECT_GE(campbell.Column("final_f4_hz"), 0);
  const test::CsvTable dist = test::ReadCsv(out / "distributions.csv");
  EXPECT_EQ(dist.rows.size(), 10u);  // the 10 stations of DTMB 4119
  for (const char* f : {"stress_start.csv", "stress_final.csv"}) {
    const std::vector<double> st = test::ReadCsv(out / f).Numbers("stress_pa");
    EXPECT_FALSE(st.empty()) << f;
    for (double v : st) EXPECT_GE(v, 0.0) << f;
  }

  // best_design.yaml is a valid case, and carries the final design: thickness = x_final t0 at each
  // station (numbers written with round-trip precision: equal to 1 ulp).
  EXPECT_EQ(Hydroflex(dir, "check '" + (out / "best_design.yaml").string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  {
    const RunConfig best = LoadRunConfig(out / "best_design.yaml");
    const RunConfig start = LoadRunConfig(c);
    EXPECT_EQ(best.analysis, "hydroelastic");
    const double x = o["final"]["x"][0];
    const std::vector<double>& t0 = start.propeller->thickness.values();
    const std::vector<double>& t1 = best.propeller->thickness.values();
    ASSERT_EQ(t1.size(), t0.size());
    for (std::size_t k = 0; k < t0.size(); ++k) EXPECT_DOUBLE_EQ(t1[k], x * t0[k]) << k;
    EXPECT_EQ(best.propeller->pitch.values(), start.propeller->pitch.values());
  }

  // --- resume of an interrupted run (a copy with the record cut after the first evaluation) --------
  const fs::path cut = dir.path() / "cut";
  fs::copy(out, cut, fs::copy_options::recursive);
  WriteLines(cut / "evaluations.jsonl", {jsonl[0]});
  {
    std::vector<std::string> lines = h.comments;
    lines.push_back(h.header);
    lines.push_back(h.rows[0]);
    WriteLines(cut / "history.csv", lines);
  }
  const int rc_cut = Hydroflex(dir, Run(c, cut, true));
  const nlohmann::json sc = Summary(cut);
  EXPECT_EQ(rc_cut, rc) << Slurp(dir.path() / "stderr.txt");
  EXPECT_EQ(sc["status"], status);
  EXPECT_EQ(sc["optimize"]["evaluations_replayed"], 1);
  EXPECT_EQ(sc["optimize"]["evaluations_computed"], n - 1);  // the run continues where it stopped
  EXPECT_EQ(sc["optimize"]["runs"][0]["replay_diverged"], false);
  EXPECT_EQ(sc["optimize"]["final"]["x"], o["final"]["x"]);
  EXPECT_EQ(sc["optimize"]["runs"][0]["f"], run["f"]);
  const History hc = ReadHistory(cut / "history.csv");
  ASSERT_EQ(hc.rows.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(hc.rows[0], h.rows[0]);  // the earlier row is kept as it was
  for (int i = 1; i < n; ++i) {
    const std::vector<std::string> a = Cells(hc.rows[i]), b = Cells(h.rows[i]);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      if (k != 4) {  // all but the wall time
        EXPECT_EQ(a[k], b[k]) << "row " << i << ", column " << k;
      }
  }

  // --- resume of the complete run: everything replayed ---------------------------------------------
  const std::string history_before = Slurp(out / "history.csv");
  const int rc_resume = Hydroflex(dir, Run(c, out, true));
  const nlohmann::json sr = Summary(out);
  EXPECT_EQ(rc_resume, rc) << Slurp(dir.path() / "stderr.txt");
  EXPECT_EQ(sr["status"], status);
  EXPECT_EQ(sr["optimize"]["evaluations_replayed"], n);
  EXPECT_EQ(sr["optimize"]["evaluations_computed"], 0);
  EXPECT_EQ(sr["optimize"]["runs"][0]["replayed_evaluations"], n);
  EXPECT_EQ(sr["optimize"]["runs"][0]["evaluations"], n);
  EXPECT_EQ(sr["optimize"]["final"]["x"], o["final"]["x"]);
  EXPECT_EQ(Slurp(out / "history.csv"), history_before);  // its rows kept, nothing appended
  EXPECT_EQ(Lines(out / "evaluations.jsonl"), jsonl);

  // --- resume after editing the case: refused, nothing written ---------------------------------------
  const std::string summary_before = Slurp(out / "summary.json");
  const fs::path edited = dir.Write("case.yaml", Replace(SmallOptimizeCase(), "max_evaluations: 3", "max_evaluations: 4"));
  EXPECT_EQ(Hydroflex(dir, Run(edited, out, true)), 2);
  EXPECT_NE(Slurp(dir.path() / "stderr.txt").find("the case differs"), std::string::npos) << Slurp(dir.path() / "stderr.txt");
  EXPECT_EQ(Slurp(out / "summary.json"), summary_before);
}

TEST_F(OptimizeCli, ResumeDropsATornLastLineOfEachRecordBeforeAppending) {
  // A run killed while it wrote its last record: the last line of evaluations.jsonl and of
  // history.csv is cut in the middle (no newline). Reference: append_file.hpp and
  // docs/conventions.md 7 — the resumed run drops each fragment, says so, recomputes that
  // evaluation and appends whole lines: every line parses afterwards.
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", SmallOptimizeCase());
  const fs::path out = dir.path() / "out";
  const int rc = Hydroflex(dir, Run(c, out));
  ASSERT_TRUE(fs::exists(out / "summary.json")) << Slurp(dir.path() / "stderr.txt");
  const int n = Summary(out)["optimize"]["runs"][0]["evaluations"];
  ASSERT_GE(n, 2);
  const std::vector<std::string> jsonl = Lines(out / "evaluations.jsonl");
  const History h = ReadHistory(out / "history.csv");
  ASSERT_EQ(jsonl.size(), static_cast<std::size_t>(n));
  {
    std::vector<std::string> cut(jsonl.begin(), jsonl.end() - 1);
    WriteLines(out / "evaluations.jsonl", cut);
    std::ofstream(out / "evaluations.jsonl", std::ios::app) << jsonl.back().substr(0, jsonl.back().size() / 2);
    std::vector<std::string> lines = h.comments;
    lines.push_back(h.header);
    lines.insert(lines.end(), h.rows.begin(), h.rows.end() - 1);
    WriteLines(out / "history.csv", lines);
    std::ofstream(out / "history.csv", std::ios::app) << h.rows.back().substr(0, h.rows.back().size() / 2);
  }
  EXPECT_EQ(Hydroflex(dir, Run(c, out, true)), rc) << Slurp(dir.path() / "stderr.txt");
  const std::string report = Slurp(dir.path() / "stdout.txt");
  EXPECT_NE(report.find("dropped the incomplete last line of " + (out / "evaluations.jsonl").string()), std::string::npos) << report;
  EXPECT_NE(report.find("dropped the incomplete last line of " + (out / "history.csv").string()), std::string::npos) << report;
  const nlohmann::json s = Summary(out);
  EXPECT_EQ(s["optimize"]["evaluations_replayed"], n - 1);
  EXPECT_EQ(s["optimize"]["evaluations_computed"], 1);  // the torn record is computed again
  const std::vector<std::string> after = Lines(out / "evaluations.jsonl");
  ASSERT_EQ(after.size(), static_cast<std::size_t>(n));
  for (const std::string& line : after) EXPECT_TRUE(nlohmann::json::accept(line)) << line;
  const History ha = ReadHistory(out / "history.csv");
  ASSERT_EQ(ha.rows.size(), static_cast<std::size_t>(n));
  const std::size_t cells = Cells(ha.header).size();
  for (const std::string& row : ha.rows) EXPECT_EQ(Cells(row).size() + (row.back() == ',' ? 1 : 0), cells) << row;
  EXPECT_EQ(Slurp(out / "history.csv").back(), '\n');
}

TEST_F(OptimizeCli, ResumeOfAFolderThatDoesNotExistIsAnInputError) {
  // Reference: commands.hpp — with --resume the folder must hold a run of the same case; exit 2,
  // nothing created.
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", SmallOptimizeCase());
  const fs::path out = dir.path() / "missing";
  EXPECT_EQ(Hydroflex(dir, Run(c, out, true)), 2);
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("--resume"), std::string::npos) << err;
  EXPECT_NE(err.find("does not exist"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(OptimizeCli, ResumeAfterEditingTheCaseIsRefused) {
  // Reference: commands.cpp — the resolved configuration must equal the recorded config.resolved.yaml
  // (here written by the same ResolvedYaml as hydroflex, so no optimisation has to run first);
  // a changed max_evaluations is a different case: exit 2, a message saying so, nothing written.
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", SmallOptimizeCase());
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  const std::string resolved = ResolvedYaml(LoadRunConfig(c));
  std::ofstream(out / "config.resolved.yaml") << resolved;
  const fs::path edited = dir.Write("case.yaml", Replace(SmallOptimizeCase(), "max_evaluations: 3", "max_evaluations: 5"));
  EXPECT_EQ(Hydroflex(dir, Run(edited, out, true)), 2);
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("the case differs from the run recorded in"), std::string::npos) << err;
  EXPECT_EQ(Slurp(out / "config.resolved.yaml"), resolved);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST_F(OptimizeCli, ResumeWithoutAnEvaluationRecordIsAnInputError) {
  // The same case but no evaluations.jsonl in the folder: nothing to resume, exit 2 (after the start
  // design is evaluated once, ~0.3 s).
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", SmallOptimizeCase());
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  std::ofstream(out / "config.resolved.yaml") << ResolvedYaml(LoadRunConfig(c));
  EXPECT_EQ(Hydroflex(dir, Run(c, out, true)), 2);
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("evaluations.jsonl does not exist: nothing to resume"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "history.csv"));
}

TEST_F(OptimizeCli, ResumeOfAnotherAnalysisIsRefused) {
  // Reference: commands.cpp — --resume continues an optimisation only.
  TempDir dir;
  const fs::path c = dir.Write("case.yaml", test::kPropellerCase);
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(Hydroflex(dir, Run(c, out, true)), 2);
  EXPECT_NE(Slurp(dir.path() / "stderr.txt").find("--resume continues an optimisation"), std::string::npos)
      << Slurp(dir.path() / "stderr.txt");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(OptimizeCli, InvalidVariablesAreRefusedByCheckAndWriteNothing) {
  // Reference: commands.hpp — exit 2 = "invalid input (message on stderr, nothing written)"; `run`
  // validates the case completely before it creates the output folder, and `check` is that validation.
  for (const std::string& entry : {std::string("    - {name: thickness, quantity: thickness, mode: offset, lower: 0.8, upper: 1.5}"),
                                   std::string("    - {name: thickness, quantity: thickness, index: 12, mode: scale, lower: 0.8, upper: 1.5}")}) {
    TempDir dir;
    const std::string text =
        Replace(SmallOptimizeCase(), "    - {name: thickness, quantity: thickness, mode: scale, lower: 0.8, upper: 1.5}", entry);
    const fs::path c = dir.Write("case.yaml", text);
    EXPECT_EQ(Hydroflex(dir, "check '" + c.string() + "'"), 2) << entry;
    const fs::path out = dir.path() / "out";
    EXPECT_EQ(Hydroflex(dir, Run(c, out)), 2) << entry;
    EXPECT_FALSE(fs::exists(out)) << entry;
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("case.yaml:" + std::to_string(test::LineOf(text, entry)) + ":"), std::string::npos) << err;
  }
}

TEST_F(OptimizeCli, ResumeAcceptsTheSameCaseGivenByAnotherPath) {
  // Reference: commands.hpp — with --resume the folder must hold a run of the *same case*; the case
  // is the same file with the same content.
  TempDir dir;
  dir.Write("case.yaml", SmallOptimizeCase());
  const std::string cd = "cd '" + dir.path().string() + "' && '" + HF_HYDROFLEX_EXE + "' ";
  const int rc = std::system((cd + "run case.yaml --out out > /dev/null 2>&1").c_str());
  ASSERT_TRUE(fs::exists(dir.path() / "out" / "summary.json"));
  const int n = Summary(dir.path() / "out")["optimize"]["evaluations_computed"];
  const int rc2 = std::system((cd + "run ./case.yaml --out out --resume > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc2), WEXITSTATUS(rc));
  EXPECT_EQ(Summary(dir.path() / "out")["optimize"]["evaluations_replayed"], n);
}

}  // namespace
}  // namespace hf

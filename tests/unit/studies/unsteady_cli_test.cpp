// `analysis: unsteady` of `hydroflex run`: a small run of the DTMB 4119 case in the
// 3-cycle wake (summary.json "unsteady" and "harmonics", the CSV tables and the VTU series), and the
// configuration errors of the unsteady keys and of flow.wake_file (exit 2, nothing written, the
// key or file and the problem named). Also coupling.time_domain of analysis hydroelastic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::Slurp;
using test::TempDir;

namespace fs = std::filesystem;

nlohmann::json Summary(const fs::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// Data rows (neither '#' comments nor the header) of a CSV file.
int DataRows(const fs::path& p) {
  std::istringstream in(Slurp(p));
  std::string line;
  int rows = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    ++rows;
  }
  return rows;
}

/// studies/cases/dtmb4119_unsteady.yaml on a coarse 20 x 10 grid, 12 deg steps (30 per revolution),
/// a wake of 2 revolutions with panels of one step, VTU every 5 steps, and the wake file `wake`
/// (default: the shipped 3-cycle wake, absolute).
std::string Small4119Unsteady(const std::string& wake = "") {
  std::string text = Slurp(fs::path(HF_CASES_DIR) / "dtmb4119_unsteady.yaml");
  text = test::Replace(text, "chordwise_panels: 40", "chordwise_panels: 20");
  text = test::Replace(text, "spanwise_panels: 20", "spanwise_panels: 10");
  text = test::Replace(text, "revolutions: 3.0, panel_angle_deg: 6.0", "revolutions: 2.0, panel_angle_deg: 12.0");
  text = test::Replace(text, "step_deg: 6.0", "step_deg: 12.0");
  text = test::Replace(text, "vtu_every: 10", "vtu_every: 5");
  const std::string file = wake.empty() ? (fs::path(HF_CASES_DIR) / "wakes" / "dtmb4119_3cycle.csv").string() : wake;
  text = test::Replace(text, "wake_file: wakes/dtmb4119_3cycle.csv", "wake_file: '" + file + "'");
  return text;
}

/// A grid wake file: radii 0.2, 0.6, 1.0 at `angles` (v_x = 1 - 0.1 cos(3 theta)), the value
/// `bad` written instead at (0.6, bad_angle) and the row (0.6, skip_angle) left out.
std::string GridWake(const std::vector<double>& angles, double bad_angle = -1, const std::string& bad = "",
                     double skip_angle = -1) {
  std::ostringstream os;
  os << "# test wake\nr_over_R,angle_deg,v_x,v_t,v_r\n";
  for (double r : {0.2, 0.6, 1.0})
    for (double a : angles) {
      if (r == 0.6 && a == skip_angle) continue;
      os << r << ',' << a << ',';
      if (r == 0.6 && a == bad_angle)
        os << bad;
      else
        os << 1.0 - 0.1 * std::cos(3 * a * 3.14159265358979323846 / 180.0);
      os << ",0.0,0.0\n";
    }
  return os.str();
}

class UnsteadyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
  /// Runs the case `text` expecting exit code 2 (configuration error) and no output folder; returns stderr.
  std::string RunExpectingConfigError(const TempDir& dir, const std::string& text) {
    const auto c = dir.Write("case.yaml", text);
    const auto out = dir.path() / "out";
    EXPECT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 2)
        << Slurp(dir.path() / "stderr.txt");
    EXPECT_FALSE(fs::exists(out)) << "a configuration error must not write anything";
    return Slurp(dir.path() / "stderr.txt");
  }
  /// As RunExpectingConfigError with the wake file `csv` (written as wake.csv); checks that stderr
  /// names the wake file and flow.wake_file and contains `problem`.
  void ExpectWakeFileError(const std::string& csv, const std::string& problem) {
    TempDir dir;
    const auto wake = dir.Write("wake.csv", csv);
    const std::string err = RunExpectingConfigError(dir, Small4119Unsteady(wake.string()));
    EXPECT_NE(err.find(wake.string()), std::string::npos) << err;
    EXPECT_NE(err.find("flow.wake_file"), std::string::npos) << err;
    EXPECT_NE(err.find(problem), std::string::npos) << "expected '" << problem << "' in: " << err;
  }
};

TEST_F(UnsteadyCli, SmallDtmb4119In3CycleWakeWritesSummaryHarmonicsAndFields) {
  TempDir dir;
  const auto c = dir.Write("unsteady.yaml", Small4119Unsteady());
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["analysis"], "unsteady");
  ASSERT_TRUE(s.contains("points"));
  ASSERT_EQ(s["points"].size(), 1u);
  const double kt = s["points"][0]["KT"].get<double>();
  EXPECT_GT(kt, 0.0);
  // Open water K_T of DTMB 4119 at J = 0.833 is 0.1557 (PROPAN); the 3-cycle wake has a disc-mean
  // axial fraction of 1, so the revolution mean stays near it (coarse grid: 20 %).
  EXPECT_NEAR(kt / 0.155653, 1.0, 0.2) << kt;
  EXPECT_GT(s["points"][0]["KQ"].get<double>(), 0.0);
  ASSERT_TRUE(s.contains("unsteady"));
  const auto& u = s["unsteady"];
  EXPECT_EQ(u["steps_per_revolution"].get<int>(), 30);  // 360 / 12
  EXPECT_GE(u["revolutions"].get<int>(), 2);            // unsteady.min_revolutions (default 2)
  EXPECT_DOUBLE_EQ(u["step_deg"].get<double>(), 12.0);
  EXPECT_NE(u["wake"].get<std::string>().find("dtmb4119_3cycle.csv"), std::string::npos);
  // Harmonics: k = 0..min(unsteady.harmonics = 12, steps/2 - 1 = 14) = 0..12, 13 entries.
  ASSERT_TRUE(s.contains("harmonics"));
  const auto& hb = s["harmonics"]["blade"]["K_Fx"];
  const auto& ht = s["harmonics"]["total"]["K_Fx"];
  ASSERT_EQ(hb.size(), 13u);
  ASSERT_EQ(ht.size(), 13u);
  for (const char* q : {"K_Fy", "K_Fz", "K_Mx", "K_My", "K_Mz"}) {
    EXPECT_EQ(s["harmonics"]["blade"][q].size(), 13u) << q;
    EXPECT_EQ(s["harmonics"]["total"][q].size(), 13u) << q;
  }
  // The propeller (3 blades spaced exactly 10 steps apart) only sees multiples of Z = 3: the
  // other orders vanish to round-off (< 1e-6 of the mean); the key blade sees the 3rd order of the
  // 3-cycle wake strongly.
  const double mean = std::abs(ht[0].get<double>());
  ASSERT_GT(mean, 0.0);
  for (int k = 1; k <= 12; ++k) {
    if (k % 3 == 0) continue;
    EXPECT_LT(ht[k].get<double>(), 1e-6 * mean) << "total order " << k;
  }
  EXPECT_GT(ht[3].get<double>(), 1e-3 * mean);
  EXPECT_GT(hb[3].get<double>(), 1e-2 * std::abs(hb[0].get<double>()));
  // Files.
  for (const char* f : {"unsteady_forces.csv", "harmonics.csv", "panels.pvd", "panels_000.vtu", "panels_025.vtu"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "panels_030.vtu"));  // one revolution only: steps 0, 5, .., 25
  EXPECT_EQ(DataRows(out / "unsteady_forces.csv"), 30);
  EXPECT_EQ(DataRows(out / "harmonics.csv"), 13);
  const std::string pvd = Slurp(out / "panels.pvd");
  int datasets = 0;
  for (auto p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1)) ++datasets;
  EXPECT_EQ(datasets, 6);
  EXPECT_EQ(Slurp(out / "unsteady_forces.csv").find("nan"), std::string::npos);
  std::cout << "[ measured ] KT " << kt << ", KQ " << s["points"][0]["KQ"].get<double>() << ", revolutions "
            << u["revolutions"] << ", status " << u["status"] << ", change " << u["periodic_change"]
            << ", blade K_Fx |F_3| " << hb[3] << ", total |F_3| " << ht[3] << ", max total off-order / mean ";
  double worst = 0;
  for (int k = 1; k <= 12; ++k)
    if (k % 3 != 0) worst = std::max(worst, ht[k].get<double>() / mean);
  std::cout << worst << ", setup " << u["setup_s"] << " s, steps " << u["steps_s"] << " s\n";
}

TEST_F(UnsteadyCli, StepThatDoesNotDivideTheBladeSpacingIsAConfigError) {
  TempDir dir;
  std::string text = Small4119Unsteady();
  text = test::Replace(text, "step_deg: 12.0", "step_deg: 7.0");
  text = test::Replace(text, "panel_angle_deg: 12.0", "panel_angle_deg: 7.0");
  const std::string err = RunExpectingConfigError(dir, text);
  EXPECT_NE(err.find("unsteady.step_deg"), std::string::npos) << err;
  EXPECT_NE(err.find("does not divide"), std::string::npos) << err;
  EXPECT_NE(err.find("120"), std::string::npos) << err;  // 360/Z
}

TEST_F(UnsteadyCli, WakePanelAngleDifferentFromTheStepIsAConfigError) {
  TempDir dir;
  const std::string text = test::Replace(Small4119Unsteady(), "panel_angle_deg: 12.0", "panel_angle_deg: 6.0");
  const std::string err = RunExpectingConfigError(dir, text);
  EXPECT_NE(err.find("mesh.wake.panel_angle_deg"), std::string::npos) << err;
  EXPECT_NE(err.find("12"), std::string::npos) << err;  // the value it must take
}

TEST_F(UnsteadyCli, WakeFileWithUnequallySpacedAnglesIsAConfigError) {
  ExpectWakeFileError(GridWake({0, 90, 200, 270}), "equally spaced");
}

TEST_F(UnsteadyCli, WakeFileWhose360RowDiffersFrom0IsAConfigError) {
  // The 360 row of r/R = 0.6 holds 0.5 instead of the value at 0 deg (0.9).
  ExpectWakeFileError(GridWake({0, 90, 180, 270, 360}, 360, "0.5"), "non-periodic");
}

TEST_F(UnsteadyCli, WakeFileWithNanVelocityIsAConfigErrorWithItsLine) {
  const std::string csv = GridWake({0, 90, 180, 270}, 180, "nan");
  ExpectWakeFileError(csv, "not a finite number");
  // The reader names the line of the offending row (file:line).
  TempDir dir;
  const auto wake = dir.Write("wake.csv", csv);
  const std::string err = RunExpectingConfigError(dir, Small4119Unsteady(wake.string()));
  EXPECT_NE(err.find(wake.string() + ":" + std::to_string(test::LineOf(csv, "0.6,180,nan"))), std::string::npos) << err;
  EXPECT_NE(err.find("'nan'"), std::string::npos) << err;
}

TEST_F(UnsteadyCli, WakeGridMissingOneRadiusAnglePairIsAConfigError) {
  ExpectWakeFileError(GridWake({0, 90, 180, 270}, -1, "", 180), "no value at r/R = 0.6, angle 180");
}

TEST_F(UnsteadyCli, MissingWakeFileIsAConfigErrorNamingFlowWakeFile) {
  TempDir dir;
  const auto missing = dir.path() / "no_such_wake.csv";
  const std::string err = RunExpectingConfigError(dir, Small4119Unsteady(missing.string()));
  EXPECT_NE(err.find("flow.wake_file"), std::string::npos) << err;
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
  EXPECT_NE(err.find("no_such_wake.csv"), std::string::npos) << err;
}

TEST_F(UnsteadyCli, UnsteadyOnAFoilIsAConfigErrorNamingCaseAnalysis) {
  TempDir dir;
  const std::string err = RunExpectingConfigError(dir, test::kFoilCase + "case: {analysis: unsteady}\n");
  EXPECT_NE(err.find("case.analysis"), std::string::npos) << err;
  EXPECT_NE(err.find("propeller"), std::string::npos) << err;
}

TEST_F(UnsteadyCli, TimeDomainHydroelasticWithANonDividingStepIsAConfigError) {
  TempDir dir;
  const std::string text =
      test::Replace(test::kPropellerCase, "  name: small_prop\n", "  name: small_prop\n  analysis: hydroelastic\n") +
      "flow: {rpm: 600}\ncoupling: {time_domain: true}\nunsteady: {step_deg: 7.0}\n";
  const std::string err = RunExpectingConfigError(dir, text);
  EXPECT_NE(err.find("unsteady.step_deg"), std::string::npos) << err;
  EXPECT_NE(err.find("does not divide"), std::string::npos) << err;
}

}  // namespace
}  // namespace hf

// `analysis: cavitation` and open_water with flow.cavitation_number through the CLI: the sigma_n
// sweep's summary.json, CSV tables and VTU files, and the bad-input rules of the cavitation keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

nlohmann::json Summary(const std::filesystem::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// The shipped cavitating DTMB 4119 case on a coarse 20 x 10 grid at two cavitation numbers.
std::string Small4119(const std::string& sigmas = "[3.0, 2.0]") {
  std::string text = Slurp(std::filesystem::path(HF_CASES_DIR) / "dtmb4119_cavitating.yaml");
  text = test::Replace(text, "chordwise_panels: 40", "chordwise_panels: 20");
  text = test::Replace(text, "spanwise_panels: 20", "spanwise_panels: 10");
  text = test::Replace(text, "sigma_values: [4.0, 3.5, 3.0, 2.5, 2.0, 1.75, 1.5]", "sigma_values: " + sigmas);
  return text;
}

class CavitationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
};

TEST_F(CavitationCli, SigmaSweepWritesPointsTablesAndFields) {
  TempDir dir;
  const auto c = dir.Write("cav.yaml", Small4119());
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["analysis"], "cavitation");
  ASSERT_EQ(s["points"].size(), 2u);
  // A partial back sheet at both points, growing as sigma_n falls; K_T a little above the wetted one.
  for (const auto& p : s["points"]) {
    EXPECT_EQ(p["status"], "ok") << p["message"];
    EXPECT_GT(p["volume_m3"].get<double>(), 0.0);
    EXPECT_GT(p["back"]["max_length_ratio"].get<double>(), 0.0);
    EXPECT_LT(p["back"]["max_length_ratio"].get<double>(), 1.0);
    EXPECT_EQ(p["face"]["max_length_ratio"].get<double>(), 0.0);
    EXPECT_GT(p["KT"].get<double>(), s["cavitation"]["KT_wetted"].get<double>());
  }
  EXPECT_GT(s["points"][1]["volume_m3"].get<double>(), s["points"][0]["volume_m3"].get<double>());
  EXPECT_GT(s["cavitation"]["inception_sigma_n"].get<double>(), 3.0);
  for (const char* f : {"cavitation.csv", "cavity_strips.csv", "cavity_cp.csv", "panels_sigma_0.vtu", "panels_sigma_1.vtu",
                        "cavity_surface_0.vtu", "cavity_surface_1.vtu", "config.resolved.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_NE(Slurp(out / "cavity_strips.csv").find("sigma_n,strip,r_R,side,active"), std::string::npos);
}

TEST_F(CavitationCli, SupercavitiesReachTheSummaryAndTheStripTable) {
  // sigma_n 1.0 on the coarse case: the back sheets of the outer strips pass the TE and close on
  // the wake (docs/theory.md 4.6): summary.json counts the supercavitating strips and the volume
  // behind the TE, the longest back cavity is longer than its side, K_T is below the wetted one
  // (the thrust breakdown; measured 0.2170 -> 0.1854, 5 strips), and cavity_strips.csv flags the
  // strips with their length behind the TE.
  TempDir dir;
  const auto c = dir.Write("cav.yaml", Small4119("[1.0]"));
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  ASSERT_EQ(s["points"].size(), 1u);
  const auto& p = s["points"][0];
  EXPECT_EQ(p["status"], "ok") << p["message"];
  EXPECT_GE(p["supercavitating_strips"].get<int>(), 3);
  EXPECT_GT(p["wake_volume_m3"].get<double>(), 0.0);
  EXPECT_GT(p["back"]["max_length_ratio"].get<double>(), 1.0);
  EXPECT_LT(p["KT"].get<double>(), 0.95 * s["cavitation"]["KT_wetted"].get<double>());
  const std::string strips = Slurp(out / "cavity_strips.csv");
  EXPECT_NE(strips.find("chord_over_D,supercavitating,wake_length_m"), std::string::npos);
  std::istringstream is(strips);
  int flagged = 0;
  for (std::string line; std::getline(is, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("sigma_n", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 15u) << line;
    if (f[13] == "1") {
      ++flagged;
      EXPECT_GT(std::stod(f[14]), 0.0) << line;
    }
  }
  EXPECT_EQ(flagged, p["supercavitating_strips"].get<int>());
  EXPECT_TRUE(std::filesystem::exists(out / "cavity_surface_0.vtu"));
}

TEST_F(CavitationCli, DetachmentSearchIsReportedPerPointAndStrip) {
  // cavitation.detachment: search on the coarse case: the run is ok, summary.json names the mode,
  // every point reports its passes (>= 1) and its warnings (none here: the search starts every
  // cavity where its wetted pressure first falls below vapour pressure), and cavity_strips.csv the
  // detachment per strip (a ratio in [0, 0.5), the search's range).
  TempDir dir;
  const auto c = dir.Write("cav.yaml", test::Replace(Small4119(), "face: false", "face: false\n  detachment: search"));
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["cavitation"]["detachment"], "search");
  for (const auto& p : s["points"]) {
    EXPECT_EQ(p["status"], "ok") << p["message"];
    EXPECT_GE(p["detachment_passes"].get<int>(), 1);
    EXPECT_TRUE(p["warnings"].is_array());
    EXPECT_TRUE(p["warnings"].empty());
  }
  const std::string strips = Slurp(out / "cavity_strips.csv");
  std::istringstream is(strips);
  std::string line;
  int rows = 0;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("sigma_n", 0) == 0) continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 8u) << line;
    const double det = std::stod(f[6]);
    EXPECT_GE(det, 0.0) << line;
    EXPECT_LT(det, 0.5) << line;
    ++rows;
  }
  EXPECT_GT(rows, 0);
}

TEST_F(CavitationCli, OpenWaterWithACavitationNumberAddsCavitatingCoefficients) {
  TempDir dir;
  std::string text = Small4119();
  text = test::Replace(text, "analysis: cavitation", "analysis: open_water");
  text = test::Replace(text, "advance_ratio: 0.7", "advance_ratios: [0.7, 0.9]\n  cavitation_number: 2.0");
  const auto c = dir.Write("ow.yaml", text);
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  ASSERT_EQ(s["points"].size(), 2u);
  const auto& p = s["points"][0];
  EXPECT_EQ(p["cavitating"]["status"], "ok");
  EXPECT_GT(p["cavitating"]["volume_m3"].get<double>(), 0.0);
  EXPECT_LT(p["cp_min"].get<double>(), -2.0);  // -C_p,min above sigma_n = 2 at J = 0.7: it cavitates
  EXPECT_NE(Slurp(out / "open_water.csv").find("KT_cavitating,10KQ_cavitating"), std::string::npos);
}

TEST_F(CavitationCli, BadCavitationNumbersAreConfigErrorsAtTheirLine) {
  // A negative cavitation number, a zero in the sweep: exit 2 naming file:line and key, nothing written.
  for (const auto& [from, to, key] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"advance_ratio: 0.7", "advance_ratio: 0.7\n  cavitation_number: -1.0", "flow.cavitation_number"},
           {"sigma_values: [3.0, 2.0]", "sigma_values: [3.0, 0.0]", "cavitation.sigma_values"},
           {"tolerance: 1.0e-4", "tolerance: 0.0", "cavitation.tolerance"},
           {"face: false", "face: false\n  detachment: midchord", "cavitation.detachment"}}) {
    TempDir dir;
    const auto c = dir.Write("bad.yaml", test::Replace(Small4119(), from, to));
    const auto out = dir.path() / "out";
    EXPECT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 2) << key;
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_NE(err.find(key), std::string::npos) << err;
    EXPECT_NE(err.find("bad.yaml:"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(out)) << key;
  }
}

}  // namespace
}  // namespace hf

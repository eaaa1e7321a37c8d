// The coupled analyses of `hydroflex run`: `analysis: hydroelastic` and `coupling.wet_modes`
// in `analysis: modal`: configuration errors (exit 2, the key named, nothing written), a small
// successful hydroelastic run and its summary.json keys and files, and the wet modes of the elliptic
// hydrofoil (docs/conventions.md 7).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::Slurp;
using test::TempDir;

nlohmann::json Summary(const std::filesystem::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// The shipped DTMB 4119 hydroelastic case on a coarse 20 x 10 grid, 3 modes, consistent basis 6
/// (a few seconds). Uniform spanwise spacing: with half_cosine_tip at MR = 10 the tip trailing-edge
/// wedge (element 99) has det J < 0 at an integration point (the mid-edge nodes of the last strip
/// sit at the quarter point, see the report of this test's author), and the run stops with exit 3.
std::string Small4119Hydroelastic() {
  std::string text = Slurp(std::filesystem::path(HF_CASES_DIR) / "dtmb4119_hydroelastic.yaml");
  text = test::Replace(text, "chordwise_panels: 40", "chordwise_panels: 20");
  text = test::Replace(text, "spanwise_panels: 20", "spanwise_panels: 10");
  text = test::Replace(text, "spanwise_spacing: half_cosine_tip", "spanwise_spacing: uniform");
  text = test::Replace(text, "modes: 6", "modes: 3");
  text = test::Replace(text, "consistent_basis: 30", "consistent_basis: 6");
  return text;
}

class CouplingCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
  /// Runs the case `text` expecting exit code 2 (configuration error) and no output folder; returns stderr.
  std::string RunExpectingConfigError(const TempDir& dir, const std::string& text) {
    const auto c = dir.Write("case.yaml", text);
    const auto out = dir.path() / "out";
    EXPECT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 2)
        << Slurp(dir.path() / "stderr.txt");
    EXPECT_FALSE(std::filesystem::exists(out)) << "a configuration error must not write anything";
    return Slurp(dir.path() / "stderr.txt");
  }
};

TEST_F(CouplingCli, HydroelasticOnAFoilIsAConfigErrorNamingCaseAnalysis) {
  TempDir dir;
  const std::string err =
      RunExpectingConfigError(dir, test::kFoilCase + "case: {analysis: hydroelastic}\nflow: {rpm: 600}\n");
  EXPECT_NE(err.find("case.analysis"), std::string::npos) << err;
  EXPECT_NE(err.find("propeller"), std::string::npos) << err;  // what it needs
}

TEST_F(CouplingCli, HydroelasticWithoutShaftSpeedIsAConfigErrorNamingFlowRpm) {
  for (const std::string& flow : {std::string("flow: {rpm: 0}\n"), std::string("")}) {  // zero, and missing (default 0)
    TempDir dir;
    const std::string text =
        test::Replace(test::kPropellerCase, "  name: small_prop\n", "  name: small_prop\n  analysis: hydroelastic\n") + flow;
    const std::string err = RunExpectingConfigError(dir, text);
    EXPECT_NE(err.find("flow.rpm"), std::string::npos) << "case '" << flow << "': " << err;
    EXPECT_NE(err.find("> 0"), std::string::npos) << err;
  }
}

TEST_F(CouplingCli, OutOfRangeCouplingKeysAreConfigErrorsWithTheAllowedValues) {
  {
    TempDir dir;
    const std::string text =
        test::Replace(Small4119Hydroelastic(), "kt_tolerance: 1.0e-5", "kt_tolerance: 1.0e-5\n  relaxation: 1.5");
    const std::string err = RunExpectingConfigError(dir, text);
    // Schema: coupling.relaxation in (0, 1].
    EXPECT_NE(err.find("key 'coupling.relaxation'"), std::string::npos) << err;
    EXPECT_NE(err.find("(0, 1]"), std::string::npos) << err;
    EXPECT_NE(err.find(":" + std::to_string(test::LineOf(text, "relaxation: 1.5"))), std::string::npos) << err;
  }
  {
    TempDir dir;
    const std::string text =
        test::Replace(Small4119Hydroelastic(), "kt_tolerance: 1.0e-5", "kt_tolerance: 1.0e-5\n  elastic_wake: bogus");
    const std::string err = RunExpectingConfigError(dir, text);
    // Schema: coupling.elastic_wake one of frozen, morino_kutta.
    EXPECT_NE(err.find("key 'coupling.elastic_wake'"), std::string::npos) << err;
    EXPECT_NE(err.find("bogus"), std::string::npos) << err;
    EXPECT_NE(err.find("frozen"), std::string::npos) << err;
    EXPECT_NE(err.find("morino_kutta"), std::string::npos) << err;
  }
}

TEST_F(CouplingCli, SmallDtmb4119HydroelasticRunWritesSummaryAndFiles) {
  TempDir dir;
  const auto c = dir.Write("he.yaml", Small4119Hydroelastic());
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["analysis"], "hydroelastic");
  for (const char* group : {"rigid", "deformed", "change"}) {
    ASSERT_TRUE(s.contains(group)) << group;
    ASSERT_TRUE(s[group].contains("KT")) << group;
    EXPECT_TRUE(s[group]["KT"].is_number()) << group;
  }
  // Rigid K_T near PROPAN's 0.1557 (studies/data/dtmb4119; friction-corrected, coarse grid: 15 %),
  // and the deformed-blade change is small (aluminium blade: below 1 %).
  EXPECT_NEAR(s["rigid"]["KT"].get<double>() / 0.155653, 1.0, 0.15);
  EXPECT_LT(std::abs(s["change"]["KT"].get<double>()), 0.01 * s["rigid"]["KT"].get<double>());
  ASSERT_TRUE(s.contains("pitch_0.7R"));
  EXPECT_TRUE(s["pitch_0.7R"].contains("rigid_P_over_D") && s["pitch_0.7R"].contains("deformed_P_over_D"));
  // Modes: 3 dry modes, each paired (MAC) with a lumped wet mode; wet below dry.
  ASSERT_EQ(s["modes"].size(), 3u);
  for (const auto& m : s["modes"]) {
    ASSERT_TRUE(m.contains("wet_frequency_hz")) << m;
    EXPECT_LT(m["wet_frequency_hz"].get<double>(), m["frequency_hz"].get<double>()) << m;
    EXPECT_GT(m["wet_over_dry"].get<double>(), 0.3) << m;  // trend (docs/validation.md C3): about 50 % reduction
    EXPECT_LT(m["wet_over_dry"].get<double>(), 0.8) << m;
  }
  EXPECT_EQ(s["wet_modes"].size(), 3u);
  EXPECT_EQ(s["wet_modes_consistent"].size(), 3u);
  ASSERT_TRUE(s.contains("added_mass") && s["added_mass"].contains("total_kg"));
  EXPECT_EQ(s["added_mass"]["total_kg"].size(), 3u);
  for (int d = 0; d < 3; ++d) EXPECT_GT(s["added_mass"]["total_kg"][d].get<double>(), 0.0) << d;
  ASSERT_TRUE(s.contains("max_von_mises_pa"));
  for (const char* key : {"value", "r_over_R", "x_over_c", "side"})
    EXPECT_TRUE(s["max_von_mises_pa"].contains(key)) << key;
  EXPECT_GT(s["max_von_mises_pa"]["value"].get<double>(), 0.0);
  ASSERT_TRUE(s.contains("iterations"));
  EXPECT_GE(s["iterations"].size(), 2u);  // rigid solve + at least one deformed-blade solve
  EXPECT_LT(s["iterations"].back()["delta_KT"].get<double>(), 1e-5);  // coupling.kt_tolerance of the case
  ASSERT_TRUE(s.contains("timings_s"));
  EXPECT_TRUE(s["timings_s"].contains("total"));
  for (const char* f : {"modes.csv", "iterations.csv", "solid.vtu", "panels.vtu"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_EQ(Slurp(out / "iterations.csv").find("nan"), std::string::npos);
}

TEST_F(CouplingCli, ModalWithWetModesOnTheEllipticHydrofoil) {
  // elliptic_hydrofoil_modes.yaml (docs/validation.md C1) on a coarse 20 x 10 grid.
  TempDir dir;
  std::string text = Slurp(std::filesystem::path(HF_CASES_DIR) / "elliptic_hydrofoil_modes.yaml");
  text = test::Replace(text, "chordwise_panels: 40", "chordwise_panels: 20");
  text = test::Replace(text, "spanwise_panels: 20", "spanwise_panels: 10");
  const auto c = dir.Write("wet.yaml", text);
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  ASSERT_TRUE(s.contains("wet_modes"));
  EXPECT_EQ(s["wet_modes"].size(), s["modes"].size());
  ASSERT_GE(s["modes"].size(), 1u);
  EXPECT_EQ(s["modes"][0]["type"], "bending");
  // C1: wet/dry 0.350 (paper eq. 52); on this coarse grid within (0.3, 0.45).
  const double ratio = s["modes"][0]["wet_over_dry"].get<double>();
  EXPECT_GT(ratio, 0.3);
  EXPECT_LT(ratio, 0.45);
  EXPECT_TRUE(s.contains("wet_modes_consistent"));
  EXPECT_TRUE(s.contains("added_mass"));
}

}  // namespace
}  // namespace hf

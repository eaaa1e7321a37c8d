// The structural analyses of `hydroflex run`: static, modal, campbell, and their
// summary.json keys (docs/conventions.md 7).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::Slurp;
using test::TempDir;

nlohmann::json Summary(const std::filesystem::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

class FemCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
};

TEST_F(FemCli, ModalWritesModesWithFrequencyTypeAndResidual) {
  // Elliptic hydrofoil in air on a coarse 6 x 6 mesh: the first mode is the first bending mode,
  // within 5 % of eq. 51's 17.73 Hz (the fine-mesh 3 % check is in the verification tests).
  TempDir dir;
  const auto c = dir.Write("m.yaml", test::kFoilCase +
                                         "case: {analysis: modal}\nmaterial: {youngs_modulus: 72.0e9, poisson_ratio: 0.3, "
                                         "density: 2800}\nfem: {modes: 4}\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  ASSERT_EQ(s["modes"].size(), 4u);
  EXPECT_EQ(s["modes"][0]["index"], 1);
  EXPECT_EQ(s["modes"][0]["wet"], false);
  EXPECT_EQ(s["modes"][0]["type"], "bending");
  EXPECT_NEAR(s["modes"][0]["frequency_hz"].get<double>() / 17.73, 1.0, 0.05);
  EXPECT_LT(s["modes"][0]["residual"].get<double>(), 1e-6);
  EXPECT_GT(s["dofs"].get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(out / "modes.csv"));
  EXPECT_NE(Slurp(out / "solid.vtu").find("Name=\"mode_4\""), std::string::npos);
}

TEST_F(FemCli, StaticFacePressureDeflectsLikeABeam) {
  // Uniform face pressure p on the rectangular elliptic-section foil: cantilever under q = p c,
  // tip deflection q L^4 / (8 E I) with I = pi a b^3 / 4 (a = c/2, b = t/2): 9.05 mm for
  // p = 1 kPa. The 3-D clamped solid is a little stiffer (root constraint, coarse mesh): within
  // 10 %, deflection towards the back (+z), maximum stresses reported with their location.
  TempDir dir;
  const auto c = dir.Write("s.yaml", test::kFoilCase +
                                         "case: {analysis: static}\nmaterial: {youngs_modulus: 72.0e9, poisson_ratio: 0.3, "
                                         "density: 2800}\nloads: {face_pressure: 1000}\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  const double a = 0.0625, b = 0.003125, I = M_PI * a * b * b * b / 4, q = 1000 * 0.125, L = 0.5;
  const double beam = q * std::pow(L, 4) / (8 * 72e9 * I);
  EXPECT_NEAR(s["max_displacement_m"]["value"].get<double>() / beam, 1.0, 0.10);
  EXPECT_GT(s["max_displacement_m"]["xyz_m"][2].get<double>(), -1.0);  // location present
  for (const char* key : {"max_von_mises_pa", "max_principal_pa"}) {
    EXPECT_GT(s[key]["value"].get<double>(), 0.0) << key;
    EXPECT_TRUE(s[key].contains("y_over_span") && s[key].contains("x_over_c") && s[key].contains("side")) << key;
  }
  // root bending stress M c / I = (q L^2 / 2) b / I = 32.6 MPa: the maximum principal stress is of
  // that size (higher at the clamped edge, where the 3-D solid has a stress concentration).
  EXPECT_GT(s["max_principal_pa"]["value"].get<double>(), 0.8 * 32.6e6);
  EXPECT_LT(s["max_principal_pa"]["value"].get<double>(), 2.0 * 32.6e6);
  EXPECT_NE(Slurp(out / "solid.vtu").find("Name=\"von_mises\""), std::string::npos);
}

TEST_F(FemCli, CampbellWritesTrackedFrequenciesAndAPlot) {
  // A rotating foil (rotation about x through its root): the flapwise frequency rises with rpm
  // (Southwell stiffening); campbell.csv has points rows and modes columns; the PNG is written when
  // Debian's matplotlib is present.
  TempDir dir;
  const auto c = dir.Write("c.yaml", test::kFoilCase +
                                         "case: {analysis: campbell}\nmaterial: {youngs_modulus: 72.0e9, poisson_ratio: 0.3, "
                                         "density: 2800}\nfem: {modes: 3}\ncampbell: {rpm_max: 600, points: 3}\n");
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  ASSERT_EQ(s["modes"].size(), 9u);  // 3 speeds x 3 modes
  const double f0 = s["modes"][0]["frequency_hz"], f2 = s["modes"][6]["frequency_hz"];
  EXPECT_GT(f2, f0);  // centrifugal stiffening of the first bending mode
  const std::string csv = Slurp(out / "campbell.csv");
  EXPECT_EQ(csv.rfind("rpm,mode_1_hz,mode_2_hz,mode_3_hz\n", 0), 0u) << csv;
  if (std::filesystem::exists("/usr/bin/python3")) {
    EXPECT_TRUE(std::filesystem::exists(out / "campbell.png"));
  }
}

}  // namespace
}  // namespace hf

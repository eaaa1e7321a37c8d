// `analysis: foil_cavitation` (studies/app/foil_cavitation_analysis.hpp) through the CLI and the
// loader: the 2-D sigma sweep's summary.json, CSV tables and status strings, a point below the
// partial-cavity branch, `check`, and the rules of the foil.* keys (file:line, key, allowed range).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "parametrization/core/types.hpp"
#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::LineOf;
using test::LoadError;
using test::Slurp;
using test::TempDir;

nlohmann::json Summary(const std::filesystem::path& dir) { return nlohmann::json::parse(Slurp(dir / "summary.json")); }

/// NACA 16-006 at 4 deg on a coarse grid (60 panels per side), two cavitation numbers.
/// The studies tests' small 2-D section with a sweep of `sigmas`.
std::string SmallFoil(const std::string& sigmas = "[1.4, 1.2]") {
  return test::kFoilSectionCase + "cavitation:\n  sigma_values: " + sigmas + "\n";
}

/// The first line of `text` that is not a comment.
std::string HeaderLine(const std::string& text) {
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line))
    if (!line.empty() && line[0] != '#') return line;
  return "";
}

class FoilCavitationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
};

TEST_F(FoilCavitationCli, SigmaSweepWritesPointsTablesAndTheLinearReference) {
  TempDir dir;
  const auto c = dir.Write("foil.yaml", SmallFoil());
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["analysis"], "foil_cavitation");
  EXPECT_EQ(s["geometry"], "section_2d");
  EXPECT_FALSE(s.contains("mesh"));  // no blade, no meshes
  EXPECT_EQ(s["foil"]["thickness_form"], "naca16");
  EXPECT_EQ(s["foil"]["meanline"], "none");
  EXPECT_EQ(s["foil"]["panels"], 120);
  // Reference: thin-aerofoil C_L = 2 pi sin(4 deg) (1 + 0.77 t/c) = 0.459 (cavity_foil_test.cpp), 1 % on 60 per side.
  const double cl_ref = 2 * kPi * std::sin(4 * kDegToRad) * (1 + 0.77 * 0.06);
  EXPECT_NEAR(s["wetted"]["CL"].get<double>(), cl_ref, 0.01 * cl_ref);
  EXPECT_EQ(s["wetted"]["cp_min_side"], "back");
  EXPECT_GT(s["wetted"]["inception_sigma"].get<double>(), 1.4);  // both points cavitate
  ASSERT_EQ(s["points"].size(), 2u);
  for (const auto& p : s["points"]) {
    EXPECT_EQ(p["status"], "ok") << p["message"];
    const double l = p["length_over_chord"].get<double>();
    EXPECT_GT(l, 0.05);
    EXPECT_LT(l, 0.6);
    EXPECT_GT(p["length_over_side"].get<double>(), 0.0);
    EXPECT_GT(p["end_x_over_c"].get<double>(), 0.0);
    EXPECT_LT(p["end_x_over_c"].get<double>(), l);  // the end lies downstream of the LE, inside the arclength
    EXPECT_GT(p["area_over_chord2"].get<double>(), 0.0);
    EXPECT_GT(p["max_thickness_over_chord"].get<double>(), 0.0);
    EXPECT_GT(p["CL"].get<double>(), 0.0);
    EXPECT_FALSE(p["face"]["active"].get<bool>());
    EXPECT_EQ(p["linear_theory"]["status"], "ok");
    // Linear theory's flat plate: a shorter cavity than the round-nosed 6 % section at these sigma.
    EXPECT_GT(p["length_over_linear"].get<double>(), 1.0);
  }
  // Lengths grow as sigma falls (docs/validation.md L3).
  EXPECT_GT(s["points"][1]["length_over_chord"].get<double>(), s["points"][0]["length_over_chord"].get<double>());
  EXPECT_GT(s["points"][1]["linear_theory"]["length_over_chord"].get<double>(),
            s["points"][0]["linear_theory"]["length_over_chord"].get<double>());

  const std::string sweep = Slurp(out / "foil_cavitation.csv");
  EXPECT_EQ(HeaderLine(sweep).rfind("sigma,status,iterations,length_over_chord,length_over_side,end_x_over_c,area_over_c2,", 0), 0u)
      << HeaderLine(sweep);
  EXPECT_NE(sweep.find("# units: lengths over the chord c"), std::string::npos);
  EXPECT_NE(sweep.find("\n1.4,ok,"), std::string::npos) << sweep;
  const std::string cp = Slurp(out / "cavity_cp.csv");
  EXPECT_EQ(HeaderLine(cp), "panel,side,x_c,y_c,nx,ny,cp_wetted,cp_sigma_1.4,cp_sigma_1.2,h_over_c_sigma_1.4,h_over_c_sigma_1.2");
  EXPECT_EQ(HeaderLine(Slurp(out / "cavity_shape.csv")), "sigma,side,xi_over_c,x_c,y_c,h_over_c,x_cavity_c,y_cavity_c");
  for (const char* f : {"config.resolved.yaml", "summary.json"}) EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  for (const char* f : {"sections.csv", "panels.vtu", "solid.vtu"}) EXPECT_FALSE(std::filesystem::exists(out / f)) << f;

  // The resolved configuration holds the keys the analysis reads and runs as it stands.
  const std::string resolved = Slurp(out / "config.resolved.yaml");
  EXPECT_NE(resolved.find("panels_per_side: 60"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("geometry"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("mesh:"), std::string::npos) << resolved;
  EXPECT_EQ(Hydroflex(dir, "check '" + (out / "config.resolved.yaml").string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
}

TEST_F(FoilCavitationCli, DetachmentSearchPlacesTheMidChordCavity) {
  // NACA 0012 at 0 deg (wetted pressure minimum at x/c = 0.12), sigma 0.40, 200 panels per side,
  // cavitation.detachment: search: the cavity detaches just behind the minimum (the library test
  // CavityFoil.DetachmentSearchFindsTheMidChordCavity measures x/c 0.120 and l/c 0.189 on this grid),
  // and the summary, the table and the shape table place it there, not at the LE.
  TempDir dir;
  const auto c = dir.Write("mid.yaml", R"(case:
  name: mid_chord
  analysis: foil_cavitation
foil:
  thickness_form: naca4
  thickness_ratio: 0.12
  angle_of_attack_deg: 0.0
  panels_per_side: 200
cavitation:
  sigma_values: [0.40]
  detachment: search
)");
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["foil_cavitation"]["detachment"], "search");
  const auto& p = s["points"][0];
  EXPECT_EQ(p["status"], "ok") << p["message"];
  const double det = p["detachment_x_over_c"].get<double>(), end = p["end_x_over_c"].get<double>();
  EXPECT_NEAR(det, 0.120, 0.005);
  EXPECT_NEAR(p["length_over_chord"].get<double>(), 0.189, 0.005);
  EXPECT_GT(end, det + 0.15);
  EXPECT_GE(p["detachment_passes"].get<int>(), 2);
  EXPECT_TRUE(p["warnings"].empty());
  // The shape table starts at the detachment: its first row of the back cavity is at x/c = det.
  std::istringstream is(Slurp(out / "cavity_shape.csv"));
  std::string line;
  while (std::getline(is, line) && (line.empty() || line[0] == '#' || line.rfind("sigma", 0) == 0)) {
  }
  std::vector<std::string> f;
  std::stringstream ls(line);
  for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
  ASSERT_GE(f.size(), 4u) << line;
  EXPECT_NEAR(std::stod(f[3]), det, 1e-6) << line;
}

TEST_F(FoilCavitationCli, BelowThePartialBranchTheCavityClosesBehindTheTrailingEdge) {
  // sigma 0.7 lies below the smallest sigma of the panel method's partial cavities (about 0.91,
  // cavity_foil_test.cpp) and below linear theory's branch minimum 2 alpha 3 sqrt(3) = 0.725 at
  // 4 deg: the cavity passes the TE and closes on the wake, a supercavity. Reference: linear theory's
  // supercavity l = 1 + (2 alpha / sigma)^2 = 1.040 (Tulin 1953); within 2 %: the panel method on
  // 60 panels per side gives 1.046 (the thickness and the nonlinear cavity speed move it by a few
  // tenths of a percent at this short wake length, cavity_foil_test.cpp's supercavity checks).
  TempDir dir;
  const auto c = dir.Write("foil.yaml", SmallFoil("[1.2, 0.7]"));
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "ok");
  ASSERT_EQ(s["points"].size(), 2u);
  EXPECT_FALSE(s["points"][0]["supercavitating"].get<bool>());
  const auto& p = s["points"][1];
  EXPECT_EQ(p["status"], "ok");
  EXPECT_TRUE(p["supercavitating"].get<bool>());
  EXPECT_GT(p["wake_length_over_chord"].get<double>(), 0.0);
  EXPECT_GT(p["end_x_over_c"].get<double>(), 1.0);
  EXPECT_GT(p["wake_area_over_chord2"].get<double>(), 0.0);
  EXPECT_EQ(p["linear_theory"]["branch"], "super");
  EXPECT_NEAR(p["linear_theory"]["length_over_chord"].get<double>(), 1.0 + std::pow(2 * 4 * kDegToRad / 0.7, 2), 1e-3);
  EXPECT_NEAR(p["length_over_linear"].get<double>(), 1.0, 0.02);
  EXPECT_NE(Slurp(out / "foil_cavitation.csv").find(",1,"), std::string::npos);
}

TEST_F(FoilCavitationCli, WithoutSupercavitationBelowThePartialBranchIsNotConvergedAndExitsThree) {
  // The same sigma 0.7 with cavitation.supercavitation off: no partial cavity closes (the length
  // iteration runs out of iterations short of the TE), and the point and the run are not_converged
  // (exit 3) with the reason, never a NaN.
  TempDir dir;
  const auto c = dir.Write("foil.yaml", SmallFoil("[1.2, 0.7]") + "  supercavitation: false\n");
  const auto out = dir.path() / "out";
  EXPECT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 3) << Slurp(dir.path() / "stderr.txt");
  const auto s = Summary(out);
  EXPECT_EQ(s["status"], "not_converged");
  EXPECT_NE(s["message"].get<std::string>().find("sigma = 0.7"), std::string::npos) << s["message"];
  ASSERT_EQ(s["points"].size(), 2u);
  EXPECT_EQ(s["points"][0]["status"], "ok");
  EXPECT_EQ(s["points"][1]["status"], "not_converged");
  EXPECT_FALSE(s["points"][1]["message"].get<std::string>().empty());
  EXPECT_EQ(s["points"][1]["linear_theory"]["status"], "no_partial_solution");
  EXPECT_TRUE(s["points"][1]["linear_theory"]["length_over_chord"].is_null());
  EXPECT_TRUE(s["points"][1]["length_over_linear"].is_null());
  EXPECT_NE(Slurp(out / "foil_cavitation.csv").find("\n0.7,not_converged,"), std::string::npos);
}

TEST_F(FoilCavitationCli, CheckDescribesTheSectionAndWritesNothing) {
  TempDir dir;
  const auto c = dir.Write("foil.yaml", SmallFoil());
  ASSERT_EQ(Hydroflex(dir, "check '" + c.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
  const std::string out = Slurp(dir.path() / "stdout.txt");
  EXPECT_NE(out.find("2-D section, analysis foil_cavitation"), std::string::npos) << out;
  EXPECT_NE(out.find("60 panels per side"), std::string::npos) << out;
  EXPECT_NE(out.find("check passed"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "results"));
}

TEST_F(FoilCavitationCli, BadFoilKeysStopTheRunAtTheirLine) {
  // Exit 2, FILE:LINE naming the key and its range, nothing written.
  for (const auto& [from, to, key, what] : std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"thickness_ratio: 0.06", "thickness_ratio: -0.02", "foil.thickness_ratio", "outside the allowed range (0, 0.3]"},
           {"panels_per_side: 60", "panels_per_side: 4", "foil.panels_per_side", "outside the allowed range [8, 2000]"}}) {
    TempDir dir;
    const std::string text = test::Replace(SmallFoil(), from, to);
    const auto c = dir.Write("bad.yaml", text);
    const auto out = dir.path() / "out";
    EXPECT_EQ(Hydroflex(dir, "run '" + c.string() + "' --out '" + out.string() + "'"), 2) << key;
    const std::string err = Slurp(dir.path() / "stderr.txt");
    EXPECT_NE(err.find("bad.yaml:" + std::to_string(LineOf(text, to)) + ":"), std::string::npos) << err;
    EXPECT_NE(err.find("key '" + key + "'"), std::string::npos) << err;
    EXPECT_NE(err.find(what), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(out)) << key;
  }
}

// --- the loader's rules for foil.* ---------------------------------------------------------------

void ExpectAt(const ConfigError& e, int line, const std::string& key, const std::string& fragment) {
  const std::string what = e.what();
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_NE(what.find("case.yaml:" + std::to_string(line) + ":"), std::string::npos) << what;
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_NE(what.find(fragment), std::string::npos) << what;
}

TEST(FoilSectionConfig, ValuesAndDefaultsReachTheConfig) {
  TempDir dir;
  const RunConfig c = LoadRunConfigFromString(SmallFoil(), dir.path() / "case.yaml");
  EXPECT_FALSE(HasBlade(c));
  EXPECT_FALSE(c.propeller.has_value());
  EXPECT_FALSE(c.foil.has_value());
  EXPECT_EQ(c.foil_section.thickness_form, ThicknessForm::kNaca16);
  EXPECT_EQ(c.foil_section.meanline, MeanlineForm::kNone);  // default
  EXPECT_DOUBLE_EQ(c.foil_section.thickness_ratio, 0.06);
  EXPECT_DOUBLE_EQ(c.foil_section.camber_ratio, 0.0);  // default
  EXPECT_DOUBLE_EQ(c.foil_section.angle_of_attack_deg, 4.0);
  EXPECT_EQ(c.foil_section.panels_per_side, 60);
  EXPECT_EQ(c.cavitation.sigma_values, (std::vector<double>{1.4, 1.2}));
}

TEST(FoilSectionConfig, OutOfRangeValuesNameKeyLineAndRange) {
  TempDir dir;
  for (const auto& [from, to, key, range] : std::vector<std::tuple<std::string, std::string, std::string, std::string>>{
           {"thickness_ratio: 0.06", "thickness_ratio: -0.01", "foil.thickness_ratio", "(0, 0.3]"},
           {"thickness_ratio: 0.06", "thickness_ratio: 0.35", "foil.thickness_ratio", "(0, 0.3]"},
           {"panels_per_side: 60", "panels_per_side: 2001", "foil.panels_per_side", "[8, 2000]"},
           {"panels_per_side: 60", "panels_per_side: 7", "foil.panels_per_side", "[8, 2000]"},
           {"angle_of_attack_deg: 4.0", "angle_of_attack_deg: 15", "foil.angle_of_attack_deg", "(-15, 15)"},
           {"thickness_ratio: 0.06", "thickness_ratio: 0.06\n  camber_ratio: 0.2", "foil.camber_ratio", "[0, 0.1]"}}) {
    const std::string text = test::Replace(SmallFoil(), from, to);
    const std::string last = to.substr(to.rfind('\n') + 1);
    ExpectAt(LoadError(dir, text), LineOf(text, last), key, "is outside the allowed range " + range);
  }
  // An integer key given a fraction, an enum outside its names (the rectangular plate has an open TE).
  std::string text = test::Replace(SmallFoil(), "panels_per_side: 60", "panels_per_side: 60.5");
  ExpectAt(LoadError(dir, text), LineOf(text, "panels_per_side"), "foil.panels_per_side", "expected an integer");
  text = test::Replace(SmallFoil(), "thickness_form: naca16", "thickness_form: rectangular");
  ExpectAt(LoadError(dir, text), LineOf(text, "rectangular"), "foil.thickness_form", "is not one of: naca66_tmb, naca4, naca16, elliptic");
}

TEST(FoilSectionConfig, RequiredKeysAndCamberWithoutAMeanLine) {
  TempDir dir;
  // A missing required key: at its section's line, with the key's description.
  std::string text = test::Replace(SmallFoil(), "  angle_of_attack_deg: 4.0\n", "");
  ExpectAt(LoadError(dir, text), LineOf(text, "foil:"), "foil.angle_of_attack_deg", "required key is missing");
  text = test::Replace(SmallFoil(), "  thickness_form: naca16\n", "");
  ExpectAt(LoadError(dir, text), LineOf(text, "foil:"), "foil.thickness_form", "required key is missing (one of: naca66_tmb");
  // No foil section at all: the first required key, at the top of the file.
  text = "case:\n  analysis: foil_cavitation\n";
  ExpectAt(LoadError(dir, text), 1, "foil.thickness_form", "required key is missing");
  // A camber needs a mean line.
  text = test::Replace(SmallFoil(), "thickness_ratio: 0.06", "thickness_ratio: 0.06\n  camber_ratio: 0.02");
  ExpectAt(LoadError(dir, text), LineOf(text, "camber_ratio"), "foil.camber_ratio", "needs a mean line");
  text = test::Replace(text, "camber_ratio: 0.02", "camber_ratio: 0.02\n  meanline: naca_a08");
  EXPECT_NO_THROW(LoadRunConfigFromString(text, dir.path() / "case.yaml"));
}

TEST(FoilSectionConfig, SectionAndBladeExcludeEachOther) {
  TempDir dir;
  // geometry in a foil_cavitation case: refused at its line, as the other geometry branch is.
  std::string text = SmallFoil() + "geometry:\n  kind: foil\n";
  ExpectAt(LoadError(dir, text), LineOf(text, "geometry:"), "geometry", "does not apply");
  // foil in a propeller case: refused at its line.
  text = test::kPropellerCase + "foil:\n  thickness_ratio: 0.06\n";
  ExpectAt(LoadError(dir, text), LineOf(text, "foil:"), "foil", "does not apply");
  // The other sections of a foil_cavitation case are accepted and left out of the resolved file.
  text = SmallFoil() + "mesh:\n  chordwise_panels: 20\n";
  const RunConfig c = LoadRunConfigFromString(text, dir.path() / "case.yaml");
  EXPECT_FALSE(c.resolved["mesh"]);
  EXPECT_TRUE(c.resolved["foil"]["panels_per_side"]);
  // A propeller case's resolved file has no foil section.
  const RunConfig p = LoadRunConfigFromString(test::kPropellerCase, dir.path() / "case.yaml");
  EXPECT_FALSE(p.resolved["foil"]);
}

}  // namespace
}  // namespace hf

// Tests of studies/config/load: YAML case -> RunConfig, and every kind of bad input located at
// file:line:column with its key.
#include "studies/config/load.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::ColumnOf;
using test::LineOf;
using test::Replace;
using test::TempDir;

using test::LoadError;

/// The checks every error message must pass: file name, line, key, and a message fragment.
void ExpectError(const ConfigError& e, const std::string& file_name, int line, const std::string& key_fragment,
                 const std::string& message_fragment) {
  const std::string what = e.what();
  EXPECT_NE(what.find(file_name), std::string::npos) << what;
  EXPECT_EQ(e.line(), line) << what;
  EXPECT_NE(what.find(":" + std::to_string(line) + ":"), std::string::npos) << what;
  EXPECT_NE(e.key().find(key_fragment), std::string::npos) << "key '" << e.key() << "' in: " << what;
  EXPECT_NE(what.find("key '" + e.key() + "'"), std::string::npos) << what;
  EXPECT_NE(what.find(message_fragment), std::string::npos) << what;
}

std::vector<std::filesystem::path> ShippedCases() {
  std::vector<std::filesystem::path> cases;
  for (const auto& entry : std::filesystem::directory_iterator(test::CaseFile(""))) {
    if (entry.path().extension() == ".yaml") cases.push_back(entry.path());
  }
  std::sort(cases.begin(), cases.end());
  return cases;
}

// --- valid input ------------------------------------------------------------------------------

TEST(LoadRunConfig, EveryShippedCaseLoads) {
  const auto cases = ShippedCases();
  ASSERT_GE(cases.size(), 5u);  // dtmb4119, dtmb4119_modes, elliptic_hydrofoil, twisted_plate, curved_fan_blade
  for (const auto& c : cases) {
    EXPECT_NO_THROW({
      try {
        RunConfig cfg = LoadRunConfig(c);
        EXPECT_EQ(cfg.name, c.stem().string());
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
        throw;
      }
    }) << c;
  }
}

TEST(LoadRunConfig, Dtmb4119ReproducesTheSharedTable) {
  // Reference: studies/data/dtmb4119/geometry_10stations.csv, copied inline into the case.
  const RunConfig cfg = LoadRunConfig(test::CaseFile("dtmb4119.yaml"));
  ASSERT_TRUE(cfg.propeller.has_value());
  const PropellerParams& p = *cfg.propeller;
  EXPECT_EQ(p.blades, 3);
  EXPECT_DOUBLE_EQ(p.diameter, 0.3048);
  EXPECT_DOUBLE_EQ(p.hub_ratio, 0.2);
  EXPECT_DOUBLE_EQ(p.tip_cut, 0.995);
  EXPECT_EQ(p.section.thickness_form(), ThicknessForm::kNaca66TmbModified);
  EXPECT_EQ(p.section.meanline_form(), MeanlineForm::kNacaA08);
  EXPECT_FALSE(p.thickness_over_diameter);
  const test::CsvTable t = test::ReadCsv(test::StudiesData("dtmb4119/geometry_10stations.csv"));
  const auto r = t.Numbers("r_R");
  ASSERT_EQ(r.size(), 10u);
  EXPECT_EQ(p.chord.abscissae(), r);
  EXPECT_EQ(p.chord.values(), t.Numbers("c_D"));
  EXPECT_EQ(p.pitch.values(), t.Numbers("P_D"));
  EXPECT_EQ(p.thickness.values(), t.Numbers("tmax_c"));
  EXPECT_EQ(p.camber.values(), t.Numbers("fmax_c"));
  EXPECT_EQ(p.skew_deg.values(), t.Numbers("skew_deg"));
  EXPECT_EQ(p.rake.values(), t.Numbers("rake_D"));
  EXPECT_EQ(cfg.mesh.chordwise_panels, 40);
  EXPECT_EQ(cfg.mesh.spanwise_panels, 20);
  EXPECT_EQ(cfg.analysis, "mesh");
}

TEST(LoadRunConfig, DistributionsFileGivesTheSameBladeAsTheInlineTable) {
  // Reference: tests/data/dtmb4119_from_csv.yaml reads the same shipped CSV as the inline case.
  const RunConfig from_csv = LoadRunConfig(test::TestData("dtmb4119_from_csv.yaml"));
  const RunConfig inline_case = LoadRunConfig(test::CaseFile("dtmb4119.yaml"));
  const PropellerParams& a = *from_csv.propeller;
  const PropellerParams& b = *inline_case.propeller;
  EXPECT_EQ(a.chord.abscissae(), b.chord.abscissae());
  EXPECT_EQ(a.chord.values(), b.chord.values());
  EXPECT_EQ(a.pitch.values(), b.pitch.values());
  EXPECT_EQ(a.thickness.values(), b.thickness.values());
  EXPECT_EQ(a.camber.values(), b.camber.values());
  EXPECT_EQ(from_csv.distributions_file_lines.size(), 10u);
  EXPECT_EQ(from_csv.name, "dtmb4119_from_csv");  // default case.name = file stem
}

TEST(LoadRunConfig, FoilCasesCarryTheirNumbers) {
  // Reference: docs/validation.md S3 (elliptic hydrofoil) and S4 (curved fan blade, chord 2 R sin 0.25).
  const RunConfig s3 = LoadRunConfig(test::CaseFile("elliptic_hydrofoil.yaml"));
  ASSERT_TRUE(s3.foil.has_value());
  EXPECT_DOUBLE_EQ(s3.foil->span, 0.5);
  EXPECT_DOUBLE_EQ(s3.foil->chord, 0.125);
  EXPECT_DOUBLE_EQ(s3.foil->thickness, 0.00625);
  EXPECT_EQ(s3.foil->section.thickness_form(), ThicknessForm::kElliptic);
  EXPECT_DOUBLE_EQ(s3.material.youngs_modulus, 72e9);
  EXPECT_EQ(s3.analysis, "modal");
  const RunConfig s4 = LoadRunConfig(test::CaseFile("curved_fan_blade.yaml"));
  const double radius = 0.6096;
  EXPECT_NEAR(s4.foil->chord, 2 * radius * std::sin(0.25), 1e-6);
  EXPECT_NEAR(s4.foil->camber_over_chord, radius * (1 - std::cos(0.25)) / s4.foil->chord, 1e-6);
  EXPECT_EQ(s4.foil->section.meanline_form(), MeanlineForm::kCircularArc);
}

TEST(LoadRunConfig, DefaultsAreFilledInAndTheResolvedConfigReloadsToTheSameCase) {
  TempDir dir;
  const RunConfig cfg = LoadRunConfig(dir.Write("case.yaml", test::kPropellerCase));
  // Reference: schema defaults (MeshOptions in-class defaults, aluminium material).
  EXPECT_EQ(cfg.mesh.fe_element, FeElement::kHex20R);
  EXPECT_EQ(cfg.mesh.chordwise_spacing, Spacing::kCosine);
  EXPECT_DOUBLE_EQ(cfg.material.youngs_modulus, 75e9);
  EXPECT_TRUE(cfg.output.vtu);
  EXPECT_EQ(cfg.propeller->skew_deg.values(), std::vector<double>(5, 0.0));  // default zeros
  EXPECT_EQ(cfg.resolved["mesh"]["fe"]["element"].as<std::string>(), "hex20r");
  EXPECT_EQ(cfg.resolved["geometry"]["propeller"]["distributions"]["skew_deg"].size(), 5u);
  EXPECT_FALSE(cfg.resolved["geometry"]["foil"].IsDefined());
  EXPECT_EQ(cfg.resolved["case"]["analysis"].as<std::string>(), "mesh");

  const std::string resolved = ResolvedYaml(cfg);
  const RunConfig again = LoadRunConfig(dir.Write("again.yaml", resolved));
  EXPECT_EQ(again.name, "small_prop");
  EXPECT_EQ(again.propeller->chord.values(), cfg.propeller->chord.values());
  EXPECT_EQ(again.mesh.spanwise_panels, 6);
  const std::string twice = ResolvedYaml(again);  // the same but for the source named in line 1
  EXPECT_EQ(twice.substr(twice.find('\n')), resolved.substr(resolved.find('\n')));
}

TEST(LoadRunConfig, FullIntegrationMeshAcceptsOneSpanwiseElement) {
  // Reference: only reduced integration (hex20r) needs 2 elements per in-plane direction
  // (docs/theory.md 5.2).
  TempDir dir;
  const std::string text = Replace(Replace(test::kPropellerCase, "spanwise_panels: 6", "spanwise_panels: 1"),
                                   "mesh:\n", "mesh:\n  fe: {element: hex20}\n");
  EXPECT_NO_THROW(LoadRunConfig(dir.Write("case.yaml", text)));
}

// --- bad input: one test per kind of error -------------------------------------------------------

TEST(LoadRunConfigErrors, UnknownKeySuggestsTheClosest) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    blades: 3", "    bladess: 3");
  const ConfigError e = LoadError(dir, text);
  // Expected: "...case.yaml:7:5: key 'geometry.propeller.bladess': unknown key 'bladess'; did you mean 'blades'?"
  ExpectError(e, "case.yaml", LineOf(text, "bladess"), "geometry.propeller.bladess", "did you mean 'blades'?");
  EXPECT_EQ(e.column(), ColumnOf(text, "bladess"));
}

TEST(LoadRunConfigErrors, UnknownSectionSuggestsTheClosest) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "mesh:", "meshh:");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "meshh"), "meshh", "did you mean 'mesh'?");
}

TEST(LoadRunConfigErrors, KeyInTheWrongSectionNamesWhereItBelongs) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    blades: 3", "    blades: 3\n    chordwise_panels: 20");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "    chordwise_panels"), "chordwise_panels",
              "mesh.chordwise_panels");
}

TEST(LoadRunConfigErrors, WrongTypeInteger) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "blades: 3", "blades: abc");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "blades: abc"), "geometry.propeller.blades",
              "expected an integer, got 'abc'");
}

TEST(LoadRunConfigErrors, WrongTypeNumber) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "diameter: 0.3", "diameter: abc");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "diameter: abc"), "geometry.propeller.diameter",
              "expected a number, got 'abc'");
}

TEST(LoadRunConfigErrors, WrongTypeListElement) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "[1.0, 1.0, 1.0", "[1.0, 1.0, x1");
  const ConfigError e = LoadError(dir, text);
  ExpectError(e, "case.yaml", LineOf(text, "x1"), "pitch_over_D[2]", "expected a number, got 'x1'");
  EXPECT_EQ(e.column(), ColumnOf(text, "x1"));
}

TEST(LoadRunConfigErrors, WrongTypeSectionGivenAsScalar) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "mesh:\n  chordwise_panels: 12\n  spanwise_panels: 6\n",
                                   "mesh: 12\n");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "mesh: 12"), "mesh", "expected a mapping");
}

TEST(LoadRunConfigErrors, OutOfRangeGivesTheRangeInTheDocumentedFormat) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "blades: 3", "blades: 20");
  const auto path = dir.path() / "case.yaml";
  const ConfigError e = LoadError(dir, text);
  // Reference: the message format of docs/conventions.md 6.
  const std::string expected = path.string() + ":" + std::to_string(LineOf(text, "blades: 20")) + ":" +
                               std::to_string(ColumnOf(text, "20")) +
                               ": key 'geometry.propeller.blades': value 20 is outside the allowed range [1, 12]";
  EXPECT_EQ(std::string(e.what()), expected);
}

TEST(LoadRunConfigErrors, OutOfRangeOpenInterval) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "hub_ratio: 0.2", "hub_ratio: 0.6");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "hub_ratio"), "geometry.propeller.hub_ratio",
              "value 0.6 is outside the allowed range (0, 0.6)");
}

TEST(LoadRunConfigErrors, BadEnumValueSuggests) {
  TempDir dir;
  const std::string text =
      Replace(test::kPropellerCase, "    hub_ratio: 0.2", "    hub_ratio: 0.2\n    section: {thickness: naca66}");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "section:"), "geometry.propeller.section.thickness",
              "did you mean 'naca66_tmb'?");
}

TEST(LoadRunConfigErrors, MissingRequiredKey) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "  kind: propeller\n", "");
  // Located at the nearest existing parent, 'geometry:'.
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "geometry:"), "geometry.kind", "required key is missing");
}

TEST(LoadRunConfigErrors, MissingRequiredDistribution) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "      pitch_over_D: [1.0, 1.0, 1.0, 1.0, 1.0]\n", "");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "distributions:"),
              "geometry.propeller.distributions.pitch_over_D", "required key is missing");
}

TEST(LoadRunConfigErrors, YamlSyntaxError) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "blades: 3", "blades: [3");
  const ConfigError e = LoadError(dir, text);
  EXPECT_NE(std::string(e.what()).find("case.yaml"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  // yaml-cpp reports an unclosed flow sequence where it finds the next mapping key.
  EXPECT_GE(e.line(), LineOf(text, "blades: [3"));
  EXPECT_LE(e.line(), LineOf(text, "blades: [3") + 1);
}

TEST(LoadRunConfigErrors, YamlSyntaxErrorBadIndentation) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    diameter: 0.3", "      diameter: 0.3");
  const ConfigError e = LoadError(dir, text);
  EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), LineOf(text, "      diameter")) << e.what();
}

TEST(LoadRunConfigErrors, DuplicateKey) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    blades: 3", "    blades: 3\n    blades: 4");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "blades: 4"), "geometry.propeller.blades",
              "duplicate key");
}

TEST(LoadRunConfigErrors, UnequalListLengths) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "pitch_over_D: [1.0, 1.0, 1.0, 1.0, 1.0]",
                                   "pitch_over_D: [1.0, 1.0, 1.0, 1.0]");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "pitch_over_D"),
              "geometry.propeller.distributions.pitch_over_D", "has 4 values but r_over_R");
}

TEST(LoadRunConfigErrors, RNotIncreasing) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "[0.2, 0.4, 0.6, 0.8, 1.0]", "[0.2, 0.6, 0.5, 0.8, 1.0]");
  const ConfigError e = LoadError(dir, text);
  ExpectError(e, "case.yaml", LineOf(text, "r_over_R"), "geometry.propeller.distributions.r_over_R[2]",
              "must increase strictly");
  EXPECT_EQ(e.column(), ColumnOf(text, "0.5, 0.8"));  // the offending element
}

TEST(LoadRunConfigErrors, ChordZeroInsideTheBlade) {
  // Raised by PropellerParams::Validate (parametrization), located by the loader.
  TempDir dir;
  const std::string text =
      Replace(test::kPropellerCase, "[0.30, 0.40, 0.45, 0.40, 0.20]", "[0.30, 0.40, 0.00, 0.40, 0.20]");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "chord_over_D"), "distributions.chord_over_D",
              "chord");
}

TEST(LoadRunConfigErrors, ThicknessNotBelowChord) {
  // t0/c = 1.2 at the second station: outside the schema range [0, 1) of distributions.thickness.
  TempDir dir;
  const std::string text =
      Replace(test::kPropellerCase, "[0.20, 0.12, 0.08, 0.05, 0.04]", "[0.20, 1.20, 0.08, 0.05, 0.04]");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "thickness:"), "distributions.thickness[1]",
              "value 1.20 is outside the allowed range [0, 1)");
  // t0/D = 0.5 on a chord c/D = 0.4 (t0/c = 1.25): raised by PropellerParams::Validate.
  const std::string over_d = Replace(Replace(text, "1.20, 0.08", "0.50, 0.08"), "    hub_ratio: 0.2",
                                     "    hub_ratio: 0.2\n    thickness_reference: diameter");
  ExpectError(LoadError(dir, over_d), "case.yaml", LineOf(over_d, "thickness:"), "distributions.thickness", "t0");
}

TEST(LoadRunConfigErrors, FoilThicknessNotBelowChord) {
  // t0 = 0.2 m on a 0.125 m chord: raised by FoilParams::Validate.
  TempDir dir;
  const std::string text = Replace(test::kFoilCase, "thickness: 0.00625", "thickness: 0.2");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "thickness: 0.2"), "geometry.foil.thickness", "t0");
}

TEST(LoadRunConfigErrors, ChordwisePanelsOdd) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "chordwise_panels: 12", "chordwise_panels: 21");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "chordwise_panels"), "mesh.chordwise_panels", "even");
}

TEST(LoadRunConfigErrors, ChordwisePanelsTooSmall) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "chordwise_panels: 12", "chordwise_panels: 2");
  // Reference: schema mesh.chordwise_panels "even, [4, 400]" (MeshOptions::Validate).
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "chordwise_panels"), "mesh.chordwise_panels",
              "value 2 is outside the allowed range [4, 400]");
}

TEST(LoadRunConfigErrors, ReducedIntegrationMeshNeedsTwoSpanwiseElements) {
  // hex20r (the default) with MR = 1: raised by MeshOptions::Validate.
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "spanwise_panels: 6", "spanwise_panels: 1");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "spanwise_panels"), "mesh.spanwise_panels",
              "one-layer hex20r");
}

TEST(LoadRunConfigErrors, TipCutNotAboveHubRatio) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    hub_ratio: 0.2", "    hub_ratio: 0.2\n    tip_cut: 0.15");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "tip_cut"), "geometry.propeller.tip_cut",
              "must be greater than hub_ratio");
}

TEST(LoadRunConfigErrors, FoilSectionInAPropellerCase) {
  TempDir dir;
  const std::string with_foil = Replace(test::kPropellerCase, "mesh:", "  foil:\n    span: 1.0\nmesh:");
  ExpectError(LoadError(dir, with_foil), "case.yaml", LineOf(with_foil, "  foil:"), "geometry.foil", "does not apply");
}

TEST(LoadRunConfigErrors, DistributionsFileAndInlineListsTogether) {
  TempDir dir;
  const std::string text = Replace(test::kPropellerCase, "    distributions:\n",
                                   "    distributions_file: table.csv\n    distributions:\n");
  ExpectError(LoadError(dir, text), "case.yaml", LineOf(text, "distributions_file"),
              "geometry.propeller.distributions_file", "not both");
}

TEST(LoadRunConfigErrors, BadNumberInTheDistributionsFileNamesTheCsvLine) {
  // Reference: tests/data/bad_distributions.csv line 5 holds '0.4x5' in column c_D.
  try {
    LoadRunConfig(test::TestData("bad_distributions.yaml"));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file().filename(), "bad_distributions.csv") << e.what();
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a number, got '0.4x5'"), std::string::npos) << e.what();
  }
}

TEST(LoadRunConfigErrors, EmptyAndMissingFiles) {
  TempDir dir;
  const ConfigError empty = LoadError(dir, "# nothing here\n");
  EXPECT_NE(std::string(empty.what()).find("empty"), std::string::npos) << empty.what();
  try {
    LoadRunConfig(dir.path() / "no_such_case.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_case.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

TEST(LocateInputError, MapsAKeyToItsListElement) {
  TempDir dir;
  const RunConfig cfg = LoadRunConfig(dir.Write("case.yaml", test::kPropellerCase));
  const ConfigError e = LocateInputError(cfg, InputError("geometry.propeller.distributions.thickness[3]", "bad t0"));
  EXPECT_EQ(e.line(), LineOf(test::kPropellerCase, "thickness:"));
  EXPECT_EQ(e.column(), ColumnOf(test::kPropellerCase, "0.05, 0.04"));
  // An absent key is reported at its nearest existing parent.
  const ConfigError w = LocateInputError(cfg, InputError("mesh.wake.enabled", "no wake on a blunt TE"));
  EXPECT_EQ(w.line(), LineOf(test::kPropellerCase, "mesh:"));
  EXPECT_EQ(w.key(), "mesh.wake.enabled");
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

TEST(LoadRunConfig, WakePitchTable) {
  // mesh.wake.pitch: table with table_r_over_R / table_pitch_over_D reaches MeshOptions; a table
  // of unequal length is an error located at the pitch list.
  std::ifstream is(test::CaseFile("dtmb4119.yaml"));
  std::stringstream ss;
  ss << is.rdbuf();
  const std::string base = ss.str();
  const std::string ok = base + "\n  wake: {pitch: table, table_r_over_R: [0.2, 1.0], table_pitch_over_D: [1.0, 1.1]}\n";
  const RunConfig cfg = LoadRunConfigFromString(ok, "wake_table.yaml");
  EXPECT_EQ(cfg.mesh.wake.pitch, "table");
  EXPECT_EQ(cfg.mesh.wake.table_pitch_over_D, (std::vector<double>{1.0, 1.1}));
  const std::string bad = base + "\n  wake: {pitch: table, table_r_over_R: [0.2, 1.0], table_pitch_over_D: [1.0]}\n";
  try {
    LoadRunConfigFromString(bad, "wake_bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.wake.table_pitch_over_D"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hf

// The optimize: section of a case file (studies/config/load.cpp, schema.cpp): every bad input is a
// ConfigError located at file:line:column naming the key and what is allowed; a valid case
// (studies/frequency_avoidance.yaml) loads with its values and round-trips through ResolvedYaml.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "studies/config/load.hpp"
#include "studies/config/schema.hpp"
#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::ColumnOf;
using test::LineOf;
using test::Replace;

const char* const kSource = "optimize_case.yaml";

/// studies/frequency_avoidance.yaml, the shipped complete optimisation case.
std::string StudyCase() { return test::Slurp(std::filesystem::path(HF_CASES_DIR).parent_path() / "frequency_avoidance.yaml"); }

const std::string kVar0 = "    - {name: thickness, quantity: thickness, mode: scale, lower: 0.8, upper: 1.5}";
const std::string kVar2 = "    - {name: pitch, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}";

/// The ConfigError of loading `text` (a test failure if there is none).
ConfigError ErrorOf(const std::string& text) {
  try {
    LoadRunConfigFromString(text, kSource);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return ConfigError(kSource, 0, 0, "", "no error");
}

/// what() = "optimize_case.yaml:LINE:COL: key 'KEY': MESSAGE" with the given line (and column when
/// > 0), the key exactly, and every fragment in the message.
void ExpectError(const ConfigError& e, int line, int column, const std::string& key, const std::vector<std::string>& fragments) {
  const std::string what = e.what();
  EXPECT_EQ(e.key(), key) << what;
  EXPECT_EQ(e.line(), line) << what;
  if (column > 0) {
    EXPECT_EQ(e.column(), column) << what;
  }
  const std::string head = std::string(kSource) + ":" + std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": key '" + key + "': ";
  EXPECT_EQ(what.rfind(head, 0), 0u) << "expected to start with '" << head << "': " << what;
  for (const std::string& f : fragments) EXPECT_NE(what.find(f), std::string::npos) << "'" << f << "' not in: " << what;
}

// ------------------------------------------------------------------------------------ valid case

TEST(OptimizeConfig, TheShippedStudyLoadsWithItsValues) {
  // Reference: studies/frequency_avoidance.yaml (values as written) and the schema defaults of the
  // keys it leaves out (run_config.hpp: ks_rho 50, central differences with step 1e-3).
  const RunConfig c = LoadRunConfigFromString(StudyCase(), kSource);
  const OptimizeConfig& o = c.optimize;
  EXPECT_EQ(c.analysis, "optimize");
  EXPECT_EQ(o.driver, "nlopt:LD_SLSQP");
  EXPECT_EQ(o.compare_driver, "ipopt");
  EXPECT_EQ(o.problem.objective, DesignFunctional::kMass);
  EXPECT_EQ(o.driver_options.max_evaluations, 40);
  EXPECT_EQ(o.problem.kt.mode, ThrustConstraint::Mode::kBand);
  EXPECT_DOUBLE_EQ(o.problem.kt.tolerance, 0.01);
  EXPECT_DOUBLE_EQ(o.problem.ks_max_ratio, 1.05);
  EXPECT_TRUE(o.problem.frequencies);
  EXPECT_EQ(o.problem.windows.tracked_modes, (std::vector<int>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(o.problem.windows.margin, 0.10);
  EXPECT_EQ(o.problem.windows.shaft_orders, (std::vector<int>{1, 2}));
  EXPECT_EQ(o.problem.windows.blade_orders, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_DOUBLE_EQ(o.problem.windows.rpm_min, 1030);
  EXPECT_DOUBLE_EQ(o.problem.windows.rpm_max, 1070);
  EXPECT_DOUBLE_EQ(o.problem.design.ks_rho, 50.0);
  EXPECT_TRUE(o.problem.gradient.central);
  EXPECT_DOUBLE_EQ(o.problem.gradient.step, 1e-3);
  const std::vector<PropellerVariable>& v = o.problem.design.variables;
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].name, "thickness");
  EXPECT_EQ(v[0].blade.index, -1);  // default: all stations
  EXPECT_EQ(v[1].name, "thickness_root");
  EXPECT_EQ(v[1].blade.index, 0);
  EXPECT_EQ(v[1].blade.mode, BladeVariable::Mode::kScale);
  EXPECT_DOUBLE_EQ(v[1].lower, 0.7);
  EXPECT_DOUBLE_EQ(v[1].upper, 1.6);
  EXPECT_EQ(v[2].blade.quantity, BladeQuantity::kPitch);
  EXPECT_EQ(v[2].blade.mode, BladeVariable::Mode::kOffset);
  EXPECT_DOUBLE_EQ(v[2].lower, -0.05);
}

TEST(OptimizeConfig, ModeDefaultsAndTheLinearMode) {
  // Reference: load.cpp/schema — mode absent: offset for a blade quantity, scale for youngs_modulus;
  // linear is accepted.
  const std::string text = Replace(StudyCase(), kVar2,
                                   "    - {name: pitch, quantity: pitch, lower: -0.05, upper: 0.05}\n"
                                   "    - {name: skew, quantity: skew, mode: linear, lower: -10, upper: 20}\n"
                                   "    - {name: E, quantity: youngs_modulus, lower: 0.5, upper: 2}");
  const RunConfig c = LoadRunConfigFromString(text, kSource);
  const std::vector<PropellerVariable>& v = c.optimize.problem.design.variables;
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[2].blade.mode, BladeVariable::Mode::kOffset);
  EXPECT_EQ(v[3].blade.mode, BladeVariable::Mode::kLinear);
  EXPECT_TRUE(v[4].youngs_modulus);  // a scale factor on E
  EXPECT_DOUBLE_EQ(v[4].initial(), 1.0);
}

/// Every optimize.* key tied to a field has the same value in both (the schema's accessors, so a new
/// key is compared without a new line here), and so have the design variables.
void ExpectSameOptimize(const RunConfig& ca, const RunConfig& cb) {
  int compared = 0;
  for (const KeySpec& k : Schema()) {
    if (!k.value || k.path.rfind("optimize.", 0) != 0) continue;
    YAML::Emitter ea, eb;
    ea << k.value(ca);
    eb << k.value(cb);
    EXPECT_EQ(std::string(ea.c_str()), std::string(eb.c_str())) << k.path;
    ++compared;
  }
  EXPECT_GE(compared, 30);  // driver, compare_driver and the 29 of the problem and the driver options
  const OptimizeConfig& a = ca.optimize;
  const OptimizeConfig& b = cb.optimize;
  ASSERT_EQ(a.problem.design.variables.size(), b.problem.design.variables.size());
  for (std::size_t i = 0; i < a.problem.design.variables.size(); ++i) {
    const PropellerVariable &va = a.problem.design.variables[i], &vb = b.problem.design.variables[i];
    EXPECT_EQ(va.name, vb.name) << i;
    EXPECT_EQ(va.youngs_modulus, vb.youngs_modulus) << i;
    EXPECT_EQ(va.blade.quantity, vb.blade.quantity) << i;
    EXPECT_EQ(va.blade.index, vb.blade.index) << i;
    EXPECT_EQ(va.blade.mode, vb.blade.mode) << i;
    EXPECT_EQ(va.lower, vb.lower) << i;
    EXPECT_EQ(va.upper, vb.upper) << i;
  }
}

TEST(OptimizeConfig, TheResolvedYamlLoadsToTheSameOptimizeSettings) {
  // Reference: load.hpp, ResolvedYaml is "runnable as it stands": loaded again it gives the same
  // optimize settings, bitwise (numbers are written with round-trip precision), variables included;
  // and resolving twice gives the same text but for the source named in line 1 (what --resume
  // compares). Non-default values everywhere the study leaves defaults, to exercise them too.
  std::string text = Replace(StudyCase(), "  max_evaluations: 40\n",
                             "  max_evaluations: 40\n  ks_rho: 37.5\n  stress: max_principal\n  constraint_tolerance: 3.0e-6\n"
                             "  gradient: {scheme: forward, step: 0.002, analytic_frequencies: false, threads: 2}\n"
                             "  mass: {max_ratio: 1.2}\n  ftol_rel: 1.0e-7\n");
  text = Replace(text, kVar2,
                 kVar2 + "\n    - {name: skew, quantity: skew, mode: linear, lower: -7.25, upper: 12.125}"
                         "\n    - {name: E, quantity: youngs_modulus, lower: 0.3333333333333333, upper: 2}");
  const RunConfig a = LoadRunConfigFromString(text, kSource);
  const std::string resolved = ResolvedYaml(a);
  const RunConfig b = LoadRunConfigFromString(resolved, "again.yaml");
  ExpectSameOptimize(a, b);
  EXPECT_EQ(b.optimize.problem.design.variables.size(), 5u);
  EXPECT_EQ(b.optimize.problem.design.variables[4].lower, 0.3333333333333333);
  EXPECT_EQ(b.optimize.problem.design.stress, StressMeasure::kMaxPrincipal);
  EXPECT_EQ(b.analysis, "optimize");
  EXPECT_EQ(b.flow.rpm, a.flow.rpm);
  const std::string twice = ResolvedYaml(b);
  EXPECT_EQ(twice.substr(twice.find('\n')), resolved.substr(resolved.find('\n')));
}

TEST(OptimizeConfig, NoCompareDriverStaysNone) {
  // compare_driver is optional: absent, it is "" and the resolved YAML leaves it out (not "").
  const RunConfig a = LoadRunConfigFromString(Replace(StudyCase(), "  compare_driver: ipopt\n", ""), kSource);
  EXPECT_EQ(a.optimize.compare_driver, "");
  const RunConfig b = LoadRunConfigFromString(ResolvedYaml(a), "again.yaml");
  EXPECT_EQ(b.optimize.compare_driver, "");
}

// ------------------------------------------------------------------------------- variable entries

TEST(OptimizeConfigErrors, UnknownKeyOfAVariableSuggestsTheClosest) {
  // Reference: load.cpp CheckVariables — the key, the allowed keys, did you mean; at the key.
  const std::string text = Replace(StudyCase(), "lower: 0.8, upper: 1.5}", "lower: 0.8, uper: 1.5}");
  ExpectError(ErrorOf(text), LineOf(text, "uper"), ColumnOf(text, "uper"), "optimize.variables[0].uper",
              {"unknown key 'uper'", "allowed: name, quantity, index, mode, lower, upper", "did you mean 'upper'?"});
}

TEST(OptimizeConfigErrors, UnknownQuantityListsTheAllowedOnes) {
  // Reference: schema note of optimize.variables (chord ... youngs_modulus); at the value.
  const std::string text = Replace(StudyCase(), kVar0, "    - {name: thickness, quantity: thicknes, mode: scale, lower: 0.8, upper: 1.5}");
  ExpectError(ErrorOf(text), LineOf(text, "thicknes,"), ColumnOf(text, "thicknes,"), "optimize.variables[0].quantity",
              {"unknown quantity 'thicknes'", "chord, pitch, skew, rake, camber, thickness, youngs_modulus",
               "did you mean 'thickness'?"});
}

TEST(OptimizeConfigErrors, ModeMustBeOffsetScaleOrLinear) {
  // Reference: schema note of optimize.variables, mode: offset|scale|linear; at the value.
  const std::string text = Replace(StudyCase(), kVar2, "    - {name: pitch, quantity: pitch, mode: shift, lower: -0.05, upper: 0.05}");
  ExpectError(ErrorOf(text), LineOf(text, "shift"), ColumnOf(text, "shift"), "optimize.variables[2].mode",
              {"mode 'shift'", "offset, scale, linear"});
}

TEST(OptimizeConfigErrors, LowerAboveUpperNamesTheVariableAndBothBounds) {
  // The message names the variable and both bounds as written; located at the lower bound.
  const std::string text = Replace(StudyCase(), kVar2, "    - {name: pitch, quantity: pitch, mode: offset, lower: 0.05, upper: -0.05}");
  ExpectError(ErrorOf(text), LineOf(text, "lower: 0.05,"), ColumnOf(text, "0.05, upper: -0.05"), "optimize.variables[2].lower",
              {"lower bound 0.05", "'pitch'", "upper bound -0.05"});
}

TEST(OptimizeConfigErrors, DuplicateVariableNamesNameTheFirstEntry) {
  // Names appear in history.csv and the summary: unique; the error names the earlier entry.
  const std::string text = Replace(StudyCase(), kVar2, "    - {name: thickness, quantity: pitch, mode: offset, lower: -0.05, upper: 0.05}");
  const int line = LineOf(text, "{name: thickness, quantity: pitch");
  ExpectError(ErrorOf(text), line, 0, "optimize.variables[2].name", {"'thickness' is used twice", "first in entry 0"});
}

TEST(OptimizeConfigErrors, MissingRequiredKeysOfAVariable) {
  // Reference: load.cpp — name, quantity, lower and upper are required (index and mode have
  // defaults); the error is located at the entry.
  for (const char* dropped : {"name: pitch, ", "quantity: pitch, ", "lower: -0.05, ", ", upper: 0.05"}) {
    const std::string drop = dropped;
    std::string entry = kVar2;
    entry = Replace(entry, drop, "");
    const std::string text = Replace(StudyCase(), kVar2, entry);
    std::string req = drop;
    req.erase(0, req.find_first_not_of(", "));
    req = req.substr(0, req.find(':'));
    SCOPED_TRACE(req);
    ExpectError(ErrorOf(text), LineOf(text, entry), 0, "optimize.variables[2]." + req,
                {"required key '" + req + "' of a design variable is missing"});
  }
}

TEST(OptimizeConfigErrors, BadIndexAndBoundValues) {
  // A station index must be an integer >= -1; bounds finite numbers.
  {
    const std::string text = Replace(StudyCase(), "index: 0,", "index: 1.5,");
    ExpectError(ErrorOf(text), LineOf(text, "index: 1.5"), ColumnOf(text, "1.5,"), "optimize.variables[1].index",
                {"station index >= 0, or -1 for all stations", "'1.5'"});
  }
  {
    const std::string text = Replace(StudyCase(), "index: 0,", "index: -2,");
    ExpectError(ErrorOf(text), LineOf(text, "index: -2"), 0, "optimize.variables[1].index", {"-1 for all stations"});
  }
  {
    const std::string text = Replace(StudyCase(), "upper: 1.6}", "upper: .inf}");
    ExpectError(ErrorOf(text), LineOf(text, ".inf"), ColumnOf(text, ".inf"), "optimize.variables[1].upper",
                {"expected a finite number", "'.inf'"});
  }
}

TEST(OptimizeConfigErrors, VariablesMustBeAListOfMappings) {
  // Reference: load.cpp CheckVariables — a list of mappings {name, quantity, index, mode, lower, upper}.
  {
    const std::string text = Replace(StudyCase(), kVar0, "    - thickness");
    ExpectError(ErrorOf(text), LineOf(text, "    - thickness"), 0, "optimize.variables[0]", {"expected a mapping"});
  }
  {
    const std::size_t at = StudyCase().find("  variables:");
    const std::string text = StudyCase().substr(0, at) + "  variables: thickness\n";
    ExpectError(ErrorOf(text), LineOf(text, "variables: thickness"), 0, "optimize.variables", {"expected a list of design variables"});
  }
}

TEST(OptimizeConfigErrors, BoundsWithoutTheStartValueAreRefusedWhenLoading) {
  // Reference: commands.hpp — `run` validates the case completely before it writes anything and
  // `check` is that validation; PropellerDesignSetup::Validate defines what is valid: bounds
  // containing 0 (offset, linear) or 1 (scale), index in [-1, stations - 1], E as a scale factor.
  struct Case {
    std::string entry, key;
  };
  const std::vector<Case> cases = {
      {"    - {name: pitch, quantity: pitch, mode: offset, lower: 0.01, upper: 0.05}", "optimize.variables[2]"},
      {"    - {name: pitch, quantity: pitch, mode: scale, lower: -0.05, upper: 0.05}", "optimize.variables[2]"},
      {"    - {name: pitch, quantity: pitch, index: 10, mode: offset, lower: -0.05, upper: 0.05}", "optimize.variables[2]"},
      {"    - {name: pitch, quantity: youngs_modulus, mode: offset, lower: -0.05, upper: 0.05}", "optimize.variables[2]"},
  };
  for (const Case& c : cases) {
    const std::string text = Replace(StudyCase(), kVar2, c.entry);
    const ConfigError e = ErrorOf(text);
    EXPECT_EQ(e.key().rfind(c.key, 0), 0u) << e.what();
    EXPECT_EQ(e.line(), LineOf(text, c.entry)) << e.what();  // at the entry, not at 'optimize:'
  }
}

// ------------------------------------------------------------------------------ other optimize keys

TEST(OptimizeConfigErrors, UnknownDriverSuggestsTheClosest) {
  // Reference: schema.cpp, optimize.driver allowed values (the six MakeDriver names).
  const std::string text = Replace(StudyCase(), "driver: nlopt:LD_SLSQP", "driver: nlopt:LD_SLSQPX");
  ExpectError(ErrorOf(text), LineOf(text, "LD_SLSQPX"), ColumnOf(text, "nlopt:LD_SLSQPX"), "optimize.driver",
              {"'nlopt:LD_SLSQPX' is not one of", "nlopt:LD_MMA", "nlopt:LN_COBYLA", "ipopt", "did you mean 'nlopt:LD_SLSQP'?"});
}

TEST(OptimizeConfigErrors, UnknownCompareDriver) {
  // Same allowed values as optimize.driver (schema.cpp); did-you-mean on the value.
  const std::string text = Replace(StudyCase(), "compare_driver: ipopt", "compare_driver: ipopt3");
  ExpectError(ErrorOf(text), LineOf(text, "ipopt3"), ColumnOf(text, "ipopt3"), "optimize.compare_driver",
              {"'ipopt3' is not one of", "did you mean 'ipopt'?"});
}

TEST(OptimizeConfigErrors, UnknownObjectiveListsTheFunctionals) {
  // Reference: schema.cpp optimize.objective allowed values (ParseDesignFunctional's four names).
  const std::string text = Replace(StudyCase(), "objective: mass", "objective: weight");
  ExpectError(ErrorOf(text), LineOf(text, "weight"), ColumnOf(text, "weight"), "optimize.objective",
              {"'weight' is not one of: mass, ks_stress, kt, force_harmonic"});
}

TEST(OptimizeConfigErrors, UnknownOptimizeKeySuggestsTheClosest) {
  // A misspelt key of the optimize section: the closest schema key is suggested.
  const std::string text = Replace(StudyCase(), "  max_evaluations: 40", "  max_evaluation: 40");
  ExpectError(ErrorOf(text), LineOf(text, "max_evaluation:"), ColumnOf(text, "max_evaluation:"), "optimize.max_evaluation",
              {"did you mean 'max_evaluations'?"});
}

TEST(OptimizeConfigErrors, OutOfRangeValuesGiveTheRange) {
  // Reference: schema.cpp ranges (max_evaluations [1, 100000], margin [0, 0.5), modes [1, 50]).
  {
    const std::string text = Replace(StudyCase(), "max_evaluations: 40", "max_evaluations: 0");
    // The loader prints the bound 100000 in the shortest %g form, "1e+05" (same number).
    const ConfigError e = ErrorOf(text);
    ExpectError(e, LineOf(text, "max_evaluations: 0"), ColumnOf(text, "0\n  kt"), "optimize.max_evaluations",
                {"value 0 is outside the allowed range [1, "});
    const std::string what = e.what();
    EXPECT_TRUE(what.find("[1, 100000]") != std::string::npos || what.find("[1, 1e+05]") != std::string::npos) << what;
  }
  {
    const std::string text = Replace(StudyCase(), "margin: 0.10", "margin: 0.5");
    ExpectError(ErrorOf(text), LineOf(text, "margin: 0.5"), 0, "optimize.frequencies.margin",
                {"value 0.5 is outside the allowed range [0, 0.5)"});
  }
  {
    const std::string text = Replace(StudyCase(), "modes: [1, 2, 3]", "modes: [1, 0, 3]");
    ExpectError(ErrorOf(text), LineOf(text, "modes: [1, 0"), ColumnOf(text, "0, 3]"), "optimize.frequencies.modes[1]",
                {"value 0 is outside the allowed range [1, 50]"});
  }
}

TEST(OptimizeConfigErrors, NonIntegerModeNumber) {
  // Mode numbers are whole numbers (the schema type is a list of whole numbers; the walk over the schema checks).
  const std::string text = Replace(StudyCase(), "modes: [1, 2, 3]", "modes: [1, 2.5, 3]");
  ExpectError(ErrorOf(text), LineOf(text, "2.5"), ColumnOf(text, "2.5"), "optimize.frequencies.modes[1]",
              {"expected a whole number, got 2.5"});
}

TEST(OptimizeConfigErrors, RpmRangeMustContainTheDesignRpm) {
  // Reference: load.cpp — the operating range [rpm_min, rpm_max] must contain flow.rpm (1050).
  const std::string text = Replace(StudyCase(), "rpm_min: 1030", "rpm_min: 1060");
  ExpectError(ErrorOf(text), LineOf(text, "rpm_min: 1060"), 0, "optimize.frequencies.rpm_min",
              {"[1060, 1070]", "must contain flow.rpm = 1050"});
  const std::string high = Replace(StudyCase(), "rpm_max: 1070", "rpm_max: 1040");
  ExpectError(ErrorOf(high), LineOf(high, "rpm_min: 1030"), 0, "optimize.frequencies.rpm_min",
              {"[1030, 1040]", "must contain flow.rpm = 1050"});
  // Without rpm_min, the error names rpm_max.
  const std::string only_max = Replace(Replace(StudyCase(), "    rpm_min: 1030\n", ""), "rpm_max: 1070", "rpm_max: 1040");
  ExpectError(ErrorOf(only_max), LineOf(only_max, "rpm_max: 1040"), 0, "optimize.frequencies.rpm_max", {"[1050, 1040]"});
}

TEST(OptimizeConfigErrors, AnOptimisationNeedsVariables) {
  // Reference: schema note "required for optimize"; located at the nearest parent, 'optimize:'.
  const std::string study = StudyCase();
  const std::string text = study.substr(0, study.find("  variables:"));
  ExpectError(ErrorOf(text), LineOf(text, "optimize:"), 0, "optimize.variables", {"required key is missing"});
  // Another analysis does not need them.
  EXPECT_NO_THROW(LoadRunConfigFromString(Replace(text, "analysis: optimize", "analysis: mesh"), kSource));
}

TEST(OptimizeConfigErrors, AnOptimisationNeedsAPropeller) {
  // Reference: load.cpp — analysis optimize needs geometry.kind: propeller; located at case.analysis.
  const std::string text = test::kFoilCase +
                           "case: {analysis: optimize}\nflow: {rpm: 600}\noptimize:\n  variables:\n"
                           "    - {name: t, quantity: thickness, mode: scale, lower: 0.8, upper: 1.2}\n";
  ExpectError(ErrorOf(text), LineOf(text, "case:"), 0, "case.analysis", {"analysis 'optimize' needs geometry.kind: propeller"});
}

TEST(OptimizeConfigErrors, AnOptimisationNeedsTheWakeAndAShaftSpeed) {
  // Reference: load.cpp — the steady BEM needs the trailing wake and flow.rpm > 0.
  {
    const std::string text = Replace(StudyCase(), "wake: {enabled: true,", "wake: {enabled: false,");
    ExpectError(ErrorOf(text), LineOf(text, "enabled: false"), 0, "mesh.wake.enabled", {"needs the trailing wake"});
  }
  {
    const std::string text = Replace(StudyCase(), "  rpm: 1050\n", "");
    const ConfigError e = ErrorOf(text);
    EXPECT_EQ(e.key(), "flow.rpm") << e.what();
    EXPECT_NE(std::string(e.what()).find("flow.rpm > 0"), std::string::npos) << e.what();
  }
}

TEST(OptimizeConfigErrors, AForceFunctionalNeedsTheForceHarmonic) {
  // Reference: load.cpp — objective force_harmonic needs optimize.force_harmonic.enabled: true.
  const std::string text = Replace(StudyCase(), "objective: mass", "objective: force_harmonic");
  const ConfigError e = ErrorOf(text);
  EXPECT_EQ(e.key(), "optimize.force_harmonic.enabled") << e.what();
  EXPECT_NE(std::string(e.what()).find("optimize.force_harmonic.enabled: true"), std::string::npos) << e.what();
  EXPECT_GT(e.line(), 0) << e.what();
}

}  // namespace
}  // namespace hf

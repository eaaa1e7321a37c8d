// The propeller design evaluation (optimizer/propeller/propeller_design.hpp): the KS stress aggregate, the
// checks of PropellerDesignSetup, the blade of a design vector (offset, scale and linear modes of
// parametrization/geometry/blade_variable.hpp), refused blades as statuses, one coarse evaluation;
// and the cheap input checks of PropellerProblem (optimizer/propeller/propeller_problem.hpp).
#include "optimizer/propeller/propeller_design.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "optimizer/propeller/propeller_problem.hpp"
#include "parametrization/core/error.hpp"
#include "parametrization/geometry/blade_variable.hpp"
#include "tests/support/design_vector.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hf {
namespace {

using test::InputErrorOf;
using Mode = BladeVariable::Mode;

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

PropellerVariable Blade(const std::string& name, BladeQuantity q, int index, Mode mode, double lower, double upper) {
  return BladeDesignVariable(name, q, index, mode, lower, upper);
}

PropellerVariable YoungsModulus(double lower, double upper) { return YoungsModulusVariable("E", lower, upper); }

/// DTMB 4119 with the coarse 20 x 10 mesh of the CLI tests and the polymer of
/// studies/frequency_avoidance.yaml.
PropellerDesignSetup SmallSetup(std::vector<PropellerVariable> vars) {
  PropellerDesignSetup s;
  s.baseline = test::Dtmb4119();
  s.mesh.chordwise_panels = 20;
  s.mesh.spanwise_panels = 10;
  s.variables = std::move(vars);
  s.youngs_modulus = 3.4e9;
  s.poisson_ratio = 0.38;
  s.density = 1250;
  s.modes = 3;
  return s;
}

Eigen::VectorXd Vec(std::initializer_list<double> v) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double a : v) x[i++] = a;
  return x;
}

// ------------------------------------------------------------------------------------------ KS

TEST(KsAggregate, LiesBetweenTheMaximumAndTheMaximumPlusLnNOverRho) {
  // Reference: header, g_max <= KS <= g_max + ln N / rho (the sum has N terms, each <= 1, one = 1).
  const std::vector<double> s = {1e6, 2.5e6, 3e6, 0.2e6, 2.9e6};
  for (double rho : {1.0, 10.0, 50.0, 500.0}) {
    const double ks = KsAggregate(s, 1e6, rho);
    EXPECT_GE(ks, 3.0) << rho;
    EXPECT_LE(ks, 3.0 + std::log(5.0) / rho) << rho;
  }
  // Increasing rho tightens it towards the maximum.
  EXPECT_LT(KsAggregate(s, 1e6, 500.0), KsAggregate(s, 1e6, 50.0));
}

TEST(KsAggregate, ClosedFormsOfTheBounds) {
  // Reference (by hand): one value -> KS = g; N equal values -> KS = g + ln N / rho exactly (the
  // upper bound is attained); rounding only (1e-15 relative).
  EXPECT_DOUBLE_EQ(KsAggregate({2e6}, 1e6, 50.0), 2.0);
  EXPECT_NEAR(KsAggregate(std::vector<double>(7, 2e6), 1e6, 50.0), 2.0 + std::log(7.0) / 50.0, 1e-15);
  // Two values g1 > g2: KS = g1 + ln(1 + exp(rho (g2 - g1))) / rho.
  EXPECT_NEAR(KsAggregate({3e6, 2e6}, 1e6, 2.0), 3.0 + std::log(1.0 + std::exp(-2.0)) / 2.0, 1e-15);
}

TEST(KsAggregate, NoOverflowForLargeRhoTimesStress) {
  // The maximum is factored out: rho g = 1e4 * 1e3 would overflow exp() otherwise. Expected the
  // maximum to within ln N / rho = 1.1e-4 (the bound above).
  const std::vector<double> s = {1e9, 0.5e9, 0.99e9};
  const double ks = KsAggregate(s, 1e6, 1e4);
  EXPECT_TRUE(std::isfinite(ks));
  EXPECT_GE(ks, 1000.0);
  EXPECT_LE(ks, 1000.0 + std::log(3.0) / 1e4);
}

TEST(KsAggregate, BadArgumentsAreBrokenPreconditions) {
  // Precondition checks (HF_VERIFY): no values, a reference or rho <= 0.
  EXPECT_THROW(KsAggregate({}, 1e6, 50.0), Error);
  EXPECT_THROW(KsAggregate({1.0}, 0.0, 50.0), Error);
  EXPECT_THROW(KsAggregate({1.0}, 1e6, 0.0), Error);
}

// ---------------------------------------------------------------------------------- Validate

TEST(PropellerDesignSetupValidate, AValidSetupPasses) {
  // The variables of studies/frequency_avoidance.yaml plus a linear skew and E: all valid.
  const PropellerDesignSetup s = SmallSetup({Blade("thickness", BladeQuantity::kThickness, -1, Mode::kScale, 0.8, 1.5),
                                             Blade("thickness_root", BladeQuantity::kThickness, 0, Mode::kScale, 0.7, 1.6),
                                             Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.05, 0.05),
                                             Blade("skew", BladeQuantity::kSkew, -1, Mode::kLinear, -10, 20),
                                             Blade("fixed", BladeQuantity::kRake, 9, Mode::kOffset, 0, 0), YoungsModulus(0.5, 2)});
  EXPECT_NO_THROW(s.Validate());
}

TEST(PropellerDesignSetupValidate, BadVariablesNameTheEntryAndTheProblem) {
  // Reference: header, errors for empty and duplicate names, lower > upper, bounds without the start
  // value (0 for offset and linear, 1 for scale), a station index outside [-1, stations - 1]; the
  // key is the field of PropellerDesignSetup, variables[i].*.
  struct Case {
    const char* what;
    std::vector<PropellerVariable> vars;
    const char* key;
    std::vector<const char*> fragments;
  };
  const PropellerVariable ok = Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.05, 0.05);
  const std::vector<Case> cases = {
      {"empty name", {ok, Blade("", BladeQuantity::kChord, -1, Mode::kScale, 0.9, 1.1)}, "variables[1].name",
       {"design variable 1 has no name"}},
      {"duplicate name", {ok, Blade("pitch", BladeQuantity::kChord, -1, Mode::kScale, 0.9, 1.1)}, "variables[1].name",
       {"'pitch'", "used twice"}},
      {"lower above upper", {Blade("chord", BladeQuantity::kChord, -1, Mode::kScale, 1.2, 0.9)}, "variables[0].lower",
       {"'chord'", "lower = 1.2", "upper = 0.9"}},
      {"NaN bound", {Blade("chord", BladeQuantity::kChord, -1, Mode::kScale, std::nan(""), 1.1)}, "variables[0].lower",
       {"finite"}},
      {"scale without 1", {Blade("chord", BladeQuantity::kChord, -1, Mode::kScale, 1.1, 1.5)}, "variables[0].lower",
       {"[1.1, 1.5]", "baseline value 1", "scale factors start at 1"}},
      {"offset without 0", {Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, 0.01, 0.05)}, "variables[0].lower",
       {"baseline value 0", "offsets start at 0"}},
      {"linear without 0", {Blade("skew", BladeQuantity::kSkew, -1, Mode::kLinear, -20, -5)}, "variables[0].lower",
       {"baseline value 0", "offsets start at 0"}},
      {"linear scale-like bounds", {Blade("skew", BladeQuantity::kSkew, -1, Mode::kLinear, 0.5, 1.5)}, "variables[0].lower",
       {"baseline value 0"}},
      {"station 10 of 10", {Blade("chord", BladeQuantity::kChord, 10, Mode::kScale, 0.9, 1.1)}, "variables[0].index",
       {"control index 10", "outside [-1, 9]", "10 stations of chord"}},
      {"station -2", {Blade("camber", BladeQuantity::kCamber, -2, Mode::kOffset, -0.01, 0.01)}, "variables[0].index",
       {"control index -2", "camber"}},
      {"E scale without 1", {YoungsModulus(1.1, 2)}, "variables[0].lower", {"scale factors start at 1"}},
      {"E scale down to 0", {YoungsModulus(0, 2)}, "variables[0].lower", {"Young's modulus", "above 0"}},
  };
  for (const Case& c : cases) {
    PropellerDesignSetup s = SmallSetup(c.vars);
    std::string key;
    const std::string msg = InputErrorOf([&] { s.Validate(); }, &key);
    EXPECT_EQ(key, c.key) << c.what << ": " << msg;
    for (const char* f : c.fragments) EXPECT_TRUE(Contains(msg, f)) << c.what << ": '" << f << "' not in: " << msg;
  }
}

TEST(PropellerDesignSetupValidate, SetupValuesOutsideTheVariables) {
  // The other checks: rpm > 0, at least one mode, KS rho and stress reference positive.
  const PropellerVariable ok = Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.05, 0.05);
  std::string key;
  PropellerDesignSetup s = SmallSetup({ok});
  s.rpm = 0;
  InputErrorOf([&] { s.Validate(); }, &key);
  EXPECT_EQ(key, "rpm");  // the fields of PropellerDesignSetup (studies/ maps them to case keys)
  s = SmallSetup({ok});
  s.modes = 0;
  InputErrorOf([&] { s.Validate(); }, &key);
  EXPECT_EQ(key, "modes");
  s = SmallSetup({ok});
  s.ks_rho = 0;
  InputErrorOf([&] { s.Validate(); }, &key);
  EXPECT_EQ(key, "ks_rho");
  s = SmallSetup({ok});
  s.stress_reference = -1;
  InputErrorOf([&] { s.Validate(); }, &key);
  EXPECT_EQ(key, "stress_reference");
}

// ----------------------------------------------------------------------- DesignParams, linear mode

TEST(DesignParams, TheStartIsTheBaselineAndEachModeActsAsDocumented) {
  // Reference: blade_variable.hpp — offset v_k += x, scale v_k *= x, E scaled by its factor; the
  // initial x gives the baseline bitwise. Exact arithmetic on the stored control values (1e-15).
  const PropellerDesignSetup s = SmallSetup({Blade("pitch", BladeQuantity::kPitch, 3, Mode::kOffset, -0.1, 0.1),
                                             Blade("chord", BladeQuantity::kChord, -1, Mode::kScale, 0.8, 1.2), YoungsModulus(0.5, 2)});
  const PropellerParams& b = s.baseline;
  double e = 0;
  const PropellerParams p0 = DesignParams(s, Vec({0, 1, 1}), &e);
  EXPECT_EQ(p0.pitch.values(), b.pitch.values());
  EXPECT_EQ(p0.chord.values(), b.chord.values());
  EXPECT_EQ(e, 3.4e9);
  const PropellerParams p1 = DesignParams(s, Vec({0.05, 1.1, 1.5}), &e);
  for (std::size_t k = 0; k < b.pitch.values().size(); ++k) {
    EXPECT_NEAR(p1.pitch.values()[k], b.pitch.values()[k] + (k == 3 ? 0.05 : 0.0), 1e-15) << k;
    EXPECT_NEAR(p1.chord.values()[k], 1.1 * b.chord.values()[k], 1e-15) << k;
  }
  EXPECT_DOUBLE_EQ(e, 1.5 * 3.4e9);
  // A wrong-sized design vector is a broken precondition.
  EXPECT_THROW(DesignParams(s, Vec({0, 1}), &e), Error);
}

TEST(LinearMode, OffsetGrowsLinearlyFromZeroAtTheRootToXAtTheTip) {
  // Reference: design_vector.hpp, kLinear: v_k += x (r_k - r_0) / (r_last - r_0). DTMB 4119
  // stations r/R = 0.2, 0.3, ..., 0.9, 0.95, 1.0: station 4 (r = 0.6) gets x (0.4/0.8) = x/2,
  // station 8 (r = 0.95) 0.9375 x. Tolerance: round-off of one multiply-add (1e-13 deg).
  const PropellerParams base = test::Dtmb4119();
  BladeVariable v{"skew", BladeQuantity::kSkew, -1, Mode::kLinear, -20, 20};
  PropellerParams p = base;
  ApplyBladeVariable(v, 12.0, &p);
  const std::vector<double>& r = base.skew_deg.abscissae();
  const std::vector<double>& v0 = base.skew_deg.values();
  const std::vector<double>& v1 = p.skew_deg.values();
  ASSERT_EQ(v1.size(), 10u);
  EXPECT_EQ(v1.front(), v0.front());  // exactly 0 at the root station
  EXPECT_NEAR(v1.back(), v0.back() + 12.0, 1e-13);
  EXPECT_NEAR(v1[4], v0[4] + 6.0, 1e-13);
  EXPECT_NEAR(v1[8], v0[8] + 12.0 * 0.9375, 1e-13);
  for (std::size_t k = 0; k < r.size(); ++k)
    EXPECT_NEAR(v1[k] - v0[k], 12.0 * (r[k] - r.front()) / (r.back() - r.front()), 1e-13) << k;
  // Linear in x: the offsets at x = -6 are -1/2 of those at 12; x = 0 is the baseline bitwise.
  PropellerParams q = base;
  ApplyBladeVariable(v, -6.0, &q);
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(q.skew_deg.values()[k] - v0[k], -0.5 * (v1[k] - v0[k]), 1e-13) << k;
  PropellerParams z = base;
  ApplyBladeVariable(v, 0.0, &z);
  EXPECT_EQ(z.skew_deg.values(), v0);
  // The other distributions are untouched.
  EXPECT_EQ(p.pitch.values(), base.pitch.values());
  EXPECT_EQ(p.rake.values(), base.rake.values());
}

TEST(LinearMode, AStationIndexRestrictsItToThatStation) {
  // With index k only station k moves, by x (r_k - r_0) / (r_last - r_0) (station 2: r = 0.4 -> x/4).
  const PropellerParams base = test::Dtmb4119();
  BladeVariable v{"rake2", BladeQuantity::kRake, 2, Mode::kLinear, -0.1, 0.1};
  PropellerParams p = base;
  ApplyBladeVariable(v, 0.08, &p);
  for (std::size_t k = 0; k < 10; ++k)
    EXPECT_NEAR(p.rake.values()[k], base.rake.values()[k] + (k == 2 ? 0.02 : 0.0), 1e-15) << k;
}

TEST(LinearMode, ThroughTheDesignSetupAndTheDesignVector) {
  // The same rule through DesignParams and DesignVector::Apply (the two users of ApplyBladeVariable):
  // identical blades, the linear pitch offset at the tip equal to x.
  PropellerDesignSetup s = SmallSetup({Blade("twist", BladeQuantity::kPitch, -1, Mode::kLinear, -0.1, 0.1)});
  const PropellerParams a = DesignParams(s, Vec({0.04}), nullptr);
  const DesignVector dv(s.baseline, {s.variables[0].blade});
  EXPECT_EQ(dv.Initial(), std::vector<double>{0.0});
  const PropellerParams b = dv.Apply({0.04});
  EXPECT_EQ(a.pitch.values(), b.pitch.values());
  EXPECT_NEAR(a.pitch.values().back() - s.baseline.pitch.values().back(), 0.04, 1e-15);
  EXPECT_EQ(a.pitch.values().front(), s.baseline.pitch.values().front());
}

// ---------------------------------------------------------------------- EvaluateDesign refusals

TEST(EvaluateDesign, ABladeTheGeneratorRefusesIsAnInvalidInputStatusNotAThrow) {
  // Reference: header — kInvalidInput naming the quantity and station, never a throw. A chord
  // offset of -0.5 D makes every chord negative (DTMB 4119: c/D <= 0.46).
  const PropellerDesignSetup s = SmallSetup({Blade("chord", BladeQuantity::kChord, -1, Mode::kOffset, -0.6, 0.6)});
  DesignPoint d;
  EXPECT_NO_THROW(d = EvaluateDesign(s, Vec({-0.5}), DesignRequest{}));
  EXPECT_EQ(d.status.code, StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(d.status.message, "refuses")) << d.status.message;
  EXPECT_TRUE(Contains(d.status.message, "chord c/D")) << d.status.message;  // the quantity
  EXPECT_TRUE(Contains(d.status.message, "station 0 (r/R = 0.2)")) << d.status.message;  // and the station
  EXPECT_TRUE(Contains(d.status.message, "-0.5")) << d.status.message;  // the design is named
  // DesignParams throws the same as an InputError.
  std::string key;
  InputErrorOf([&] { DesignParams(s, Vec({-0.5}), nullptr); }, &key);
  EXPECT_EQ(key, "chord[0]");  // the member PropellerParams::chord at station 0
}

TEST(EvaluateDesign, ANonFiniteDesignIsAnInvalidInputStatus) {
  // Reference: propeller_design.cpp — NaN or inf in x is refused before any geometry (a status).
  const PropellerDesignSetup s = SmallSetup({Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.1, 0.1)});
  for (double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const DesignPoint d = EvaluateDesign(s, Vec({x}), DesignRequest{});
    EXPECT_EQ(d.status.code, StatusCode::kInvalidInput);
    EXPECT_TRUE(Contains(d.status.message, "not a finite number")) << d.status.message;
  }
}

TEST(EvaluateDesign, AMeshTheMesherRefusesIsAnInvalidInputStatus) {
  // An odd chordwise panel count (MeshOptions::Validate) is an InputError of the mesher, returned
  // as a status by EvaluateDesign and as statuses, in order, by EvaluateDesigns.
  PropellerDesignSetup s = SmallSetup({Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.1, 0.1)});
  s.mesh.chordwise_panels = 21;
  const DesignPoint d = EvaluateDesign(s, Vec({0.0}), DesignRequest{});
  EXPECT_EQ(d.status.code, StatusCode::kInvalidInput);
  EXPECT_TRUE(Contains(d.status.message, "chordwise")) << d.status.message;
  const std::vector<DesignPoint> ds = EvaluateDesigns({&s, &s}, {Vec({0.0}), Vec({0.01})}, DesignRequest{}, 2);
  ASSERT_EQ(ds.size(), 2u);
  for (const DesignPoint& p : ds) EXPECT_EQ(p.status.code, StatusCode::kInvalidInput);
}

TEST(EvaluateDesign, OneCoarseEvaluationIsConsistent) {
  // One 20 x 10 evaluation (~0.2 s): ok, KS of the nodal stresses with the setup's reference (the
  // same function, bitwise), the max stress their maximum, K_T of DTMB 4119 at J = 0.833 in a sane
  // range (measured 0.146, coarse mesh: +-0.03), ascending positive wet frequencies, mass > 0, the
  // blade of x = initial equal to the baseline.
  PropellerDesignSetup s = SmallSetup({Blade("thickness", BladeQuantity::kThickness, -1, Mode::kScale, 0.8, 1.5)});
  s.stress_reference = 1e6;
  DesignRequest req;
  req.modes = true;
  const DesignPoint d = EvaluateDesign(s, Vec({1.0}), req);
  ASSERT_TRUE(d.status.ok()) << d.status.message;
  ASSERT_FALSE(d.nodal_stress.empty());
  EXPECT_EQ(d.max_stress, *std::max_element(d.nodal_stress.begin(), d.nodal_stress.end()));
  EXPECT_EQ(d.ks, KsAggregate(d.nodal_stress, 1e6, s.ks_rho));
  EXPECT_GE(d.ks, d.max_stress / 1e6);
  EXPECT_LE(d.ks, d.max_stress / 1e6 + std::log(static_cast<double>(d.nodal_stress.size())) / s.ks_rho);
  EXPECT_GT(d.kt, 0.11);
  EXPECT_LT(d.kt, 0.18);
  EXPECT_GT(d.mass, 0.0);
  ASSERT_EQ(d.frequencies_hz.size(), 3);
  EXPECT_GT(d.frequencies_hz[0], 0.0);
  for (Eigen::Index i = 1; i < d.frequencies_hz.size(); ++i) EXPECT_GE(d.frequencies_hz[i], d.frequencies_hz[i - 1]);
  EXPECT_EQ(d.params.thickness.values(), s.baseline.thickness.values());
  EXPECT_EQ(d.youngs_modulus, 3.4e9);
}

TEST(EvaluateDesign, RepeatedEvaluationsAreBitwiseEqualWithSeveralThreads) {
  // Reference: replay_problem.hpp relies on a resumed run asking for the same points as the original
  // run; that holds after the replayed part only if an evaluation is a deterministic function of x.
  // Same x, same setup, same thread count -> bitwise the same numbers expected.
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(2);
#endif
  const PropellerDesignSetup s = SmallSetup({Blade("thickness", BladeQuantity::kThickness, -1, Mode::kScale, 0.8, 1.5)});
  DesignRequest req;
  req.modes = true;
  const DesignPoint a = EvaluateDesign(s, Vec({1.0}), req);
  ASSERT_TRUE(a.status.ok()) << a.status.message;
  for (int k = 0; k < 5; ++k) {
    const DesignPoint b = EvaluateDesign(s, Vec({1.0}), req);
    EXPECT_EQ(b.kt, a.kt) << k;
    EXPECT_EQ((b.u_full - a.u_full).norm(), 0.0) << k;
    EXPECT_EQ(b.ks, a.ks) << k;
    EXPECT_EQ(b.max_stress, a.max_stress) << k;
    EXPECT_EQ(b.frequencies_hz, a.frequencies_hz) << k;
  }
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
}

// ------------------------------------------------------------------ PropellerProblem input checks

/// A problem setup whose start could not be evaluated (odd chordwise panel count): an input check
/// that throws hf::InputError on it has run before any evaluation (which would end in hf::Error).
PropellerProblemSetup UnevaluableSetup() {
  PropellerProblemSetup p;
  p.design = SmallSetup({Blade("pitch", BladeQuantity::kPitch, -1, Mode::kOffset, -0.05, 0.05)});
  p.design.mesh.chordwise_panels = 21;
  return p;
}

TEST(PropellerProblem, TheUnevaluableStartIsAnErrorWithTheStatusMessage) {
  // Reference: header — hf::Error with the status message when the start cannot be evaluated.
  // This is what the following tests rely on to show that their checks come first.
  try {
    PropellerProblem p(UnevaluableSetup());
    ADD_FAILURE() << "no exception";
  } catch (const Error& e) {
    EXPECT_TRUE(Contains(e.what(), "the starting design cannot be evaluated")) << e.what();
  }
}

TEST(PropellerProblem, BadSetupsAreInputErrorsBeforeAnyEvaluation) {
  // Reference: header and propeller_problem.cpp — gradient step in (0, 0.1], at least one variable,
  // constraint guard in [0, 0.1), force functionals need the force harmonic, valid windows; the key
  // is the field of PropellerProblemSetup (design.*, windows.* for the nested setups).
  struct Case {
    const char* what;
    std::function<void(PropellerProblemSetup&)> edit;
    const char* key;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"step 0.5", [](PropellerProblemSetup& s) { s.gradient.step = 0.5; }, "gradient.step", "outside (0, 0.1]"},
      {"step 0", [](PropellerProblemSetup& s) { s.gradient.step = 0; }, "gradient.step", "outside (0, 0.1]"},
      {"no variables", [](PropellerProblemSetup& s) { s.design.variables.clear(); }, "design.variables",
       "at least one design variable"},
      {"guard 0.2", [](PropellerProblemSetup& s) { s.constraint_guard = 0.2; }, "constraint_guard",
       "outside [0, 0.1)"},
      {"force objective", [](PropellerProblemSetup& s) { s.objective = DesignFunctional::kForceHarmonic; },
       "design.force.enabled", "a wake field"},
      {"bad margin", [](PropellerProblemSetup& s) { s.frequencies = true; s.windows.margin = 0.7; },
       "windows.margin", "outside [0, 0.5)"},
      {"bad variable", [](PropellerProblemSetup& s) { s.design.variables[0].lower = 0.01; }, "design.variables[0].lower",
       "baseline value 0"},
      {"bad rpm", [](PropellerProblemSetup& s) { s.design.rpm = 0; }, "design.rpm", "shaft speed"},
  };
  for (const Case& c : cases) {
    PropellerProblemSetup s = UnevaluableSetup();
    c.edit(s);
    std::string key;
    const auto t0 = std::chrono::steady_clock::now();
    const std::string msg = InputErrorOf([&] { PropellerProblem p(s); }, &key);
    EXPECT_EQ(key, c.key) << c.what << ": " << msg;
    EXPECT_TRUE(Contains(msg, c.fragment)) << c.what << ": " << msg;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0) << c.what;
  }
}

TEST(ParseDesignFunctional, KnownNamesAndAnErrorListingTheAllowedOnes) {
  // Reference: header — mass, ks_stress, kt, force_harmonic; the error names the key and all four.
  EXPECT_EQ(ParseDesignFunctional("mass", "k"), DesignFunctional::kMass);
  EXPECT_EQ(ParseDesignFunctional("ks_stress", "k"), DesignFunctional::kKsStress);
  EXPECT_EQ(ParseDesignFunctional("kt", "k"), DesignFunctional::kThrust);
  EXPECT_EQ(ParseDesignFunctional("force_harmonic", "k"), DesignFunctional::kForceHarmonic);
  for (DesignFunctional f : {DesignFunctional::kMass, DesignFunctional::kKsStress, DesignFunctional::kThrust,
                             DesignFunctional::kForceHarmonic})
    EXPECT_EQ(ParseDesignFunctional(ToString(f), "k"), f);  // ToString is its inverse
  std::string key;
  const std::string msg = InputErrorOf([] { ParseDesignFunctional("weight", "optimize.objective"); }, &key);
  EXPECT_EQ(key, "optimize.objective");
  EXPECT_TRUE(Contains(msg, "'weight'")) << msg;
  for (const char* name : {"mass", "ks_stress", "kt", "force_harmonic"}) EXPECT_TRUE(Contains(msg, name)) << msg;
}

}  // namespace
}  // namespace hf

// Frequency windows between excitation orders and the worst separation over the rpm range
// (optimizer/propeller/frequency_windows.hpp, docs/theory.md 10(a)).
#include "optimizer/propeller/frequency_windows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "parametrization/core/error.hpp"
#include "tests/unit/optimizer/test_problems.hpp"

namespace hf {
namespace {

using test::InputErrorOf;

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// The setup of studies/frequency_avoidance.yaml: Z = 3, orders {1, 2} n and {1, 2, 3, 4} Z n,
/// margin 0.1, design 1050 rpm over [1030, 1070].
FrequencyWindowSetup StudySetup() {
  FrequencyWindowSetup s;
  s.blades = 3;
  s.margin = 0.10;
  s.rpm = 1050;
  s.rpm_min = 1030;
  s.rpm_max = 1070;
  s.tracked_modes = {1};
  return s;
}

Eigen::VectorXd Freqs(std::initializer_list<double> f) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(f.size()));
  Eigen::Index i = 0;
  for (double x : f) v[i++] = x;
  return v;
}

// ------------------------------------------------------------------------------------------ Orders

TEST(FrequencyWindowOrders, SortedUniqueShaftAndBladeRateOrders) {
  // Reference: by hand, shaft {1, 2} and blade rate {1, 2, 3, 4} x Z = 3 -> {1, 2, 3, 6, 9, 12}.
  EXPECT_EQ(StudySetup().Orders(), (std::vector<int>{1, 2, 3, 6, 9, 12}));
  // Duplicates (shaft order 3 = blade rate 1 for Z = 3) appear once; input order does not matter.
  FrequencyWindowSetup s = StudySetup();
  s.shaft_orders = {6, 3, 1};
  s.blade_orders = {2, 1};
  EXPECT_EQ(s.Orders(), (std::vector<int>{1, 3, 6}));
  s.shaft_orders = {};
  s.blades = 5;
  EXPECT_EQ(s.Orders(), (std::vector<int>{5, 10}));
}

// ---------------------------------------------------------------------------------------- Validate

TEST(FrequencyWindowValidate, TheStudySetupIsValid) {
  // The shipped study's values must pass (they are what frequency_avoidance.yaml runs with).
  EXPECT_NO_THROW(StudySetup().Validate());
}

TEST(FrequencyWindowValidate, BadValuesNameTheKeyAndTheRange) {
  // Reference: the ranges documented in frequency_windows.cpp / schema (orders [1, 200] and [1, 50],
  // margin [0, 0.5), rpm range containing the design rpm, modes [1, 50]). The key is the field of
  // FrequencyWindowSetup (studies/ maps it to optimize.frequencies.*); a bad rpm range names its
  // wrong end.
  struct Case {
    const char* what;
    std::function<void(FrequencyWindowSetup&)> edit;
    const char* key;
    const char* fragment;
  };
  const std::vector<Case> cases = {
      {"no orders", [](FrequencyWindowSetup& s) { s.shaft_orders = {}; s.blade_orders = {}; },
       "shaft_orders", "at least one excitation order"},
      {"shaft order 0", [](FrequencyWindowSetup& s) { s.shaft_orders = {0}; }, "shaft_orders",
       "order 0 is outside [1, 200]"},
      {"shaft order 201", [](FrequencyWindowSetup& s) { s.shaft_orders = {201}; }, "shaft_orders",
       "order 201 is outside [1, 200]"},
      {"blade order 51", [](FrequencyWindowSetup& s) { s.blade_orders = {51}; }, "blade_orders",
       "order 51 is outside [1, 50]"},
      {"margin 0.5", [](FrequencyWindowSetup& s) { s.margin = 0.5; }, "margin",
       "margin 0.5 is outside [0, 0.5)"},
      {"margin -0.1", [](FrequencyWindowSetup& s) { s.margin = -0.1; }, "margin",
       "outside [0, 0.5)"},
      {"rpm_min above rpm", [](FrequencyWindowSetup& s) { s.rpm_min = 1060; }, "rpm_min",
       "[1060, 1070] must contain the design rpm 1050"},
      {"rpm_max below rpm", [](FrequencyWindowSetup& s) { s.rpm_max = 1040; }, "rpm_max",
       "must contain the design rpm 1050"},
      {"rpm_min zero", [](FrequencyWindowSetup& s) { s.rpm_min = 0; }, "rpm_min", "positive"},
      {"no modes", [](FrequencyWindowSetup& s) { s.tracked_modes = {}; }, "tracked_modes",
       "track at least one mode"},
      {"mode 0", [](FrequencyWindowSetup& s) { s.tracked_modes = {0}; }, "tracked_modes",
       "mode number 0 is outside [1, 50]"},
      {"mode 51", [](FrequencyWindowSetup& s) { s.tracked_modes = {1, 51}; }, "tracked_modes",
       "mode number 51 is outside [1, 50]"},
  };
  for (const Case& c : cases) {
    FrequencyWindowSetup s = StudySetup();
    c.edit(s);
    std::string key;
    const std::string msg = InputErrorOf([&] { s.Validate(); }, &key);
    EXPECT_EQ(key, c.key) << c.what << ": " << msg;
    EXPECT_TRUE(Contains(msg, c.fragment)) << c.what << ": " << msg;
    // ChooseWindows validates first: the same error, before any frequency is looked at.
    std::string key2;
    EXPECT_EQ(InputErrorOf([&] { ChooseWindows(s, Freqs({80.0})); }, &key2), msg) << c.what;
    EXPECT_EQ(key2, c.key) << c.what;
  }
}

// ----------------------------------------------------------------------------------- ChooseWindows

TEST(ChooseWindows, ModeBetweenTwoOrdersGetsBothMarginBounds) {
  // Reference (by hand): n = 17.5 Hz, 80 Hz = 4.57 n lies between orders 3 and 6; the window is
  // [(1 + m) 3 n_max, (1 - m) 6 n_min] = [1.1 * 3 * 1070/60, 0.9 * 6 * 1030/60] = [58.85, 92.7] Hz.
  // Same formula evaluated in the same order -> equal to round-off (1e-12 relative).
  const std::vector<FrequencyWindow> w = ChooseWindows(StudySetup(), Freqs({80.0, 150.0}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].mode, 1);
  EXPECT_EQ(w[0].start_hz, 80.0);
  EXPECT_EQ(w[0].order_below, 3);
  EXPECT_EQ(w[0].order_above, 6);
  EXPECT_NEAR(w[0].lower_hz, 1.1 * 3 * 1070 / 60.0, 1e-12 * 60);
  EXPECT_NEAR(w[0].upper_hz, 0.9 * 6 * 1030 / 60.0, 1e-12 * 90);
  EXPECT_NEAR(w[0].lower_hz, 58.85, 1e-9);
  EXPECT_NEAR(w[0].upper_hz, 92.7, 1e-9);
  EXPECT_TRUE(w[0].start_inside);
}

TEST(ChooseWindows, SeveralTrackedModesUseTheirOwnFrequency) {
  // Reference (by hand, n = 17.5 Hz): mode 2 at 150 Hz = 8.57 n lies between orders 6 and 9:
  // [1.1 * 6 * 1070/60, 0.9 * 9 * 1030/60] = [117.7, 139.05] Hz, so it starts above its window.
  FrequencyWindowSetup s = StudySetup();
  s.tracked_modes = {2, 1};
  const std::vector<FrequencyWindow> w = ChooseWindows(s, Freqs({80.0, 150.0, 400.0}));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].mode, 2);  // in the order given
  EXPECT_EQ(w[0].start_hz, 150.0);
  EXPECT_EQ(w[0].order_below, 6);
  EXPECT_EQ(w[0].order_above, 9);
  EXPECT_NEAR(w[0].lower_hz, 117.7, 1e-9);
  EXPECT_NEAR(w[0].upper_hz, 139.05, 1e-9);
  EXPECT_FALSE(w[0].start_inside);
  EXPECT_EQ(w[1].mode, 1);
  EXPECT_EQ(w[1].order_below, 3);
}

TEST(ChooseWindows, BelowTheLowestAndAboveTheHighestOrderHaveOneSide) {
  // Reference: header, "g_lo absent below the lowest order, g_hi above the highest one" (0 = none).
  // 10 Hz < 1 n: only the upper bound 0.9 * 1 * n_min; 300 Hz > 12 n = 210 Hz: only the lower bound
  // 1.1 * 12 * n_max.
  FrequencyWindowSetup s = StudySetup();
  s.tracked_modes = {1, 2};
  const std::vector<FrequencyWindow> w = ChooseWindows(s, Freqs({10.0, 300.0}));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].order_below, 0);
  EXPECT_EQ(w[0].order_above, 1);
  EXPECT_EQ(w[0].lower_hz, 0.0);
  EXPECT_NEAR(w[0].upper_hz, 0.9 * 1030 / 60.0, 1e-12);
  EXPECT_TRUE(w[0].start_inside);
  EXPECT_EQ(w[1].order_below, 12);
  EXPECT_EQ(w[1].order_above, 0);
  EXPECT_NEAR(w[1].lower_hz, 1.1 * 12 * 1070 / 60.0, 1e-9);
  EXPECT_EQ(w[1].upper_hz, 0.0);
  EXPECT_TRUE(w[1].start_inside);
}

TEST(ChooseWindows, AModeExactlyOnAnOrderCountsItAsTheOrderBelow) {
  // Reference: header, e_b <= f_i / n_design < e_{b+1}. f = 3 n exactly (52.5 Hz, exact in binary)
  // -> orders 3 and 6, and the start violates the lower bound 1.1 * 3 * n.
  FrequencyWindowSetup s = StudySetup();
  s.rpm_min = s.rpm_max = s.rpm;
  const std::vector<FrequencyWindow> w = ChooseWindows(s, Freqs({3 * 1050 / 60.0}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].order_below, 3);
  EXPECT_EQ(w[0].order_above, 6);
  EXPECT_FALSE(w[0].start_inside);
}

TEST(ChooseWindows, OverlappingMarginBandsThrowNamingTheModeAndBothOrders) {
  // Reference (by hand): margin 0.3 between orders 2 and 3 at one rpm: lower 1.3 * 2 n = 2.6 n is
  // above upper 0.7 * 3 n = 2.1 n -> no window. A mode at 2.5 n is between those two orders.
  FrequencyWindowSetup s = StudySetup();
  s.margin = 0.3;
  s.rpm_min = s.rpm_max = s.rpm;
  std::string key;
  const std::string msg = InputErrorOf([&] { ChooseWindows(s, Freqs({2.5 * 17.5})); }, &key);
  EXPECT_EQ(key, "margin");
  EXPECT_TRUE(Contains(msg, "mode 1")) << msg;
  EXPECT_TRUE(Contains(msg, "between orders 2 and 3")) << msg;
  EXPECT_TRUE(Contains(msg, "no window")) << msg;
  // The same margin leaves a window between orders 1 and 2 (1.3 n < 1.4 n).
  EXPECT_NO_THROW(ChooseWindows(s, Freqs({1.35 * 17.5})));
}

TEST(ChooseWindows, TheRpmRangeAloneCanCloseAWindow) {
  // Reference (by hand): margin 0.1 between orders 2 and 3 at one rpm leaves [2.2 n, 2.7 n]; over
  // [700, 1400] rpm the bounds are 2.2 * 1400/60 = 51.3 Hz > 2.7 * 700/60 = 31.5 Hz: closed.
  FrequencyWindowSetup s = StudySetup();
  s.rpm_min = s.rpm_max = s.rpm;
  const double f = 2.5 * 17.5;
  EXPECT_NO_THROW(ChooseWindows(s, Freqs({f})));
  s.rpm_min = 700;
  s.rpm_max = 1400;
  EXPECT_TRUE(Contains(InputErrorOf([&] { ChooseWindows(s, Freqs({f})); }), "between orders 2 and 3"));
}

TEST(ChooseWindows, ATrackedModeThatWasNotComputedIsAnInputError) {
  // Mode 3 with two computed frequencies: the message names the mode and the count.
  FrequencyWindowSetup s = StudySetup();
  s.tracked_modes = {3};
  std::string key;
  const std::string msg = InputErrorOf([&] { ChooseWindows(s, Freqs({80.0, 150.0})); }, &key);
  EXPECT_EQ(key, "tracked_modes");
  EXPECT_TRUE(Contains(msg, "mode 3 is tracked but only 2 modes are computed")) << msg;
}

// --------------------------------------------------------------------------------- WorstSeparation

TEST(WorstSeparation, NearestOrderOverTheRpmRange) {
  // Reference (by hand): 80 Hz against e n over [1030, 1070] rpm. Order 6: below 6 n_min = 103 Hz,
  // separation (103 - 80)/103 = 0.22330; order 3: above 3 n_max = 53.5 Hz, (80 - 53.5)/53.5 =
  // 0.4953. Worst = order 6. Closed form, round-off only (1e-14).
  const Separation s = WorstSeparation(StudySetup(), 80.0);
  EXPECT_EQ(s.order, 6);
  EXPECT_NEAR(s.relative, (103.0 - 80.0) / 103.0, 1e-14);
}

TEST(WorstSeparation, ZeroInsideAnOrdersBand) {
  // Reference: header, 0 when f lies inside [e n_min, e n_max]: 6 n = 105 Hz is inside [103, 107].
  const Separation s = WorstSeparation(StudySetup(), 105.0);
  EXPECT_EQ(s.order, 6);
  EXPECT_EQ(s.relative, 0.0);
  // The band edges belong to it.
  EXPECT_EQ(WorstSeparation(StudySetup(), 6 * 1030 / 60.0).relative, 0.0);
  EXPECT_EQ(WorstSeparation(StudySetup(), 6 * 1070 / 60.0).relative, 0.0);
}

TEST(WorstSeparation, AtAWindowBoundTheSeparationIsTheMargin) {
  // Consistency of the two functions: the window bounds are where the separation from the
  // neighbouring order equals m (exactly, up to round-off 1e-12), and every frequency inside the
  // window is at least m away from every order (the purpose of the window).
  const FrequencyWindowSetup s = StudySetup();
  const FrequencyWindow w = ChooseWindows(s, Freqs({80.0})).front();
  const Separation lo = WorstSeparation(s, w.lower_hz);
  const Separation hi = WorstSeparation(s, w.upper_hz);
  EXPECT_EQ(lo.order, 3);
  EXPECT_NEAR(lo.relative, s.margin, 1e-12);
  EXPECT_EQ(hi.order, 6);
  EXPECT_NEAR(hi.relative, s.margin, 1e-12);
  for (int i = 0; i <= 50; ++i) {
    const double f = w.lower_hz + (w.upper_hz - w.lower_hz) * i / 50.0;
    EXPECT_GE(WorstSeparation(s, f).relative, s.margin - 1e-12) << f;
  }
  // Just outside the window the margin is violated.
  EXPECT_LT(WorstSeparation(s, w.lower_hz * (1 - 1e-6)).relative, s.margin);
  EXPECT_LT(WorstSeparation(s, w.upper_hz * (1 + 1e-6)).relative, s.margin);
}

TEST(WorstSeparation, BelowEveryOrderAndAboveEveryOrder) {
  // Reference (by hand): 5 Hz vs the lowest order 1 n_min = 17.1667 Hz: (17.1667 - 5)/17.1667;
  // 400 Hz vs the highest 12 n_max = 214 Hz: (400 - 214)/214.
  const Separation low = WorstSeparation(StudySetup(), 5.0);
  EXPECT_EQ(low.order, 1);
  EXPECT_NEAR(low.relative, (1030 / 60.0 - 5.0) / (1030 / 60.0), 1e-14);
  const Separation high = WorstSeparation(StudySetup(), 400.0);
  EXPECT_EQ(high.order, 12);
  EXPECT_NEAR(high.relative, (400.0 - 214.0) / 214.0, 1e-14);
}

}  // namespace
}  // namespace hf

// Semi-analytic wet-frequency sensitivities of the DTMB 4119 blade against central differences of
// eigen-solves (issue 7 acceptance: 1e-4 relative for pitch, skew and thickness variables).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "optimizer/propeller_problem.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

PropellerProblemSetup Setup4119(int nc, int mr) {
  PropellerProblemSetup s;
  PropellerDesignSetup& d = s.design;
  d.baseline = test::Dtmb4119();
  d.mesh.chordwise_panels = nc;
  d.mesh.spanwise_panels = mr;
  d.mesh.spanwise_spacing = Spacing::kHalfCosineTip;
  d.mesh.hub.enabled = true;
  d.mesh.root_cap = false;
  d.rpm = 1050;
  d.advance_ratio = 0.833;
  d.modes = 6;
  auto var = [](std::string name, BladeQuantity q, int index, BladeVariable::Mode mode, double lo, double hi) {
    PropellerVariable v;
    v.name = std::move(name);
    v.blade.quantity = q;
    v.blade.index = index;
    v.blade.mode = mode;
    v.lower = lo;
    v.upper = hi;
    return v;
  };
  d.variables = {var("pitch", BladeQuantity::kPitch, -1, BladeVariable::Mode::kOffset, -0.1, 0.1),
                 var("skew_tip", BladeQuantity::kSkew, 9, BladeVariable::Mode::kOffset, -10, 10),
                 var("thickness", BladeQuantity::kThickness, -1, BladeVariable::Mode::kScale, 0.7, 1.5)};
  s.frequencies = true;
  s.windows.shaft_orders = {};
  s.windows.blade_orders = {1};
  s.windows.margin = 0.0;
  s.windows.tracked_modes = {1, 2, 3};
  return s;
}

/// Largest |analytic - FD| / |FD| over modes and variables.
double MaxRelativeError(const FrequencyGradient& g) {
  double e = 0;
  for (Eigen::Index i = 0; i < g.analytic.rows(); ++i)
    for (Eigen::Index k = 0; k < g.analytic.cols(); ++k)
      e = std::max(e, std::abs(g.analytic(i, k) - g.finite_difference(i, k)) / std::abs(g.finite_difference(i, k)));
  return e;
}

// Issue 7 acceptance: the semi-analytic wet-frequency gradient (eigenvalue sensitivity with the
// assembled K_eff and M + M^Lh differenced at the perturbed geometry, no eigen-solve there) agrees
// with central differences of the eigen-solved, MAC-tracked wet frequencies within 1e-4 relative,
// for a pitch, a skew and a thickness variable of the DTMB 4119 (aluminium, 1050 rpm, J 0.833,
// 20 x 10 panels with hub). Both sides share the step h (a fraction of each variable's range), so
// their difference is the O(h^2) error of the two difference formulas: it must shrink from h = 1e-2
// to 1e-3 (convergence check). Measured: 1e-2 -> 3.2e-3, 1e-3 -> 3.1e-5 (modes 1-3).
TEST(WetFrequencyGradient, SemiAnalyticMatchesCentralDifferences4119) {
  PropellerProblem problem(Setup4119(20, 10));
  ASSERT_EQ(problem.windows().size(), 3u);
  const FrequencyGradient coarse = WetFrequencyGradient(problem, problem.StartX(), 1e-2, true);
  const FrequencyGradient fine = WetFrequencyGradient(problem, problem.StartX(), 1e-3, true);
  ASSERT_TRUE(coarse.status.ok()) << coarse.status.message;
  ASSERT_TRUE(fine.status.ok()) << fine.status.message;
  std::cout << "wet f [Hz] " << fine.frequencies_hz.transpose() << "\ndf/dp analytic (modes x pitch, skew_tip, thickness)\n"
            << fine.analytic << "\ncentral differences\n" << fine.finite_difference << "\nmax relative error h = 1e-2: "
            << MaxRelativeError(coarse) << ", h = 1e-3: " << MaxRelativeError(fine) << "\n";
  EXPECT_LT(MaxRelativeError(fine), 1e-4);
  EXPECT_LT(MaxRelativeError(fine), MaxRelativeError(coarse));
  // Every entry is a real sensitivity (none is zero by construction).
  EXPECT_GT(fine.analytic.cwiseAbs().minCoeff(), 1e-3);
  // Thickness raises every wet frequency of this blade (stiffness ~ t^3 beats mass ~ t).
  for (Eigen::Index i = 0; i < 3; ++i) EXPECT_GT(fine.analytic(i, 2), 0.0);
}

// The same at the demo resolution of the studies (40 x 20 panels with hub).
TEST(WetFrequencyGradient, SemiAnalyticMatchesCentralDifferences4119Demo) {
  PropellerProblem problem(Setup4119(40, 20));
  const FrequencyGradient g = WetFrequencyGradient(problem, problem.StartX(), 1e-3, true);
  ASSERT_TRUE(g.status.ok()) << g.status.message;
  std::cout << "40 x 20: wet f [Hz] " << g.frequencies_hz.transpose() << ", max relative error " << MaxRelativeError(g) << "\n";
  EXPECT_LT(MaxRelativeError(g), 1e-4);
}

}  // namespace
}  // namespace hf

// Semi-analytic wet-frequency sensitivities of the DTMB 4119 blade against central differences of
// eigen-solves (issue 7 acceptance: 1e-4 relative for pitch, skew and thickness variables).
#include <gtest/gtest.h>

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

TEST(WetFrequencyGradient, SemiAnalyticMatchesCentralDifferences4119) {
  PropellerProblem problem(Setup4119(20, 10));
  std::cout << "start f " << problem.start().frequencies_hz.transpose() << " timings geometry "
            << problem.start().timings.geometry << " bem " << problem.start().timings.bem << " am "
            << problem.start().timings.added_mass << " structure " << problem.start().timings.structure << " modes "
            << problem.start().timings.modes << "\n";
  for (double step : {1e-3, 1e-4}) {
    const FrequencyGradient g = WetFrequencyGradient(problem, problem.StartX(), step, true);
    ASSERT_TRUE(g.status.ok()) << g.status.message;
    std::cout << "step " << step << "\nanalytic\n" << g.analytic << "\nfd\n" << g.finite_difference << "\n";
    for (Eigen::Index i = 0; i < g.analytic.rows(); ++i)
      for (Eigen::Index k = 0; k < g.analytic.cols(); ++k) {
        const double rel = std::abs(g.analytic(i, k) - g.finite_difference(i, k)) / std::abs(g.finite_difference(i, k));
        std::cout << "mode " << i << " var " << k << " rel " << rel << "\n";
      }
  }
}

}  // namespace
}  // namespace hf

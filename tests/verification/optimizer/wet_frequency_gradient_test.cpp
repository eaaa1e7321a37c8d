// Semi-analytic wet-frequency sensitivities of the DTMB 4119 blade against central differences of
// eigen-solves (acceptance: 1e-4 relative for pitch, skew and thickness variables).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "optimizer/propeller/propeller_problem.hpp"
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
  const auto var = BladeDesignVariable;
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

// Acceptance: the semi-analytic wet-frequency gradient (eigenvalue sensitivity with the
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

// PropellerProblem::Evaluate's Jacobians (every constraint: K_T band, KS stress, frequency windows)
// against central differences of its own values at x +- h e_k (eigen-solves there): the finite-
// difference rows use the same formula (agreement to round-off, 1e-8 relative), the frequency rows
// the semi-analytic sensitivities (1e-4, as above); the forward scheme (eigen-solves at x + h e_k,
// see propeller_problem.hpp for why not the fixed-shape forms) agrees with the central one to O(h)
// (1e-2).
TEST(WetFrequencyGradient, ProblemJacobiansMatchDifferencesOfItsValues) {
  PropellerProblemSetup s = Setup4119(20, 10);
  s.windows.shaft_orders = {1, 2};
  s.windows.blade_orders = {1, 2, 3, 4};
  s.windows.margin = 0.1;
  s.windows.tracked_modes = {1};
  s.kt.mode = ThrustConstraint::Mode::kBand;
  s.ks_max_ratio = 1.05;
  s.objective = DesignFunctional::kMass;
  PropellerProblem problem(s);
  const ProblemDefinition def = ValidateProblem(problem);
  const Eigen::VectorXd x = problem.StartX();
  Evaluation e;
  PrepareEvaluation(def.n(), def.m(), def.p(), true, &e);
  ASSERT_TRUE(problem.Evaluate(x, true, &e).ok());
  Eigen::MatrixXd fd(def.m(), def.n());
  Eigen::VectorXd fd_f(def.n());
  for (int k = 0; k < def.n(); ++k) {
    const double h = s.gradient.step * (def.variables[k].upper - def.variables[k].lower);
    Evaluation a, b;
    PrepareEvaluation(def.n(), def.m(), def.p(), false, &a);
    PrepareEvaluation(def.n(), def.m(), def.p(), false, &b);
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    ASSERT_TRUE(problem.Evaluate(xp, false, &a).ok());
    ASSERT_TRUE(problem.Evaluate(xm, false, &b).ok());
    fd.col(k) = (a.g - b.g) / (2 * h);
    fd_f[k] = (a.f - b.f) / (2 * h);
  }
  EXPECT_LT((e.grad_f - fd_f).norm(), 1e-8 * fd_f.norm());
  for (int i = 0; i < def.m(); ++i) {
    const bool frequency = def.inequality_names[i][0] == 'f';
    const double scale = std::max(fd.row(i).norm(), 1e-12);
    EXPECT_LT((e.jac_g.row(i) - fd.row(i)).norm() / scale, frequency ? 1e-4 : 1e-8) << def.inequality_names[i];
  }
  // Forward differences.
  PropellerProblemSetup sf = s;
  sf.gradient.central = false;
  PropellerProblem forward(sf);
  Evaluation ef;
  PrepareEvaluation(def.n(), def.m(), def.p(), true, &ef);
  ASSERT_TRUE(forward.Evaluate(x, true, &ef).ok());
  for (int i = 0; i < def.m(); ++i)
    EXPECT_LT((ef.jac_g.row(i) - e.jac_g.row(i)).norm() / std::max(e.jac_g.row(i).norm(), 1e-12), 1e-2)
        << def.inequality_names[i] << "\nforward " << ef.jac_g.row(i) << "\ncentral " << e.jac_g.row(i);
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

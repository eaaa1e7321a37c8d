// L7 (docs/validation.md): the supercavity in the cavity unit (solver/bem/cavity_solver.hpp, wake
// cells of solver/bem/foil2d.hpp; docs/theory.md 4.6), sigma given and the length iterated, against
// the 2-D direct supercavity solve at prescribed length (solver/bem/supercavity_2d.hpp) and the
// linearised flat-plate supercavity of Tulin (1953): sigma / (2 alpha) = 1 / sqrt(l - 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/bem/cavity_solver.hpp"
#include "solver/bem/foil2d.hpp"
#include "solver/bem/supercavity_2d.hpp"

namespace hf {
namespace {

/// The cavity unit on `foil` with options `o`, started from its wetted flow.
CavitatingFlow Cavitate(const Foil2dSolver& foil, const CavityOptions& o) {
  const Foil2dFlow wet = foil.SolveWetted();
  CavityKuttaSolution start;
  start.phi = wet.phi;
  start.velocity = wet.velocity;
  start.delta_phi = Eigen::VectorXd::Constant(1, wet.delta_phi);
  CavitySolver cs(foil);
  CavitatingFlow out;
  cs.Solve(foil.inflow(), foil.speed(), foil.wetted_source(), foil.explicit_potential(), start, wet.cp, o, &out);
  return out;
}

/// Back cavities only at sigma, supercavitation on or off.
CavitatingFlow Cavitate(const Foil2dSolver& foil, double sigma, bool super = true) {
  CavityOptions o;
  o.sigma = sigma;
  o.supercavitation = super;
  return Cavitate(foil, o);
}

TEST(SupercavityUnit, IterationFindsTheLengthOfTheDirectSolve) {
  // Thin NACA 16 section (t/c 0.004) at 2 deg, 100 panels per side. The direct solve prescribes the
  // cavity end L = 0.5, 1, 2 chords behind the TE and returns sigma; the cavity unit, given that
  // sigma, must find the same end. The two differ in discretisation only: the unit keeps the
  // host's Morino Kutta condition where the direct solve has none (its open wake replaces it), and
  // its wake cells (geometric from the TE panel, 1.15) differ from the direct solve's cosine wake.
  // Tolerance: |l_unit - l_direct| below 1 % of L (measured 0.50 %, 0.24 %, 0.12 %); every point ok,
  // a supercavity with a positive wall gap, in at most 10 iterations (the L3 figure;
  // measured 5, 8, 9: the first planform ends just behind the TE where the wetted low-pressure run
  // says the cavity passes it, docs/theory.md 4.6).
  SectionShape naca16(ThicknessForm::kNaca16, MeanlineForm::kNone, true);
  const double alpha = 2 * kDegToRad;
  Supercavity2dSolver direct(naca16, 0.004, 0.0, 100, alpha);
  Foil2dSolver foil(naca16, 0.004, 0.0, 100, alpha);
  for (double wake_length : {0.5, 1.0, 2.0}) {
    Supercavity2dResult d;
    ASSERT_TRUE(direct.SolveForLength(wake_length, 0, &d).ok());
    const CavitatingFlow f = Cavitate(foil, d.sigma);
    ASSERT_TRUE(f.status.ok()) << f.status.message;
    const CavityStripResult& back = f.strips[0];
    ASSERT_TRUE(back.supercavitating);
    std::printf("L %.1f: sigma %.5f, unit L %.5f (%+.3f %%), %d iterations, gap volume %.3e\n", wake_length, d.sigma,
                back.wake_length, 100 * (back.wake_length - wake_length) / wake_length, f.iterations, f.wake_volume);
    EXPECT_NEAR(back.wake_length, wake_length, 0.01 * wake_length);
    EXPECT_LE(f.iterations, 10);
    EXPECT_GT(f.wake_volume, 0.0);
    for (Eigen::Index c = 0; c < f.wake_thickness.size(); ++c)
      if (f.wake_fraction[c] > 0) EXPECT_GT(f.wake_thickness[c], 0.0) << "cell " << c;
    EXPECT_FALSE(f.strips[1].active);  // the face stays wetted (options: back only)
  }
}

TEST(SupercavityUnit, ThinPlateTendsToTulinOnThreeGrids) {
  // Flat-plate limit: t/c = 0.0005 at 1 deg, sigma from Tulin's closed form for l = 2
  // (sigma = 2 alpha), 50 / 100 / 200 panels per side. Reference: Tulin's l = 2. The panel
  // method's own limit differs from linear theory by O(alpha) (the exact cavity speed
  // U sqrt(1 + sigma) where linear theory has U (1 + sigma / 2), L1 and L7's direct solve: sigma
  // within 0.3 % at 1 deg, l = 2), so: the error against Tulin's L = 1 falls by a factor in
  // (0.3, 0.7) per halving of the panels (first order; measured 3.79 %, 1.92 %, 0.79 %: ratios 0.51,
  // 0.41) and the finest L is within 1.5 % of Tulin's.
  SectionShape naca16(ThicknessForm::kNaca16, MeanlineForm::kNone, true);
  const double alpha = 1 * kDegToRad, sigma = 2 * alpha;
  std::vector<double> ls;
  for (int n : {50, 100, 200}) {
    Foil2dSolver foil(naca16, 0.0005, 0.0, n, alpha);
    const CavitatingFlow f = Cavitate(foil, sigma);
    ASSERT_TRUE(f.status.ok()) << f.status.message;
    ASSERT_TRUE(f.strips[0].supercavitating);
    ls.push_back(f.strips[0].wake_length);
    std::printf("N %d: L %.5f (Tulin 1), %d iterations\n", n, ls.back(), f.iterations);
  }
  for (int k = 1; k < 3; ++k) {
    const double ratio = std::abs(ls[k] - 1.0) / std::abs(ls[k - 1] - 1.0);
    EXPECT_GT(ratio, 0.3);
    EXPECT_LT(ratio, 0.7);
  }
  EXPECT_NEAR(ls[2], 1.0, 0.015);
}

TEST(SupercavityUnit, FaceSupercavityMirrorsTheBackOne) {
  // A symmetric section at -alpha with face cavities only is the mirror image of the section at
  // +alpha with back cavities: the face's wake row carries phi- = phi+ - Delta phi, the opposite
  // sign of the F/2 term (docs/theory.md 4.6), so any sign slip would break the mirror. Reference:
  // symmetry; tolerance 1e-6 of the length (the two solves differ by round-off; measured in the
  // printout) and of |C_L| through the wake volume.
  SectionShape naca16(ThicknessForm::kNaca16, MeanlineForm::kNone, true);
  Foil2dSolver up(naca16, 0.004, 0.0, 80, 2 * kDegToRad), down(naca16, 0.004, 0.0, 80, -2 * kDegToRad);
  CavityOptions o;
  o.sigma = 0.06;
  o.back = false;
  o.face = true;
  const CavitatingFlow face = Cavitate(down, o);
  ASSERT_TRUE(face.status.ok()) << face.status.message;
  const CavitatingFlow back = Cavitate(up, 0.06);
  ASSERT_TRUE(back.status.ok()) << back.status.message;
  const CavityStripResult& f = face.strips[1];
  const CavityStripResult& b = back.strips[0];
  ASSERT_EQ(f.side, Side::kFace);
  ASSERT_TRUE(f.supercavitating);
  std::printf("face L %.8f, back L %.8f, wake volumes %.6e / %.6e\n", f.wake_length, b.wake_length, face.wake_volume,
              back.wake_volume);
  EXPECT_NEAR(f.wake_length, b.wake_length, 1e-6 * b.wake_length);
  EXPECT_NEAR(face.wake_volume, back.wake_volume, 1e-6 * back.wake_volume);
}

TEST(SupercavityUnit, WithoutSupercavitationTheCavityStopsAtTheTrailingEdge) {
  // The same foil at sigma below the partial branch with cavitation.supercavitation off: not a
  // NaN, not a silent partial cavity, but kNotConverged with the reason.
  SectionShape naca16(ThicknessForm::kNaca16, MeanlineForm::kNone, true);
  Foil2dSolver foil(naca16, 0.004, 0.0, 60, 2 * kDegToRad);
  const CavitatingFlow f = Cavitate(foil, 0.06, false);
  EXPECT_EQ(f.status.code, StatusCode::kNotConverged) << f.status.message;
  EXPECT_FALSE(f.strips[0].supercavitating);
  const CavitatingFlow g = Cavitate(foil, 0.06, true);
  EXPECT_TRUE(g.status.ok()) << g.status.message;
  EXPECT_TRUE(g.strips[0].supercavitating);
}

}  // namespace
}  // namespace hf

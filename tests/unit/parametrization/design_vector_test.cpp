// Design variables on the radial distributions (parametrization/geometry/blade_variable.hpp) and the
// test-support DesignVector (tests/support/design_vector.hpp).
#include "tests/support/design_vector.hpp"

#include <gtest/gtest.h>

#include "parametrization/core/error.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

TEST(DesignVector, InitialReproducesBaselineAndVariablesActWhereNamed) {
  // x = initial gives the baseline exactly; an offset on control point k of the pitch changes P/D
  // at station k by x and nowhere else among the stations; a scale on all chords multiplies c/D.
  const PropellerParams base = test::Dtmb4119();
  BladeVariable dp{"pitch_3", BladeQuantity::kPitch, 3, BladeVariable::Mode::kOffset, -0.2, 0.2};
  BladeVariable dc{"chord_scale", BladeQuantity::kChord, -1, BladeVariable::Mode::kScale, 0.8, 1.2};
  const DesignVector dv(base, {dp, dc});
  ASSERT_EQ(dv.size(), 2);
  EXPECT_EQ(dv.Initial(), (std::vector<double>{0.0, 1.0}));
  const PropellerParams p0 = dv.Apply(dv.Initial());
  const auto& r = base.pitch.abscissae();
  for (double v = 0.2; v <= 0.995; v += 0.01) {
    EXPECT_EQ(p0.pitch(v), base.pitch(v));
    EXPECT_EQ(p0.chord(v), base.chord(v));
  }
  const PropellerParams p1 = dv.Apply({0.05, 1.1});
  for (std::size_t k = 0; k < r.size(); ++k) {
    EXPECT_NEAR(p1.pitch(r[k]), base.pitch(r[k]) + (k == 3 ? 0.05 : 0.0), 1e-14);
    EXPECT_NEAR(p1.chord(r[k]), 1.1 * base.chord(r[k]), 1e-14);
  }
  EXPECT_EQ(dv.Lower(), (std::vector<double>{-0.2, 0.8}));
}

TEST(DesignVector, BadDesignsAreInputErrors) {
  // Outside the bounds, and a design whose blade is invalid (negative chord), are InputErrors
  // naming the variable or the quantity; duplicate names are refused.
  const PropellerParams base = test::Dtmb4119();
  BladeVariable dc{"chord_4", BladeQuantity::kChord, 4, BladeVariable::Mode::kOffset, -1.0, 1.0};
  const DesignVector dv(base, {dc});
  EXPECT_THROW(dv.Apply({1.5}), InputError);
  try {
    dv.Apply({-0.9});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key().rfind("chord", 0), 0u) << e.key();  // the member PropellerParams::chord
  }
  EXPECT_THROW(DesignVector(base, {dc, dc}), InputError);
  BladeVariable bad{"x", BladeQuantity::kPitch, 12, BladeVariable::Mode::kOffset, -1, 1};
  EXPECT_THROW(DesignVector(base, {bad}), InputError);
}

TEST(DesignVector, BSplineControlPoints) {
  // A B-spline pitch distribution: offsetting one control point moves the curve most near its
  // Greville abscissa and leaves the ends (clamped) unchanged unless an end point is moved.
  PropellerParams base = test::Dtmb4119();
  base.pitch = RadialDistribution(DistributionKind::kBSpline, {0.2, 1.0}, {1.1, 1.1, 1.09, 1.08, 1.075});
  BladeVariable d{"p2", BladeQuantity::kPitch, 2, BladeVariable::Mode::kOffset, -0.1, 0.1};
  const DesignVector dv(base, {d});
  const PropellerParams p = dv.Apply({0.05});
  EXPECT_NEAR(p.pitch(0.2), base.pitch(0.2), 1e-15);
  EXPECT_NEAR(p.pitch(1.0), base.pitch(1.0), 1e-15);
  EXPECT_GT(p.pitch(0.6) - base.pitch(0.6), 0.02);
}

}  // namespace
}  // namespace hf

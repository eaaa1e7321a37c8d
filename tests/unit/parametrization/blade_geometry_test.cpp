// Helicoidal blade construction against the DTMB 4119 table.
#include "parametrization/geometry/blade_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "parametrization/core/error.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

// Developed (expanded) coordinates of a point on the cylinder of radius r: (axial x, arc r theta).
Vec2 Developed(const Vec3& p, double r) { return {p[0], r * std::atan2(p[2], p[1])}; }

TEST(Dtmb4119, SectionsReproduceTheTable) {
  // At every tabulated station inside the blade: chord along the helix, nose-tail pitch angle
  // atan(P / (pi D r/R)), maximum thickness (at x/c = 0.45, normal to the mean line) and maximum
  // camber (at x/c = 0.5153) are those of the table, to 1e-10 relative
  // (studies/data/dtmb4119/geometry_10stations.csv).
  const PropellerSurface s(test::Dtmb4119(0.995));
  const auto t = test::ReadCsv(test::StudiesData("dtmb4119/geometry_10stations.csv"));
  const auto rr = t.Numbers("r_R"), cd = t.Numbers("c_D"), pd = t.Numbers("P_D"), tc = t.Numbers("tmax_c"),
             fc = t.Numbers("fmax_c"), phi_deg = t.Numbers("phiP_deg");
  const double D = 0.3048;
  int stations = 0;
  for (std::size_t i = 0; i < rr.size(); ++i) {
    if (rr[i] > 0.995) continue;  // r/R = 1 lies beyond the tip cut
    ++stations;
    const double eta = s.EtaAt(rr[i]), r = rr[i] * D / 2, c = cd[i] * D;
    const Vec2 le = Developed(s.CamberPoint(0.0, eta), r), te = Developed(s.CamberPoint(1.0, eta), r);
    const Vec2 chord = te - le;
    EXPECT_NEAR(chord.norm() / c, 1.0, 1e-10) << "chord at r/R = " << rr[i];
    const double phi = std::atan2(chord[0], chord[1]);
    EXPECT_NEAR(std::tan(phi) * kPi * rr[i] / pd[i], 1.0, 1e-10) << "pitch at r/R = " << rr[i];
    EXPECT_NEAR(phi / kDegToRad, phi_deg[i], 0.01) << "phiP_deg column (2 decimals)";
    // thickness: back and face points at the maximum-thickness location
    const double xt = s.params().section.max_thickness_location();
    const double thick = (Developed(s.Point(Side::kBack, xt, eta), r) - Developed(s.Point(Side::kFace, xt, eta), r)).norm();
    EXPECT_NEAR(thick / (tc[i] * c), 1.0, 1e-10) << "t0 at r/R = " << rr[i];
    // camber: distance of the mean line from the nose-tail line, maximised over x/c
    double f = 0;
    for (int k = 0; k <= 4000; ++k) {
      const double x = 0.505 + 0.02 * k / 4000.0;
      const Vec2 m = Developed(s.CamberPoint(x, eta), r) - le;
      f = std::max(f, (chord[0] * m[1] - chord[1] * m[0]) / chord.norm());  // towards the back
    }
    EXPECT_NEAR(f / (fc[i] * c), 1.0, 1e-10) << "f0 at r/R = " << rr[i];
  }
  EXPECT_EQ(stations, 9);
}

TEST(Dtmb4119, ExpandedAreaRatio) {
  // A_E/A_0 = 0.60 +/- 0.01 (particulars.yaml; a TensorLBM note computes 0.599 from the table).
  const PropellerSurface s(test::Dtmb4119());
  EXPECT_NEAR(s.ExpandedAreaRatio(), 0.60, 0.01);
}

TEST(Propeller, FrameAndSigns) {
  // Frames (docs/conventions.md 2): blade along +y, x downstream; the back (suction side) faces upstream, the LE
  // leads in the direction of rotation (-theta for Omega = (-omega, 0, 0)); blade k is the key
  // blade turned by 2 pi k / Z.
  const PropellerSurface s(test::Dtmb4119());
  const double eta = s.EtaAt(0.7);
  const Vec3 le = s.CamberPoint(0.0, eta), te = s.CamberPoint(1.0, eta);
  EXPECT_LT(le[0], te[0]);                                        // LE upstream of the TE
  EXPECT_LT(std::atan2(le[2], le[1]), std::atan2(te[2], te[1]));  // LE at smaller theta
  const Vec3 back = s.Point(Side::kBack, 0.45, eta), face = s.Point(Side::kFace, 0.45, eta);
  EXPECT_LT(back[0], face[0]);  // back faces upstream
  const Vec3 p1 = RotateToBlade(le, 1, 3);
  EXPECT_NEAR(std::atan2(p1[2], p1[1]) - std::atan2(le[2], le[1]), 2 * kPi / 3, 1e-14);
  EXPECT_NEAR(std::hypot(le[1], le[2]), 0.7 * 0.3048 / 2, 1e-15);
}

TEST(Propeller, SkewAndRakeMoveTheMidChordPoint) {
  // The mid-chord point sits at theta_m = skew and x_m = rake (the generator line).
  PropellerParams p = test::Dtmb4119();
  const auto r = p.chord.abscissae();
  p.skew_deg = RadialDistribution(DistributionKind::kLinear, r, std::vector<double>(r.size(), 20.0));
  p.rake = RadialDistribution(DistributionKind::kLinear, r, std::vector<double>(r.size(), 0.05));
  p.camber = RadialDistribution(DistributionKind::kLinear, r, std::vector<double>(r.size(), 0.0));
  const PropellerSurface s(p);
  const Vec3 m = s.CamberPoint(0.5, s.EtaAt(0.6));
  EXPECT_NEAR(std::atan2(m[2], m[1]), 20.0 * kDegToRad, 1e-14);
  EXPECT_NEAR(m[0], 0.05 * 0.3048, 1e-15);
}

TEST(PropellerValidate, BadInputsNameTheStation) {
  // Each inconsistent geometry is an InputError keyed by the offending member (and station).
  auto expect_error = [](PropellerParams p, const std::string& key, const std::string& fragment) {
    try {
      p.Validate();
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  PropellerParams p = test::Dtmb4119();
  auto r = p.chord.abscissae();
  std::swap(r[3], r[4]);  // r/R not increasing at station 4
  PropellerParams q = p;
  q.chord = RadialDistribution(DistributionKind::kLinear, r, p.chord.values());
  expect_error(q, "chord.abscissae[4]", "must increase");
  auto c = p.chord.values();
  c[5] = -0.01;  // chord <= 0 inside the blade
  q = p;
  q.chord = RadialDistribution(DistributionKind::kCubicSpline, p.chord.abscissae(), c);
  expect_error(q, "chord[5]", "must be > 0");
  auto t = p.thickness.values();
  t[2] = 1.2;  // t0 >= chord
  q = p;
  q.thickness = RadialDistribution(DistributionKind::kCubicSpline, p.thickness.abscissae(), t);
  expect_error(q, "thickness[2]", "t0 >= chord");
  q = p;
  q.blades = 0;
  expect_error(q, "blades", "[1, 12]");
  q = p;
  q.tip_cut = 1.0;  // zero tip chord inside the blade
  expect_error(q, "chord[9]", "tip_cut < 1");
}

TEST(Foil, TwistAndPlanform) {
  // Linear pre-twist about the mid-chord line: the tip chord line is turned by the twist angle,
  // the LE raised towards +z; the root lies in y = 0; elliptic planform chord c0 sqrt(1 - (y/s)^2).
  FoilParams f;
  f.span = 0.1524;
  f.chord = 0.0508;
  f.thickness = 0.00254;
  f.twist_deg = 30;
  f.section = SectionShape(ThicknessForm::kRectangular, MeanlineForm::kNone);
  const FoilSurface s(f);
  const Vec3 le = s.CamberPoint(0.0, 1.0), te = s.CamberPoint(1.0, 1.0);
  EXPECT_NEAR(std::atan2(le[2] - te[2], te[0] - le[0]), 30.0 * kDegToRad, 1e-14);
  EXPECT_NEAR(le[1], 0.1524, 1e-15);
  EXPECT_NEAR(s.CamberPoint(0.3, 0.0)[1], 0.0, 1e-15);
  EXPECT_NEAR((s.Point(Side::kBack, 0.3, 0.5) - s.Point(Side::kFace, 0.3, 0.5)).norm(), 0.00254, 1e-15);
  FoilParams e = f;
  e.planform = FoilParams::Planform::kElliptic;
  e.tip_cut = 0.99;
  const FoilSurface se(e);
  EXPECT_NEAR(se.Chord(1.0), 0.0508 * std::sqrt(1 - 0.99 * 0.99), 1e-15);
}

}  // namespace
}  // namespace hf

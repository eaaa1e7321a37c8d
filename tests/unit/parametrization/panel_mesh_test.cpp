// BEM panel mesh (parametrization/meshing/panel_mesh.hpp): closure, orientation, counts, wake, hub.
#include "parametrization/meshing/panel_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "parametrization/core/error.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

MeshOptions Options(int nc, int mr) {
  MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  return o;
}

std::vector<int> ClosedBlade(const PanelMesh& m, int blade) {
  std::vector<int> ids;
  for (int p = 0; p < static_cast<int>(m.panels.size()); ++p) {
    const auto& q = m.panels[p];
    if (q.blade == blade && (q.kind == PanelKind::kBlade || q.kind == PanelKind::kTipCap || q.kind == PanelKind::kRootCap))
      ids.push_back(p);
  }
  return ids;
}

double TotalArea(const PanelMesh& m, const std::vector<int>& ids) {
  double a = 0;
  for (int p : ids) a += m.panels[p].area;
  return a;
}

TEST(PanelMesh, Dtmb4119CountsAndClosedBlade) {
  // NNODE = NC (MR + 1) blade nodes per blade (sharp section); NC x MR blade panels; NC/2 panels in
  // each cap. Each closed blade (surface + caps): |sum n_i S_i| < 1e-10 of its area, and its
  // divergence-theorem volume is positive (normals into the fluid).
  const PropellerSurface s(test::Dtmb4119());
  const MeshOptions o = Options(40, 20);
  const PanelMesh m = BuildPanelMesh(s, o);
  EXPECT_EQ(m.ring_nodes, 40);
  EXPECT_EQ(m.nodes_per_blade, 40 * 21);
  EXPECT_EQ(static_cast<int>(m.PanelsOfKind(PanelKind::kBlade).size()), 3 * 40 * 20);
  EXPECT_EQ(static_cast<int>(m.PanelsOfKind(PanelKind::kTipCap).size()), 3 * 20);
  EXPECT_EQ(static_cast<int>(m.PanelsOfKind(PanelKind::kRootCap).size()), 3 * 20);
  for (int b = 0; b < 3; ++b) {
    const auto ids = ClosedBlade(m, b);
    EXPECT_LT(m.VectorArea(ids).norm(), 1e-10 * TotalArea(m, ids)) << "blade " << b;
    EXPECT_GT(m.EnclosedVolume(ids), 0.0);
  }
  // Back panels point upstream-ish (-x) at mid-span, face panels downstream (+x).
  for (const auto& p : m.panels) {
    if (p.kind != PanelKind::kBlade || p.blade != 0 || p.strip != 10) continue;
    if (p.side == PanelSide::kBack && p.chord_index == 30) {
      EXPECT_LT(p.normal[0], -0.5);
    }
    if (p.side == PanelSide::kFace && p.chord_index == 10) {
      EXPECT_GT(p.normal[0], 0.5);
    }
  }
}

TEST(PanelMesh, SpacingAndRingOrder) {
  // Cosine chordwise spacing x_i = (1 - cos(pi i / N)) / 2, identical on face and back; ring 0 is
  // the TE, ring N the LE; half-cosine spanwise spacing clusters at the tip.
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o = Options(20, 8);
  o.spanwise_spacing = Spacing::kHalfCosineTip;
  const PanelMesh m = BuildPanelMesh(s, o);
  for (int i = 0; i <= 10; ++i) EXPECT_NEAR(m.xc[i], 0.5 * (1 - std::cos(kPi * i / 10)), 1e-15);
  EXPECT_EQ(m.RingIndex(Side::kFace, 10), 0);
  EXPECT_EQ(m.RingIndex(Side::kBack, 10), 0);
  EXPECT_EQ(m.RingIndex(Side::kFace, 0), 10);
  EXPECT_EQ(m.RingIndex(Side::kBack, 0), 10);
  EXPECT_EQ(m.RingIndex(Side::kBack, 1), 11);
  EXPECT_LT(m.eta[8] - m.eta[7], m.eta[1] - m.eta[0]);
  // TE node = camber point at x = 1; LE node at x = 0
  EXPECT_EQ(m.nodes[m.BladeNode(0, 3)], s.Point(Side::kFace, 1.0, m.eta[3]));
}

TEST(PanelMesh, WakeFollowsThePitchHelix) {
  // Wake strip j starts at TE node j, advances P(r) per revolution along x at constant radius and
  // turns towards +theta (behind the blade for Omega = (-omega, 0, 0)); its normals match the back.
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o = Options(20, 6);
  o.wake.revolutions = 2;
  o.wake.panel_angle_deg = 10;
  const PanelMesh m = BuildPanelMesh(s, o);
  EXPECT_EQ(m.wake_panels_per_strip, 72);
  const auto wake = m.PanelsOfKind(PanelKind::kWake);
  EXPECT_EQ(static_cast<int>(wake.size()), 3 * 6 * 72);
  const Panel& first = m.panels[wake[3 * 72]];  // blade 0, strip 3, age 0
  EXPECT_EQ(first.strip, 3);
  EXPECT_EQ(first.nodes[0], m.BladeNode(0, 3));
  const Panel& rev = m.panels[wake[3 * 72 + 35]];  // age 35: its far corner is after one revolution
  const Vec3 a = m.nodes[first.nodes[0]], b = m.nodes[rev.nodes[1]];
  const double rr = s.RadiusRatio(m.eta[3]);
  EXPECT_NEAR(b[0] - a[0], s.params().pitch(rr) * 0.3048, 1e-12);
  EXPECT_NEAR(std::hypot(b[1], b[2]), std::hypot(a[1], a[2]), 1e-12);
  const Panel& w1 = m.panels[wake[3 * 72 + 1]];
  EXPECT_GT(std::atan2(m.nodes[w1.nodes[1]][2], m.nodes[w1.nodes[1]][1]), std::atan2(a[2], a[1]));
  EXPECT_LT(first.normal[0], 0.0);  // + side (back) upstream
  // a per-radius wake pitch table: strip 3's wake advances P_w(r) per revolution
  o.wake.pitch = "table";
  o.wake.table_r_over_R = {0.2, 0.6, 1.0};
  o.wake.table_pitch_over_D = {0.9, 1.0, 1.1};  // linear in r/R, reproduced by the spline
  const PanelMesh mt = BuildPanelMesh(s, o);
  const auto wt = mt.PanelsOfKind(PanelKind::kWake);
  const Vec3 at = mt.nodes[mt.panels[wt[3 * 72]].nodes[0]], bt = mt.nodes[mt.panels[wt[3 * 72 + 35]].nodes[1]];
  EXPECT_NEAR(bt[0] - at[0], (0.9 + 0.25 * (rr - 0.2)) * 0.3048, 1e-12);
}

TEST(PanelMesh, PropellerWithHubIsClosed) {
  // Z blades + Z hub sectors (sharing the blade root nodes) form one closed surface:
  // |sum n S| < 1e-10 of the area; the enclosed volume exceeds the hub cylinder's.
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o = Options(20, 10);
  o.hub.enabled = true;
  o.wake.enabled = false;
  const PanelMesh m = BuildPanelMesh(s, o);
  EXPECT_TRUE(m.PanelsOfKind(PanelKind::kRootCap).empty());
  std::vector<int> ids;
  for (int p = 0; p < static_cast<int>(m.panels.size()); ++p)
    if (m.panels[p].kind != PanelKind::kWake) ids.push_back(p);
  EXPECT_LT(m.VectorArea(ids).norm(), 1e-10 * TotalArea(m, ids));
  const double rh = 0.2 * 0.1524, len = 0.3048 * 0.6;  // cylinder between the hub ends, roughly
  EXPECT_GT(m.EnclosedVolume(ids), 0.5 * kPi * rh * rh * len);
  for (int p : m.PanelsOfKind(PanelKind::kHub)) {
    const Panel& q = m.panels[p];
    if (q.area > 0) {
      EXPECT_GE(q.normal.dot(Vec3(0, q.centroid[1], q.centroid[2])), 0.0);
    }
  }
}

TEST(PanelMesh, BladeVolumeConvergesUnderRefinement) {
  // Volume of the bilinear panel blade converges at second order in the panel size: the change
  // between successive grids falls by about 4 (at least 3).
  const PropellerSurface s(test::Dtmb4119());
  std::vector<double> v;
  for (int k : {1, 2, 4}) {
    const PanelMesh m = BuildPanelMesh(s, Options(20 * k, 10 * k));
    v.push_back(m.EnclosedVolume(ClosedBlade(m, 0)));
  }
  EXPECT_GT(std::abs(v[1] - v[0]) / std::abs(v[2] - v[1]), 3.0);
}

TEST(PanelMesh, BluntPlateHasEdgePanels) {
  // A rectangular section (plate): K = NC + 2 ring nodes, one LE and one TE edge panel per strip;
  // still closed with the caps.
  FoilParams f;
  f.span = 0.15;
  f.chord = 0.05;
  f.thickness = 0.0025;
  f.twist_deg = 30;
  f.section = SectionShape(ThicknessForm::kRectangular, MeanlineForm::kNone);
  const FoilSurface s(f);
  const PanelMesh m = BuildPanelMesh(s, Options(20, 10));
  EXPECT_EQ(m.ring_nodes, 22);
  int edges = 0;
  for (const auto& p : m.panels) edges += p.side == PanelSide::kEdge;
  EXPECT_EQ(edges, 2 * 10);
  const auto ids = ClosedBlade(m, 0);
  EXPECT_LT(m.VectorArea(ids).norm(), 1e-10 * TotalArea(m, ids));
  // Exact volume of the twisted plate: every cross-section y = const has area c t (Cavalieri),
  // V = s c t. The bilinear panels between twisted sections cut the helicoidal faces: the error
  // is second order in the spanwise panel size (< 1e-3 at MR = 10, falling about 4x at MR = 20).
  const double exact = 0.15 * 0.05 * 0.0025;
  const double e10 = std::abs(m.EnclosedVolume(ids) / exact - 1);
  const PanelMesh m20 = BuildPanelMesh(s, Options(20, 20));
  const double e20 = std::abs(m20.EnclosedVolume(ClosedBlade(m20, 0)) / exact - 1);
  EXPECT_LT(e10, 1e-3);
  EXPECT_NEAR(e10 / e20, 4.0, 0.4);
}

TEST(MeshOptions, BadValues) {
  // NC odd or too small, too few elements for C3D20R, a wake shorter than one panel.
  auto key_of = [](MeshOptions o) {
    try {
      o.Validate();
    } catch (const InputError& e) {
      return e.key() + ": " + e.what();
    }
    return std::string("ok");
  };
  MeshOptions o;
  o.chordwise_panels = 41;
  EXPECT_EQ(key_of(o).rfind("chordwise_panels: chordwise_panels = 41 must be even", 0), 0u) << key_of(o);
  o.chordwise_panels = 2;
  EXPECT_NE(key_of(o).find("[4, 400]"), std::string::npos);
  o = MeshOptions();
  o.spanwise_panels = 1;
  EXPECT_EQ(key_of(o).rfind("spanwise_panels: a one-layer hex20r", 0), 0u) << key_of(o);
  o.fe_element = FeElement::kHex20;
  EXPECT_EQ(key_of(o), "ok");
  o = MeshOptions();
  o.wake.revolutions = 0.01;
  o.wake.panel_angle_deg = 6;
  EXPECT_NE(key_of(o).find("shorter than one panel"), std::string::npos) << key_of(o);
}

}  // namespace
}  // namespace hf

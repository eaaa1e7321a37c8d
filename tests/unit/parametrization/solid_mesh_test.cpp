// FEM solid mesh (parametrization/meshing/solid_mesh.hpp): coincidence with the BEM nodes,
// element layout, Jacobians and volume.
#include "parametrization/meshing/solid_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "parametrization/core/shape_functions.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

MeshOptions Options(int nc, int mr, int layers = 1) {
  MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.fe_layers = layers;
  return o;
}

std::vector<int> ClosedKeyBlade(const PanelMesh& m) {
  std::vector<int> ids;
  for (int p = 0; p < static_cast<int>(m.panels.size()); ++p) {
    const auto& q = m.panels[p];
    if (q.blade == 0 && (q.kind == PanelKind::kBlade || q.kind == PanelKind::kTipCap || q.kind == PanelKind::kRootCap))
      ids.push_back(p);
  }
  return ids;
}

TEST(SolidMesh, OuterCornerNodesAreTheBemNodesBitForBit) {
  // Every corner node of every key-blade panel is a solid-mesh node with the same id and
  // bit-identical coordinates (Young (2007) sect. 2.8: coupling without interpolation); every
  // outer element face's corner nodes are panel corners.
  const PropellerSurface s(test::Dtmb4119());
  const MeshOptions o = Options(40, 20);
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  ASSERT_EQ(sm.bem_nodes, pm.nodes_per_blade);
  for (const auto& p : pm.panels) {
    if (p.blade != 0 || p.kind == PanelKind::kWake) continue;
    for (int v : p.nodes) {
      ASSERT_LT(v, sm.bem_nodes);
      EXPECT_EQ(std::memcmp(sm.nodes[v].data(), pm.nodes[v].data(), 3 * sizeof(double)), 0) << "node " << v;
    }
  }
  // node_param: every node is the surface point (or through-thickness point) of its parameters
  ASSERT_EQ(sm.node_param.size(), sm.nodes.size());
  for (std::size_t v = 0; v < sm.nodes.size(); ++v) {
    const auto& q = sm.node_param[v];
    const Vec3 f = s.Point(Side::kFace, q[0], q[1]), b = s.Point(Side::kBack, q[0], q[1]);
    const Vec3 expect = q[2] == 0.5 && (f - b).norm() == 0 ? f : s.ThroughThickness(f, b, q[2]);
    EXPECT_LT((sm.nodes[v] - expect).norm(), 1e-15) << "node " << v;
  }
  // Hex element (i, j): corner 1..4 = face (i, j), (i+1, j), (i+1, j+1), (i, j+1); 5..8 the back.
  const SolidElement& e = sm.elements[5 * 20 + 7];  // strip 5, chord element 7 (an interior hex)
  ASSERT_EQ(e.type, ElementType::kHex20);
  EXPECT_EQ(e.nodes[0], pm.BladeNode(pm.RingIndex(Side::kFace, 7), 5));
  EXPECT_EQ(e.nodes[2], pm.BladeNode(pm.RingIndex(Side::kFace, 8), 6));
  EXPECT_EQ(e.nodes[4], pm.BladeNode(pm.RingIndex(Side::kBack, 7), 5));
  EXPECT_EQ(e.nodes[6], pm.BladeNode(pm.RingIndex(Side::kBack, 8), 6));
}

TEST(SolidMesh, LayoutHexInsideWedgesWhereTheSectionCloses) {
  // NC/2 x MR elements per layer; a Wedge15 at the LE and the TE of every strip; 20-node hexes
  // inside. Node count of a one-layer quadratic mesh: corner K (MR+1), surface mid-edges
  // K (MR+1) + K MR, through-thickness mid-edges (N-1)(MR+1).
  const PropellerSurface s(test::Dtmb4119());
  const MeshOptions o = Options(20, 10);
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  int hex = 0, wedge = 0;
  for (const auto& e : sm.elements) {
    if (e.type == ElementType::kHex20) ++hex;
    if (e.type == ElementType::kWedge15) {
      ++wedge;
      EXPECT_TRUE(e.chord_index == 0 || e.chord_index == 9);
    }
    std::set<int> unique(e.nodes.begin(), e.nodes.end());
    EXPECT_EQ(unique.size(), e.nodes.size());  // no collapsed nodes inside an element
  }
  EXPECT_EQ(hex, 8 * 10);
  EXPECT_EQ(wedge, 2 * 10);
  const int k = 20, mr = 10, n = 10;
  EXPECT_EQ(static_cast<int>(sm.nodes.size()), k * (mr + 1) + k * (mr + 1) + k * mr + (n - 1) * (mr + 1));
  // clamped set: every node at the root radius r_h
  EXPECT_EQ(static_cast<int>(sm.clamped_nodes.size()), k + k + (n - 1));
  for (int v : sm.clamped_nodes) EXPECT_NEAR(std::hypot(sm.nodes[v][1], sm.nodes[v][2]), 0.2 * 0.1524, 1e-12);
}

TEST(SolidMesh, JacobiansPositiveAtEveryIntegrationPoint) {
  // DTMB 4119 at NC x MR = 20x10, 40x20, 60x30 (one layer), and 40x20 with 3 layers and with
  // linear elements: det J > 0 at every point of the stiffness and mass rules.
  const PropellerSurface s(test::Dtmb4119());
  struct Case { int nc, mr, layers; FeElement el; };
  for (const Case c : {Case{20, 10, 1, FeElement::kHex20R}, Case{40, 20, 1, FeElement::kHex20R},
                       Case{60, 30, 1, FeElement::kHex20R}, Case{40, 20, 3, FeElement::kHex20},
                       Case{40, 20, 1, FeElement::kHex8}}) {
    MeshOptions o = Options(c.nc, c.mr, c.layers);
    o.fe_element = c.el;
    const PanelMesh pm = BuildPanelMesh(s, o);
    const SolidMesh sm = BuildSolidMesh(s, pm, o);
    const JacobianReport r = CheckJacobians(sm);
    EXPECT_EQ(r.non_positive, 0) << c.nc << "x" << c.mr << " worst element " << r.min_det_element;
    EXPECT_GT(r.min_det, 0.0);
    EXPECT_GT(r.worst_ratio, 0.0);
  }
}

TEST(SolidMesh, VolumeAgreesWithPanelMeshAndConverges) {
  // Blade volume from the bilinear panels (divergence theorem, PanelMesh::BladeVolume) and from
  // the solid elements (det J). The flat panels cut the convex sections, so the panel volume
  // approaches the solid one from below at second order in the panel size (measured: 2.8 %,
  // 0.71 %, 0.18 % at 20x10, 40x20, 80x40), while the quadratic solid is converged to 1e-4 already
  // at 40x20. Targets: within 0.5 % from 60x30 on, observed order of the difference 2 +/- 0.3, and
  // the solid volume changing < 1e-4 relative between 40x20 and 80x40.
  const PropellerSurface s(test::Dtmb4119());
  std::vector<double> vp, vs;
  for (int k : {2, 3, 4}) {
    const MeshOptions o = Options(20 * k, 10 * k);
    const PanelMesh pm = BuildPanelMesh(s, o);
    const SolidMesh sm = BuildSolidMesh(s, pm, o);
    vp.push_back(pm.BladeVolume(0));
    vs.push_back(SolidVolume(sm));
    if (k >= 3) {
      EXPECT_LT(std::abs(vp.back() / vs.back() - 1), 5e-3) << "grid " << 20 * k << "x" << 10 * k;
    }
    EXPECT_LT(vp.back(), vs.back());
    // the closed-surface (1/3 x.n, caps included) volume is positive and within 1.5 %
    EXPECT_NEAR(pm.EnclosedVolume(ClosedKeyBlade(pm)) / vs.back(), 1.0, 1.5e-2);
  }
  const double order = std::log(std::abs(vp[0] - vs[0]) / std::abs(vp[2] - vs[2])) / std::log(2.0);
  EXPECT_NEAR(order, 2.0, 0.3);
  EXPECT_LT(std::abs(vs[2] / vs[0] - 1), 1e-4);
}

TEST(SolidMesh, PlateIsAllHexAndExactVolume) {
  // Rectangular section: no wedges; the twisted plate's quadratic elements recover the exact
  // volume s c t to 1e-6 relative (the twist is smooth).
  FoilParams f;
  f.span = 0.1524;
  f.chord = 0.0508;
  f.thickness = 0.00254;
  f.twist_deg = 30;
  f.section = SectionShape(ThicknessForm::kRectangular, MeanlineForm::kNone);
  const FoilSurface s(f);
  MeshOptions o = Options(20, 10);
  o.chordwise_spacing = Spacing::kUniform;
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  for (const auto& e : sm.elements) EXPECT_EQ(e.type, ElementType::kHex20);
  EXPECT_EQ(sm.elements.size(), 100u);
  EXPECT_NEAR(SolidVolume(sm) / (0.1524 * 0.0508 * 0.00254), 1.0, 1e-6);
  EXPECT_EQ(CheckJacobians(sm).non_positive, 0);

  // A non-finite node makes its elements invalid: det J = NaN is counted with det J <= 0 and named
  // (a NaN compared with min/max would otherwise drop out of the report unseen).
  SolidMesh bad = sm;
  const int e7 = 7;
  bad.nodes[static_cast<std::size_t>(bad.elements[e7].nodes[0])][1] = std::nan("");
  const JacobianReport r = CheckJacobians(bad);
  EXPECT_GE(r.non_positive, 1);
  EXPECT_LT(r.min_det, 0.0);
  EXPECT_TRUE(r.min_det_element == e7 || r.non_positive > 1) << r.min_det_element;
}

}  // namespace
}  // namespace hf

namespace hf {
namespace {

TEST(SolidMesh, MidEdgeNodesOfClusteredEndsAreNotQuarterPoints) {
  // The cosine (chordwise) and half-cosine (spanwise, tip) spacings are quadratic in the grid index
  // at their clustered ends; a mid-edge node at the parametric mid-point would sit at the quarter
  // point of the end interval (a singular quarter-point element: det J -> 0 at the edge; DTMB 4119
  // 20x10 with half-cosine spacing had a non-positive Jacobian, 40x20 a worst det J ratio of 0.002).
  // LatticeParameter puts it midway between its grid lines.
  EXPECT_DOUBLE_EQ(LatticeParameter(Spacing::kCosine, 1, 10),
                   0.5 * (SpacingParameter(Spacing::kCosine, 0.0) + SpacingParameter(Spacing::kCosine, 0.1)));
  EXPECT_DOUBLE_EQ(LatticeParameter(Spacing::kHalfCosineTip, 6, 3), SpacingParameter(Spacing::kHalfCosineTip, 1.0));
  const PropellerSurface s(test::Dtmb4119());
  for (auto [nc, mr] : {std::pair{20, 10}, std::pair{40, 20}}) {
    MeshOptions o = Options(nc, mr);
    o.spanwise_spacing = Spacing::kHalfCosineTip;
    const PanelMesh pm = BuildPanelMesh(s, o);
    const SolidMesh sm = BuildSolidMesh(s, pm, o);
    const JacobianReport r = CheckJacobians(sm);
    std::printf("[mesh] 4119 %dx%d half-cosine tip: worst det J ratio %.4f (element %d)\n", nc, mr, r.worst_ratio,
                r.worst_ratio_element);
    EXPECT_GT(r.min_det, 0.0);
    EXPECT_GT(r.worst_ratio, 0.05);  // measured 0.14 at 40x20 (0.002 with quarter-point mid-edge nodes)
  }
}

}  // namespace
}  // namespace hf

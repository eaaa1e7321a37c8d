// Coupling geometry (solver/coupling/wetted_surface.hpp): panel corners on the structural nodes, the
// transformation T (Young (2007) eq. 37) and the force transfer (its transpose).
#include "solver/coupling/wetted_surface.hpp"

#include <gtest/gtest.h>

#include <random>

#include "solver/bem/propeller_influence.hpp"
#include "solver/coupling/load_transfer.hpp"
#include "solver/fem/material.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

struct Meshes {
  PanelMesh panels;
  SolidMesh solid;
  KeyBladeLayout layout;
};

Meshes Dtmb4119(int nc, int mr) {
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.root_cap = false;
  o.hub.enabled = true;
  Meshes m;
  m.panels = BuildPanelMesh(s, o);
  m.solid = BuildSolidMesh(s, m.panels, o);
  EXPECT_TRUE(MakeKeyBladeLayout(m.panels, &m.layout).ok());
  return m;
}

TEST(WettedSurface, KeyBladePanelsSitOnTheSolidNodesAndHubIsRigid) {
  const Meshes m = Dtmb4119(20, 10);
  WettedSurface w;
  const Status st = MakeWettedSurface(m.panels, m.layout.unknown_panel, m.solid, WettedSurfaceOptions{}, &w);
  ASSERT_TRUE(st.ok()) << st.message;
  int hub = 0;
  for (int i = 0; i < w.size(); ++i) {
    const Panel& p = m.panels.panels[w.mesh_panel[i]];
    EXPECT_EQ(static_cast<bool>(w.elastic[i]), p.kind != PanelKind::kHub) << "panel " << w.mesh_panel[i];
    hub += p.kind == PanelKind::kHub;
    if (w.elastic[i]) {
      for (int c = 0; c < 4; ++c) EXPECT_EQ(w.corners[i][c], p.nodes[c]);  // same ids (solid_mesh.hpp)
    }
  }
  EXPECT_GT(hub, 0);
  // Every wetted node is a BEM node of the key blade.
  for (int a : w.WettedNodes()) EXPECT_LT(a, m.solid.bem_nodes);
}

TEST(WettedSurface, TIsTheCornerAverageOfTheNormalVelocity) {
  const Meshes m = Dtmb4119(20, 10);
  WettedSurface w;
  ASSERT_TRUE(MakeWettedSurface(m.panels, m.layout.unknown_panel, m.solid, WettedSurfaceOptions{}, &w).ok());
  const CouplingMatrix T = NormalVelocityTransform(w);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd v(3 * w.structure_nodes);
  for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = u(gen);
  const Eigen::VectorXd a = T * v, b = PanelNormalVelocity(w, v);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-14);
  // Rigid translation: sigma_i = n_i . d exactly on elastic panels, 0 on the hub.
  const Vec3 d(0.3, -1.2, 0.7);
  Eigen::VectorXd t(3 * w.structure_nodes);
  for (int n = 0; n < w.structure_nodes; ++n) t.segment<3>(3 * n) = d;
  const Eigen::VectorXd s = PanelNormalVelocity(w, t);
  for (int i = 0; i < w.size(); ++i) EXPECT_NEAR(s[i], w.elastic[i] ? w.normal[i].dot(d) : 0.0, 1e-14);
}

TEST(WettedSurface, ForceTransferConservesForceAndMoment) {
  // Target: the sum of nodal forces equals the integrated panel force vector and moment to 1e-10.
  const Meshes m = Dtmb4119(40, 20);
  WettedSurface w;
  ASSERT_TRUE(MakeWettedSurface(m.panels, m.layout.unknown_panel, m.solid, WettedSurfaceOptions{}, &w).ok());
  std::mt19937 gen(7);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> f(w.size());
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int i = 0; i < w.size(); ++i) {
    f[i] = w.elastic[i] ? Vec3(g(gen), g(gen), g(gen)) : Vec3::Zero();
    force += f[i];
    moment += w.center[i].cross(f[i]);
  }
  const Eigen::VectorXd nodal = TransferPanelForces(w, f);
  Vec3 nf = Vec3::Zero(), nm = Vec3::Zero();
  for (int a = 0; a < w.structure_nodes; ++a) {
    const Vec3 fa = nodal.segment<3>(3 * a);
    nf += fa;
    nm += m.solid.nodes[a].cross(fa);
  }
  double fscale = 0, mscale = 0;
  for (int i = 0; i < w.size(); ++i) {
    fscale += f[i].norm();
    mscale += w.center[i].cross(f[i]).norm();
  }
  EXPECT_LT((nf - force).norm() / fscale, 1e-12);
  EXPECT_LT((nm - moment).norm() / mscale, 1e-12);
}

TEST(LoadTransfer, ConsistentFaceLoadsConserveForceAndMoment) {
  // Same target as the corner transfer: nodal forces by the face shape functions, with
  // the minimum-norm moment correction, reproduce the panel forces' resultant and moment about the
  // origin (and hence about any point) to 1e-10 relative.
  const Meshes m = Dtmb4119(40, 20);
  WettedSurface w;
  ASSERT_TRUE(MakeWettedSurface(m.panels, m.layout.unknown_panel, m.solid, WettedSurfaceOptions{}, &w).ok());
  const IsotropicMaterial mat(75e9, 0.33, 2800);
  const Assembler as(m.solid, mat);
  PanelLoadWeights lw;
  const Status st = MakePanelLoadWeights(w, as, &lw);
  ASSERT_TRUE(st.ok()) << st.message;
  double worst_sum = 0;
  for (int i = 0; i < w.size(); ++i) {
    if (!w.elastic[i]) {
      EXPECT_TRUE(lw.nodes[i].empty());
      continue;
    }
    EXPECT_TRUE(lw.nodes[i].size() == 8 || lw.nodes[i].size() == 6) << "panel " << i;  // quad8 / tri6 face
    double sum = 0;
    for (const auto& [a, wa] : lw.nodes[i]) sum += wa;
    worst_sum = std::max(worst_sum, std::abs(sum - 1));
  }
  EXPECT_LT(worst_sum, 1e-12);  // partition of unity kept by the correction
  std::mt19937 gen(11);
  std::normal_distribution<double> g(0, 1);
  std::vector<Vec3> f(w.size());
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  double fscale = 0, mscale = 0;
  for (int i = 0; i < w.size(); ++i) {
    f[i] = w.elastic[i] ? Vec3(g(gen), g(gen), g(gen)) : Vec3::Zero();
    force += f[i];
    moment += w.center[i].cross(f[i]);
    fscale += f[i].norm();
    mscale += w.center[i].cross(f[i]).norm();
  }
  const Eigen::VectorXd nodal = TransferPanelForces(w, lw, f);
  Vec3 nf = Vec3::Zero(), nm = Vec3::Zero();
  for (int a = 0; a < w.structure_nodes; ++a) {
    nf += nodal.segment<3>(3 * a);
    nm += m.solid.nodes[a].cross(Vec3(nodal.segment<3>(3 * a)));
  }
  EXPECT_LT((nf - force).norm() / fscale, 1e-12);
  EXPECT_LT((nm - moment).norm() / mscale, 1e-12);
  // A panel that is not an element face is an error naming it.
  WettedSurface bad = w;
  for (int i = 0; i < bad.size(); ++i)
    if (bad.elastic[i]) {
      bad.corners[i][0] = bad.corners[i][2];
      break;
    }
  EXPECT_EQ(MakePanelLoadWeights(bad, as, &lw).code, StatusCode::kInvalidInput);
}

TEST(WettedSurface, MismatchedStructuralMeshIsAnErrorNamingThePanel) {
  Meshes m = Dtmb4119(20, 10);
  // Move one BEM node of the solid: no structural node at that panel node any more.
  const int moved = m.panels.BladeNode(5, 4);
  m.solid.nodes[moved] += Vec3(0, 0, 1e-4);
  WettedSurface w;
  const Status st = MakeWettedSurface(m.panels, m.layout.unknown_panel, m.solid, WettedSurfaceOptions{}, &w);
  EXPECT_EQ(st.code, StatusCode::kInvalidInput);
  EXPECT_NE(st.message.find("panel node " + std::to_string(moved)), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("must coincide"), std::string::npos) << st.message;
  // A renumbered structure (same coordinates, permuted ids) is matched by position.
  Meshes r = Dtmb4119(20, 10);
  std::swap(r.solid.nodes[0], r.solid.nodes[r.solid.nodes.size() - 1]);
  ASSERT_TRUE(MakeWettedSurface(r.panels, r.layout.unknown_panel, r.solid, WettedSurfaceOptions{}, &w).ok());
  bool found = false;
  for (int i = 0; i < w.size(); ++i)
    for (int c = 0; c < 4; ++c)
      if (w.elastic[i] && r.panels.panels[w.mesh_panel[i]].nodes[c] == 0) {
        EXPECT_EQ(w.corners[i][c], static_cast<int>(r.solid.nodes.size()) - 1);
        found = true;
      }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace hf

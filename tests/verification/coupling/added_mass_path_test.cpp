// docs/validation.md C2: rigid translation of a sphere and of prolate spheroids through the coupling path
// (T from "structural" node velocities to panel normal velocities, C = A^-1 B, M^h = -rho T^T S C T,
// solver/coupling/hydro_matrices.hpp) gives the exact added mass: sphere 0.5 rho V, spheroid Lamb's
// k1 (axial) and k2 (transverse) (tests/data/added_mass/lamb_k_factors_prolate.csv, *_formula
// columns). Also: the lumped added mass (paper eq. 43) conserves each direction's total to
// round-off, and the three ways of getting r_d^T M^h r_d (lumped totals, the consistent product
// M^h r_d, the reduced consistent matrix) agree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/body_meshes.hpp"
#include "solver/bem/closed_body.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/wet_modes.hpp"

namespace hf {
namespace {

/// A "structure" whose nodes are the panel nodes (no elements: only T needs the nodes).
SolidMesh NodesOnly(const PanelMesh& mesh) {
  SolidMesh s;
  s.nodes = mesh.nodes;
  return s;
}

struct PathResult {
  Eigen::Vector3d lumped_total, lumped_sum, product, reduced;
  double asymmetry = 0;
  int panels = 0, negative = 0;
};

PathResult RunPath(const PanelMesh& mesh, double rho) {
  PathResult r;
  const SolidMesh solid = NodesOnly(mesh);
  std::vector<int> ids(mesh.panels.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  WettedSurface ws;
  Status st = MakeWettedSurface(mesh, ids, solid, WettedSurfaceOptions{}, &ws);
  EXPECT_TRUE(st.ok()) << st.message;
  ClosedBodySolver solver(mesh);
  HydroelasticMatrices h;
  st = MakeStillWaterMatrices(solver, ws, rho, &h);
  EXPECT_TRUE(st.ok()) << st.message;
  const LumpedHydro lh = LumpHydroMatrices(h);
  r.lumped_total = lh.added_mass.total;
  r.lumped_sum = lh.added_mass.LumpedTotals();
  r.asymmetry = lh.asymmetry;
  r.negative = lh.added_mass.negative_entries;
  r.panels = static_cast<int>(mesh.panels.size());
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  Eigen::MatrixXd X(h.surface.size(), 3);
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd rd = Eigen::VectorXd::Zero(dofs);
    for (int a = 0; a < dofs / 3; ++a) rd[3 * a + d] = 1.0;
    r.product[d] = rd.dot(AddedMassTimes(h, rd));
    X.col(d) = PanelNormalVelocity(h.surface, rd);
  }
  r.reduced = ReducedAddedMass(h, X).diagonal();
  return r;
}

TEST(AddedMassPathC2, SphereTranslationGivesHalfTheDisplacedMass) {
  const double a = 0.5, rho = 1000.0, ref = 0.5 * rho * 4.0 / 3.0 * kPi * a * a * a;
  double prev_err = 1.0;
  for (int n : {8, 13, 18}) {
    const PathResult r = RunPath(MakeCubeSphereMesh(a, n), rho);
    const double err = (r.lumped_total / ref).array().abs().maxCoeff() > 0
                           ? (r.lumped_total.array() / ref - 1.0).abs().maxCoeff()
                           : 1.0;
    std::printf("[C2] sphere %5d panels: m_d/(0.5 rho V) = %.5f %.5f %.5f, asymmetry %.2e, negative %d\n",
                r.panels, r.lumped_total[0] / ref, r.lumped_total[1] / ref, r.lumped_total[2] / ref, r.asymmetry,
                r.negative);
    for (int d = 0; d < 3; ++d) {
      // The lumped added mass conserves the total of each direction (paper eq. 43) to round-off.
      EXPECT_NEAR(r.lumped_sum[d] / r.lumped_total[d], 1.0, 1e-12);
      // Consistent product r^T M^h r and reduced matrix give the same total (same algebra).
      EXPECT_NEAR(r.product[d] / r.lumped_total[d], 1.0, 1e-12);
      EXPECT_NEAR(r.reduced[d] / r.lumped_total[d], 1.0, 1e-12);
    }
    EXPECT_EQ(r.negative, 0);  // smooth body: every consistent diagonal entry is positive
    if (n == 13) {
      EXPECT_LT(err, 0.01);  // C2: within 1 % at ~1000 panels (1014)
    }
    EXPECT_LT(err, prev_err);  // converges under refinement
    prev_err = err;
  }
}

TEST(AddedMassPathC2, ProlateSpheroidTranslationMatchesLamb) {
  // Lamb's factors (formulas.yaml / lamb_k_factors_prolate.csv, *_formula columns) for L/D = 2, 4.
  struct Row {
    double ld, k1, k2;
  };
  for (const Row& ref : {Row{2.0, 0.21002, 0.70421}, Row{4.0, 0.08156, 0.85976}}) {
    const double b = 0.25, a = ref.ld * b, rho = 1000.0, m = rho * 4.0 / 3.0 * kPi * a * b * b;
    const PathResult r = RunPath(MakeEllipsoidCubeMesh(a, b, b, 13), rho);
    std::printf("[C2] spheroid L/D %.0f %d panels: k1 %.5f (Lamb %.5f, %+.2f %%), k2 %.5f %.5f (Lamb %.5f)\n", ref.ld,
                r.panels, r.lumped_total[0] / m, ref.k1, 100 * (r.lumped_total[0] / m / ref.k1 - 1),
                r.lumped_total[1] / m, r.lumped_total[2] / m, ref.k2);
    EXPECT_NEAR(r.lumped_total[0] / m / ref.k1, 1.0, 0.01);  // C2/H4: 1 % at ~1000 panels
    EXPECT_NEAR(r.lumped_total[1] / m / ref.k2, 1.0, 0.01);
    EXPECT_NEAR(r.lumped_total[2] / m / ref.k2, 1.0, 0.01);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(r.lumped_sum[d] / r.lumped_total[d], 1.0, 1e-12);
  }
}

TEST(AddedMassPathC2, NonPositiveDefiniteWetMassIsReported) {
  // A wet mass that is not positive definite (here: the added mass with its sign flipped, the
  // classic sign error of pitfall 6) is refused with a status, not solved.
  const PanelMesh mesh = MakeCubeSphereMesh(0.5, 6);
  const SolidMesh solid = NodesOnly(mesh);
  std::vector<int> ids(mesh.panels.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  WettedSurface ws;
  ASSERT_TRUE(MakeWettedSurface(mesh, ids, solid, WettedSurfaceOptions{}, &ws).ok());
  ClosedBodySolver solver(mesh);
  HydroelasticMatrices h;
  ASSERT_TRUE(MakeStillWaterMatrices(solver, ws, 1000.0, &h).ok());
  h.C = -h.C;  // the wrong sign
  const int dofs = 3 * static_cast<int>(mesh.nodes.size());
  // "Structure": point masses of 1 kg per DOF, unit springs; basis = the three translations.
  const DofMap dof_map(dofs / 3, {});
  SparseMatrix K(dofs, dofs), M(dofs, dofs);
  K.setIdentity();
  M.setIdentity();
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(dofs, 3);
  for (int a = 0; a < dofs / 3; ++a)
    for (int d = 0; d < 3; ++d) basis(3 * a + d, d) = 1.0;
  const ReducedWetModes w = SolveWetModesConsistent(K, M, dof_map, h, basis, 3);
  EXPECT_EQ(w.status.code, StatusCode::kNotPositiveDefinite);
  EXPECT_NE(w.status.message.find("not positive definite"), std::string::npos) << w.status.message;
  // Lumped path: a negative entry is refused too.
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(dofs);
  lumped[7] = -1.0;
  const ModalResult lm = SolveWetModesLumped(K, M, dof_map, lumped, ModalOptions{});
  EXPECT_EQ(lm.status.code, StatusCode::kNotPositiveDefinite);
  EXPECT_NE(lm.status.message.find("node 2"), std::string::npos) << lm.status.message;
}

}  // namespace
}  // namespace hf

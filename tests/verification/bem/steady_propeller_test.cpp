// H6 (docs/validation.md): DTMB 4119 open water by the steady key-blade Morino solver
// (docs/theory.md 2.1-2.9, 2.11) vs the PROPAN2020 inviscid panel results
// (studies/data/dtmb4119/open_water_propan_inviscid_panel.csv, column KTP = blade thrust of all 3
// blades; PROPAN has a hub, we close the blade root with a root cap: hub not modelled).
// Mesh: test::Dtmb4119() (tip cut 0.995), NC x MR cosine chordwise / half-cosine to the tip,
// root cap (as studies/cases/dtmb4119_open_water.yaml) or, for the like-for-like comparison with
// PROPAN (whose blade K_T is computed with a hub sector), the mesher's hub (8 x 8 x 8 sector
// panels): without the hub K_T is 1-4 % lower at J = 0.5-0.7 and higher at J >= 1 (the root
// unloads), with it 40x20 is within 1.1 % of PROPAN at J = 0.5-0.9; geometric-pitch wake of 3 revolutions re-panelled by RepanelWake (first panel = TE
// panel length, growth 1.25, at most 15 deg).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/steady_solver.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/support/dtmb4119_panels.hpp"
#include "tests/support/dtmb4119_mesh.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

PanelMesh Mesh4119(int nc, int mr, bool hub = false, double revolutions = 3.0) {
  return test::Dtmb4119Mesh(nc, mr, hub, revolutions);
}

/// PROPAN blade K_T (KTP) and K_Q (KQP) by J.
std::map<double, std::pair<double, double>> Propan() {
  const test::CsvTable t = test::ReadCsv(test::StudiesData("dtmb4119/open_water_propan_inviscid_panel.csv"));
  const auto j = t.Numbers("J"), kt = t.Numbers("KTP"), kq = t.Numbers("KQP");
  std::map<double, std::pair<double, double>> out;
  for (std::size_t i = 0; i < j.size(); ++i) out[j[i]] = {kt[i], kq[i]};
  return out;
}

TEST(SteadyPropeller, Dtmb4119KtWithinPropan40x20) {
 for (bool hub : {true, false}) {
  const PanelMesh mesh = Mesh4119(40, 20, hub);
  SteadyPropellerSolver solver(mesh, 0.3048);
  ASSERT_TRUE(solver.status().ok()) << solver.status().message;
  const auto ref = Propan();
  for (double J : {0.7, 0.833, 0.9}) {
    OpenWaterPoint ipk, morino;
    SteadyOptions opt;
    ASSERT_TRUE(solver.Solve(J, opt, &ipk).ok()) << ipk.status.message;
    opt.kutta = KuttaCondition::kMorino;
    ASSERT_TRUE(solver.Solve(J, opt, &morino).ok());
    const double kt_ref = ref.at(J).first, kq_ref = ref.at(J).second;
    std::printf("40x20 %s J %.3f: KT %.5f (PROPAN %.5f, %+.2f %%) 10KQ %.5f (PROPAN %.5f, %+.2f %%) | Morino KT %.5f "
                "10KQ %.5f | friction KT %.5f 10KQ %.5f | IPK it %d res %.1e\n",
                hub ? "hub" : "cap", J, ipk.kt_inviscid, kt_ref, 100 * (ipk.kt_inviscid / kt_ref - 1), 10 * ipk.kq_inviscid, 10 * kq_ref,
                100 * (ipk.kq_inviscid / kq_ref - 1), morino.kt_inviscid, 10 * morino.kq_inviscid, ipk.kt, 10 * ipk.kq,
                ipk.flow.kutta_iterations, ipk.flow.kutta_residual);
    // H6: inviscid K_T within 3 % of PROPAN (KTP) at J = 0.7-0.9.
    EXPECT_NEAR(ipk.kt_inviscid / kt_ref, 1.0, 0.03) << "J = " << J;
    // Pressure Kutta converged: max |dCp_TE| < 1e-3 (docs/theory.md 2.5).
    EXPECT_LT(ipk.flow.kutta_residual, 1e-3);
    // Signs (docs/conventions.md 4): K_T, K_Q > 0 for a propeller near design J; friction lowers K_T, raises K_Q.
    EXPECT_GT(ipk.kq_inviscid, 0.0);
    EXPECT_LT(ipk.kt, ipk.kt_inviscid);
    EXPECT_GT(ipk.kq, ipk.kq_inviscid);
  }
 }
}

TEST(SteadyPropeller, BadInputAndNonConvergenceGiveStatus) {
  const PanelMesh mesh = Mesh4119(20, 10);
  SteadyPropellerSolver solver(mesh, 0.3048);
  ASSERT_TRUE(solver.status().ok());
  OpenWaterPoint p;
  EXPECT_EQ(solver.Solve(0.0, SteadyOptions{}, &p).code, StatusCode::kInvalidInput);
  EXPECT_EQ(solver.Solve(-0.5, SteadyOptions{}, &p).code, StatusCode::kInvalidInput);
  SteadyOptions opt;
  opt.kutta_max_iterations = 0;  // Morino start only: |dCp_TE| ~ 1 at the tip -> not converged
  const Status st = solver.Solve(0.833, opt, &p);
  EXPECT_EQ(st.code, StatusCode::kNotConverged);
  EXPECT_FALSE(st.message.empty());
  EXPECT_TRUE(std::isfinite(p.kt) && std::isfinite(p.kq) && std::isfinite(p.kt_inviscid));
  // A mesh without wake -> invalid input, no NaN.
  PanelMesh no_wake = mesh;
  no_wake.wake_panels_per_strip = 0;
  SteadyPropellerSolver bad(no_wake, 0.3048);
  EXPECT_EQ(bad.status().code, StatusCode::kInvalidInput);
  // A zero-area panel (its four corners collapsed onto one point) is refused with a status naming
  // the panel, before any influence coefficient is computed (no NaN).
  PanelMesh degenerate = Mesh4119(20, 10);
  for (int v : degenerate.panels[5].nodes) degenerate.nodes[v] = degenerate.nodes[degenerate.panels[5].nodes[0]];
  UpdatePanelGeometry(degenerate);
  SteadyPropellerSolver sz(degenerate, 0.3048);
  EXPECT_EQ(sz.status().code, StatusCode::kInvalidInput);
  EXPECT_NE(sz.status().message.find("zero area"), std::string::npos) << sz.status().message;
}

// Was 1.15 % (0.15556 -> 0.15377) with the earlier surface-velocity formula (inflow dotted with
// a tangent that had a normal component; straight chord between the two LE control points).
// Measured 2026-12-12 after the fix, J = 0.833: root cap 0.15714 / 0.15423 / 0.15349 (80x40:
// 0.15314), change 0.48 %; hub 0.15617 / 0.15459 / 0.15416 (80x40: 0.15393), change 0.28 %.
TEST(SteadyPropeller, Dtmb4119GridConvergenceLong) {
 for (bool hub : {false, true}) {
  std::vector<double> kt;
  for (auto [nc, mr] : std::vector<std::pair<int, int>>{{20, 10}, {40, 20}, {60, 30}}) {
    const PanelMesh mesh = Mesh4119(nc, mr, hub);
    SteadyPropellerSolver solver(mesh, 0.3048);
    ASSERT_TRUE(solver.status().ok());
    OpenWaterPoint p;
    ASSERT_TRUE(solver.Solve(0.833, SteadyOptions{}, &p).ok());
    kt.push_back(p.kt_inviscid);
    std::printf("grid %dx%d %s J 0.833: KT %.5f 10KQ %.5f (assembly %.2f s, LU %.2f s)\n", nc, mr,
                hub ? "hub" : "cap", p.kt_inviscid,
                10 * p.kq_inviscid, solver.lifting().assembly_seconds(), solver.lifting().factor_seconds());
  }
  const double change = std::abs(kt[2] / kt[1] - 1);
  std::printf("K_T change 40x20 -> 60x30 (%s): %.3f %%\n", hub ? "hub" : "root cap", 100 * change);
  // H6 / docs/theory.md 2.11: K_T change between the two finest grids < 0.5 %.
  EXPECT_LT(change, 0.005);
 }
}

TEST(SteadyPropeller, Dtmb4119WakeAndSweepLong) {
  const auto ref = Propan();
  const PanelMesh mesh3 = Mesh4119(60, 30);  // root cap
  SteadyPropellerSolver s3(mesh3, 0.3048);
  OpenWaterPoint p3;
  ASSERT_TRUE(s3.Solve(0.833, SteadyOptions{}, &p3).ok());
  const std::vector<double> kt = {0.0, 0.0, p3.kt_inviscid};

  // Wake length 3 vs 5 revolutions at 60x30 (reported, bound 0.5 %).
  const PanelMesh mesh5 = Mesh4119(60, 30, false, 5.0);
  SteadyPropellerSolver s5(mesh5, 0.3048);
  OpenWaterPoint p5;
  ASSERT_TRUE(s5.Solve(0.833, SteadyOptions{}, &p5).ok());
  std::printf("wake 5 rev: KT %.5f (3 rev %.5f, %+.3f %%)\n", p5.kt_inviscid, kt[2], 100 * (p5.kt_inviscid / kt[2] - 1));
  EXPECT_NEAR(p5.kt_inviscid / kt[2], 1.0, 0.005);

  // Open-water sweep at 60x30 (one geometry, one LU), with the hub as PROPAN (without it J = 0.7
  // is -3.0 % at 60x30, see the file comment).
  const PanelMesh mesh60 = Mesh4119(60, 30, true);
  SteadyPropellerSolver solver(mesh60, 0.3048);
  for (double J : {0.5, 0.6, 0.7, 0.833, 0.9, 1.0, 1.1}) {
    OpenWaterPoint p, m;
    const Status st = solver.Solve(J, SteadyOptions{}, &p);
    SteadyOptions mo;
    mo.kutta = KuttaCondition::kMorino;
    solver.Solve(J, mo, &m);
    const auto it = ref.find(J);
    std::printf("60x30 J %.3f: KT %.5f 10KQ %.5f eta %.4f | friction KT %.5f 10KQ %.5f eta %.4f | Morino KT %.5f "
                "10KQ %.5f | PROPAN KTP %.5f 10KQP %.5f | %s\n",
                J, p.kt_inviscid, 10 * p.kq_inviscid, p.eta_inviscid, p.kt, 10 * p.kq, p.eta, m.kt_inviscid,
                10 * m.kq_inviscid, it != ref.end() ? it->second.first : 0.0,
                it != ref.end() ? 10 * it->second.second : 0.0, std::string(StatusName(st.code)).c_str());
    if (J >= 0.7 && J <= 0.9) {
      EXPECT_NEAR(p.kt_inviscid / ref.at(J).first, 1.0, 0.03) << "J = " << J;  // H6
    }
  }
}

}  // namespace
}  // namespace hf

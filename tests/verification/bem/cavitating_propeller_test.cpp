// L5 (docs/validation.md): steady sheet cavitation on the DTMB 4119 in uniform inflow by the cavity
// unit on the key-blade solver (solver/bem/steady_cavity.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/steady_cavity.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/support/dtmb4119_panels.hpp"
#include "tests/support/dtmb4119_mesh.hpp"

namespace hf {
namespace {

PanelMesh Mesh4119(int nc, int mr, bool hub) { return test::Dtmb4119Mesh(nc, mr, hub); }

/// r/R of the LE panel of blade strip `ring` (its control point).
double StripRadius(const SteadyPropellerSolver& prop, int ring) {
  const KeyBladeLayout& l = prop.lifting().layout();
  const Vec3 p = prop.lifting().matrices().points[l.grid[static_cast<std::size_t>(ring) * l.ring + l.ring / 2]];
  return std::hypot(p.y(), p.z()) / (0.5 * prop.diameter());
}

struct Case {
  Status status;
  OpenWaterPoint wet, cav;
  CavitatingFlow f;
  double seconds = 0;
};

Case SolveAt(CavitatingPropellerSolver* cav, double sigma, CavityLengthMethod method) {
  Case r;
  CavityOptions co;
  co.sigma = sigma;
  co.length_method = method;
  const auto t0 = std::chrono::steady_clock::now();
  r.status = cav->Solve(0.7, SteadyOptions{}, co, &r.wet, &r.cav, &r.f);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

TEST(CavitatingPropeller, Dtmb4119LeadingEdgeBackSheetOnTheOuterRadii) {
  // L5, DTMB 4119 at J = 0.7, 40 x 20 panels with hub, sigma_n = 3.0 and 2.0: the iteration closes
  // every strip's cavity (|h_end| / s < 1e-4) with both length methods, Newton (the default) in at
  // most 10 iterations (the figure) and the secant in at most 15 (measured: Newton 7 and 8,
  // secant 7 and 12), to the same planform (volume within 0.5 %); the
  // cavity is a back sheet from the LE on the outer radii only: the wetted solution has -C_p,n > 3
  // from about r/R = 0.83 and > 2 from about 0.72 (issue text), so no strip inboard of r/R = 0.70
  // (sigma 3) / 0.60 (sigma 2) cavitates; it grows as sigma falls; K_T rises a little with a
  // partial cavity (as the partial-cavity lift of linear theory), by less than 5 %.
  const PanelMesh mesh = Mesh4119(40, 20, true);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok());
  CavitatingPropellerSolver cav(prop);
  double volume[2] = {0, 0};
  int k = 0;
  for (double sigma : {3.0, 2.0}) {
    const Case sec = SolveAt(&cav, sigma, CavityLengthMethod::kSecant);
    const Case newt = SolveAt(&cav, sigma, CavityLengthMethod::kNewton);
    for (const Case* r : {&sec, &newt}) {
      ASSERT_TRUE(r->status.ok()) << sigma << ": " << r->status.message;
      EXPECT_LE(r->f.iterations, r == &newt ? 10 : 15) << sigma;
      EXPECT_LT(r->f.residual, 1e-4);
      EXPECT_GT(r->cav.kt, r->wet.kt);
      EXPECT_LT(r->cav.kt, 1.05 * r->wet.kt);
    }
    EXPECT_NEAR(newt.f.volume / sec.f.volume, 1.0, 5e-3);
    double r_min = 1;
    int strips = 0;
    for (const auto& s : sec.f.strips) {
      if (!s.active) continue;
      EXPECT_EQ(s.side, Side::kBack);
      r_min = std::min(r_min, StripRadius(prop, s.ring));
      ++strips;
    }
    std::printf("sigma_n %.1f: %d strips from r/R %.3f, V %.3e m^3, A %.3e m^2, K_T %.4f -> %.4f, 10K_Q %.4f -> %.4f, "
                "secant %d it %.3f s, Newton %d it %.3f s\n", sigma, strips, r_min, sec.f.volume, sec.f.area, sec.wet.kt,
                sec.cav.kt, 10 * sec.wet.kq, 10 * sec.cav.kq, sec.f.iterations, sec.seconds, newt.f.iterations, newt.seconds);
    EXPECT_GE(r_min, sigma == 3.0 ? 0.70 : 0.60);
    EXPECT_GE(strips, 4);
    volume[k++] = sec.f.volume;
  }
  EXPECT_GT(volume[1], 2 * volume[0]);
}

TEST(CavitatingPropeller, Dtmb4119FaceSheetAtHighAdvanceRatio) {
  // L5, face cavitation: at J = 1.1 the face sees the suction peak at the LE; sigma_n = 2.0, face
  // only: the iteration closes, the cavities are on the face only, and they lower the thrust (the
  // face pressure drops to p_v): measured K_T 0.0270 -> 0.0085 at 40 x 20, 8 iterations.
  const PanelMesh mesh = Mesh4119(40, 20, true);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok());
  CavitatingPropellerSolver cav(prop);
  CavityOptions co;
  co.sigma = 2.0;
  co.back = false;
  co.face = true;
  OpenWaterPoint wet, c;
  CavitatingFlow f;
  const Status st = cav.Solve(1.1, SteadyOptions{}, co, &wet, &c, &f);
  ASSERT_TRUE(st.ok()) << st.message;
  int face = 0;
  for (const auto& s : f.strips) {
    if (!s.active) continue;
    EXPECT_EQ(s.side, Side::kFace);
    ++face;
  }
  std::printf("J 1.1, sigma_n 2.0, face: %d strips, V %.3e m^3, K_T %.4f -> %.4f, %d iterations\n", face, f.volume,
              wet.kt, c.kt, f.iterations);
  EXPECT_GE(face, 3);
  EXPECT_GT(f.volume, 0.0);
  EXPECT_LT(c.kt, wet.kt);
  // Face supercavities: at sigma_n 0.7 the face sheets pass the TE (docs/theory.md 4.6; measured 12
  // of 15 cavitating strips close behind the TE, K_T -> -0.0036, 22 iterations).
  co.sigma = 0.7;
  const Status s2 = cav.Solve(1.1, SteadyOptions{}, co, &wet, &c, &f);
  ASSERT_TRUE(s2.ok()) << s2.message;
  int super = 0;
  for (const auto& s : f.strips) {
    if (!s.active) continue;
    EXPECT_EQ(s.side, Side::kFace);
    super += s.supercavitating;
  }
  std::printf("J 1.1, sigma_n 0.7, face: %d supercavitating strips, V %.3e + %.3e m^3, K_T %.4f -> %.4f, %d iterations\n",
              super, f.volume, f.wake_volume, wet.kt, c.kt, f.iterations);
  EXPECT_GE(super, 5);
  EXPECT_GT(f.wake_volume, 0.0);
  EXPECT_LT(c.kt, 0.0085);
}

TEST(CavitatingPropeller, Dtmb4119SupercavitiesBreakTheThrustDown) {
  // L5 / L7, DTMB 4119 at J = 0.7, 40 x 20 with hub: as sigma_n falls from 1.5 to 1.0 the back
  // sheets pass the TE and close on the wake cells (docs/theory.md 4.6). Reference: the trend of the
  // paper's Fig. 4 and of cavitation-tunnel K_T curves, no measured value for this blade: a partial
  // cavity raises K_T a little (sigma_n 1.5: measured 0.2101 -> 0.2208, 18 iterations), a
  // supercavity unloads the blade (sigma_n 1.0: 0.2101 -> 0.1930, 10K_Q 0.3562 -> 0.3444,
  // 15 iterations, 9 strips from r/R 0.64 with a cavity behind the TE). Asserted: both ok; at 1.0 at least 5 strips
  // supercavitating, a positive wall gap on every covered cell, K_T at least 5 % below the wetted
  // K_T and below the sigma_n 1.5 value, at most 20 iterations.
  const PanelMesh mesh = Mesh4119(40, 20, true);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok());
  CavitatingPropellerSolver cav(prop);
  const Case partial = SolveAt(&cav, 1.5, CavityLengthMethod::kNewton);
  const Case super = SolveAt(&cav, 1.0, CavityLengthMethod::kNewton);
  ASSERT_TRUE(partial.status.ok()) << partial.status.message;
  ASSERT_TRUE(super.status.ok()) << super.status.message;
  int n_super = 0;
  double r_min = 1;
  for (const auto& s : super.f.strips)
    if (s.active && s.supercavitating) {
      ++n_super;
      r_min = std::min(r_min, StripRadius(prop, s.ring));
    }
  for (Eigen::Index c = 0; c < super.f.wake_thickness.size(); ++c)
    if (super.f.wake_fraction[c] > 0) EXPECT_GT(super.f.wake_thickness[c], 0.0) << "cell " << c;
  std::printf("sigma_n 1.5: K_T %.4f -> %.4f (%d it); sigma_n 1.0: %d supercavitating strips from r/R %.2f, V %.3e + %.3e m^3 "
              "behind the TE, K_T %.4f -> %.4f, 10K_Q %.4f -> %.4f, %d it, %.2f s\n", partial.wet.kt, partial.cav.kt,
              partial.f.iterations, n_super, r_min, super.f.volume, super.f.wake_volume, super.wet.kt, super.cav.kt,
              10 * super.wet.kq, 10 * super.cav.kq, super.f.iterations, super.seconds);
  EXPECT_GE(n_super, 5);
  EXPECT_GT(super.f.wake_volume, 0.0);
  EXPECT_LT(super.cav.kt, 0.95 * super.wet.kt);
  EXPECT_LT(super.cav.kt, partial.cav.kt);
  EXPECT_LE(super.f.iterations, 20);
}

TEST(CavitatingPropeller, Dtmb4119TipStripsOption) {
  // cavitation.tip_strips: the strips above r/R ~ 0.96, whose grid lines are nearly parallel
  // (|t.v| > 0.95) and whose wetted -C_p,n reaches 8-40 round the cut tip, cavitate too, without
  // the cross-flow terms there (docs/theory.md 4.3). No measured reference: asserted are the
  // mechanics (ok at sigma_n 3 in at most 10 iterations, measured 7; cavities on the tip strips,
  // measured 10 strips from r/R 0.78 to the tip) and that the rest of the blade barely changes (K_T
  // within 1 % of the default run: measured 0.2133 against 0.2140).
  const PanelMesh mesh = Mesh4119(40, 20, true);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok());
  CavitatingPropellerSolver cav(prop);
  CavityOptions co;
  co.sigma = 3.0;
  OpenWaterPoint wet, plain, tip;
  CavitatingFlow f;
  ASSERT_TRUE(cav.Solve(0.7, SteadyOptions{}, co, &wet, &plain, &f).ok());
  double r_plain = 0;
  for (const auto& s : f.strips)
    if (s.active) r_plain = std::max(r_plain, StripRadius(prop, s.ring));
  co.tip_strips = true;
  const Status st = cav.Solve(0.7, SteadyOptions{}, co, &wet, &tip, &f);
  ASSERT_TRUE(st.ok()) << st.message;
  double r_tip = 0;
  int strips = 0;
  for (const auto& s : f.strips)
    if (s.active) {
      r_tip = std::max(r_tip, StripRadius(prop, s.ring));
      ++strips;
    }
  std::printf("tip strips: %d strips up to r/R %.3f (default: up to %.3f), V %.3e m^3, K_T %.4f (default %.4f), %d it\n",
              strips, r_tip, r_plain, f.volume, tip.kt, plain.kt, f.iterations);
  EXPECT_LE(f.iterations, 10);
  EXPECT_LT(r_plain, 0.965);
  EXPECT_GT(r_tip, 0.98);
  EXPECT_NEAR(tip.kt / plain.kt, 1.0, 0.01);
}

TEST(CavitatingPropeller, Dtmb4119ThreeGridsLong) {
  // L5 grid study (30 x 15, 40 x 20, 60 x 30 with hub, J = 0.7): Newton (the default) converges on
  // every grid at both sigma_n in at most 10 iterations (measured 7-9); the per-strip secant stalls
  // on 60 x 30 at sigma_n 2 (|h_end|/s = 1.5e-3 after 30 iterations: printed, not asserted). The
  // cavity is NOT grid-converged on these grids (docs/validation.md
  // L5): measured volume 3.77e-7, 1.90e-7, 7.63e-8 m^3 and area 6.37e-4, 4.33e-4, 2.46e-4 m^2 at
  // sigma_n 3, K_T with the cavity 0.2187, 0.2140, 0.2099: 15 to 30 panels per side do not resolve
  // the LE region the cavity grows from (the chordwise study with the detachment search is L5b).
  const int grids[3][2] = {{30, 15}, {40, 20}, {60, 30}};
  for (const auto& gr : grids) {
    const auto t0 = std::chrono::steady_clock::now();
    const PanelMesh mesh = Mesh4119(gr[0], gr[1], true);
    SteadyPropellerSolver prop(mesh, 0.3048);
    ASSERT_TRUE(prop.status().ok());
    const double t_setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CavitatingPropellerSolver cav(prop);
    for (double sigma : {3.0, 2.0}) {
      for (auto method : {CavityLengthMethod::kSecant, CavityLengthMethod::kNewton}) {
        CavityOptions co;
        co.sigma = sigma;
        co.length_method = method;
        OpenWaterPoint wet, c;
        CavitatingFlow f;
        const auto t1 = std::chrono::steady_clock::now();
        const Status st = cav.Solve(0.7, SteadyOptions{}, co, &wet, &c, &f);
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        if (method == CavityLengthMethod::kNewton) {
          EXPECT_TRUE(st.ok()) << gr[0] << "x" << gr[1] << " sigma " << sigma << ": " << st.message;
          EXPECT_LE(f.iterations, 10) << gr[0] << "x" << gr[1] << " sigma " << sigma;
        }
        std::printf("%dx%d sigma %.1f %s: %s it %d solves %d KT %.4f -> %.4f 10KQ %.4f -> %.4f V %.3e A %.3e solve %.2fs setup %.2fs\n",
                    gr[0], gr[1], sigma, method == CavityLengthMethod::kSecant ? "secant" : "newton",
                    std::string(StatusName(st.code)).c_str(), f.iterations, f.planform_solves, wet.kt, c.kt, 10 * wet.kq,
                    10 * c.kq, f.volume, f.area, sec, t_setup);
      }
    }
  }
}

TEST(CavitatingPropeller, Dtmb4119ChordwiseStudyWithDetachmentSearchLong) {
  // L5b: the cavity of L5 converges once the LE region is resolved chordwise. DTMB 4119, J = 0.7,
  // sigma_n = 3, 20 spanwise panels, 80 / 120 / 160 panels per side (NC = 160, 240, 320), the
  // detachment search on: on these grids the inner cavitating strips need their detachment 2-3
  // panels aft of the LE (with it held at the LE their thickness goes negative). Measured volume
  // 2.128e-8, 1.816e-8, 1.838e-8 m^3 (NC = 100 outside this test: 3.48e-8): the last change is
  // 1.2 % (the 2 %; at sigma_n 2, measured outside the test, 3.44e-7, 3.25e-7, 3.19e-7:
  // 1.8 %). The differences need not fall monotonically in the area: a
  // border strip whose wetted -C_p,min is barely above sigma_n carries a cavity of 2 % of its chord
  // on some grids and none (a warning) on others. Asserted: ok on every grid, the volume differences
  // fall, the last volume change below 2 %, K_T with the cavity within 0.5 % between the two finest.
  std::vector<double> volume, area, kt;
  for (int nc : {160, 240, 320}) {
    const PanelMesh mesh = Mesh4119(nc, 20, true);
    SteadyPropellerSolver prop(mesh, 0.3048);
    ASSERT_TRUE(prop.status().ok());
    CavitatingPropellerSolver cav(prop);
    CavityOptions co;
    co.sigma = 3.0;
    co.detachment = CavityDetachment::kSearch;
    OpenWaterPoint wet, c;
    CavitatingFlow f;
    const Status st = cav.Solve(0.7, SteadyOptions{}, co, &wet, &c, &f);
    ASSERT_TRUE(st.ok()) << nc << ": " << st.message;
    volume.push_back(f.volume);
    area.push_back(f.area);
    kt.push_back(c.kt);
    int strips = 0, moved = 0;
    for (const auto& s : f.strips) {
      strips += s.active;
      moved += s.active && s.detachment_panels > 0;
    }
    std::printf("NC %d: %d strips (%d detached aft of the LE), %d passes, V %.4e m^3, A %.4e m^2, K_T %.4f -> %.4f\n",
                nc, strips, moved, f.detachment_passes, f.volume, f.area, wet.kt, c.kt);
  }
  EXPECT_LT(std::abs(volume[2] - volume[1]), std::abs(volume[1] - volume[0]));
  EXPECT_LT(std::abs(volume[2] / volume[1] - 1), 0.02);
  EXPECT_NEAR(kt[2] / kt[1], 1.0, 5e-3);
}

}  // namespace
}  // namespace hf

// The supercavity cells of the key-blade host (solver/bem/steady_cavity.hpp, steady_cavity_wake.cpp):
// the cells, the Green's-formula identity of CavityWakeMatrices on the wake sheet against the field
// potential evaluated panel by panel, and the body response to a cell source. DTMB 4119 (Z = 3,
// 40 x 20 with hub) and a rectangular wing (Z = 1, planar wake).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/kernels.hpp"
#include "solver/bem/shaft_speed.hpp"
#include "solver/bem/steady_cavity.hpp"
#include "tests/support/dtmb4119_panels.hpp"
#include "tests/support/dtmb4119_mesh.hpp"
#include "tests/support/wing_meshes.hpp"

namespace hf {
namespace {

PanelMesh Mesh4119(int nc, int mr, bool hub) { return test::Dtmb4119Mesh(nc, mr, hub); }

/// Rectangular wing of chord 1, span 4, NACA 00xx thickness 6 % (closed TE), n panels per side.
PanelMesh RectangularWing(int n, int mr, double wake_spans = 20.0) {
  test::WingSpec spec;
  spec.span = 4.0;
  spec.chord = [](double) { return 1.0; };
  spec.half_thickness = [](double x) {
    const double x2 = x * x;
    return 0.5 * 5 * 0.06 * (0.2969 * std::sqrt(x) - 0.126 * x - 0.3516 * x2 + 0.2843 * x2 * x - 0.1036 * x2 * x2);
  };
  spec.per_side = n;
  spec.spanwise = mr;
  spec.wake_spans = wake_spans;
  return test::BuildWing(spec);
}

/// Kernel data of every mesh panel.
std::vector<PanelGeometry> Geometry(const PanelMesh& mesh) {
  std::vector<PanelGeometry> g(mesh.panels.size());
  for (int p = 0; p < static_cast<int>(g.size()); ++p) EXPECT_TRUE(MakeMeshPanelGeometry(mesh, p, &g[p]).ok());
  return g;
}

/// Exact dipole of panel p at P, the panel split 2 x 2 on its bilinear surface, so that a point
/// h off its corner mean lies on the side it is meant to, whatever the twist (kernels.hpp: the
/// two-triangle surface of a twisted panel passes beside the corner mean). Needed: the helical
/// wake panels of DTMB 4119 40 x 20 have twist / diagonal up to 2.7e-2 (principal values up to
/// 0.046); with the unsplit panel the points at h = 1e-4 chord fell on the wrong side of its
/// triangles (measured identity error 0.9 max |Delta phi|).
double SplitDipole(const PanelMesh& mesh, int p, const Vec3& x) {
  const auto& nd = mesh.panels[p].nodes;
  const Vec3 &x1 = mesh.nodes[nd[0]], &x2 = mesh.nodes[nd[1]], &x3 = mesh.nodes[nd[2]], &x4 = mesh.nodes[nd[3]];
  auto at = [&](double u, double v) {
    return Vec3((1 - u) * (1 - v) * x1 + u * (1 - v) * x2 + u * v * x3 + (1 - u) * v * x4);
  };
  double d = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double u0 = 0.5 * i, u1 = u0 + 0.5, v0 = 0.5 * j, v1 = v0 + 0.5;
      d += PanelDipole(MakePanelGeometry({at(u0, v0), at(u1, v0), at(u1, v1), at(u0, v1)}), x);
    }
  return d;
}

/// The field potential (docs/theory.md 2.1; steady_cavity_wake.cpp) at P, panel by panel with
/// PanelInfluence (kAuto, the host's kernel) over every body panel of every blade and every wake
/// panel, no cell sources: 4 pi phi(P) = sum D(P) phi_fold - S(P) sigma_fold + sum D(P) Delta phi_strip.
/// Panel `own` (the cell's) by SplitDipole.
double FieldPotential(const SteadyLiftingSolver& solver, const std::vector<PanelGeometry>& g, const SteadyFlow& f,
                      const Vec3& x, int own) {
  const PanelMesh& mesh = solver.mesh();
  const KeyBladeLayout& lay = solver.layout();
  double sum = 0;
  for (int p = 0; p < static_cast<int>(mesh.panels.size()); ++p) {
    if (mesh.panels[p].kind == PanelKind::kWake) {
      const double d = p == own ? SplitDipole(mesh, p, x) : PanelInfluence(g[p], x, false).dipole;
      sum += d * f.delta_phi[lay.wake_strip[p]];
    } else if (const int u = lay.fold[p]; u >= 0) {
      const PanelInfluenceResult r = PanelInfluence(g[p], x, false);
      sum += r.dipole * f.phi[u] - r.source * f.sigma[u];
    }
  }
  return sum / (4 * kPi);
}

/// The cells of strip m, age a, by their index in the strip (cells[m][a]).
struct CellPick {
  int strip, age;
};

/// The wake identity on `host` for the wetted flow f at the listed cells: phi at x_c +- h b_c
/// (h = eps x the strip's back arclength, eps = 1e-4 and 1e-5; b_c = the unit normal on the back
/// side, found from the back TE panel of the strip), against phi+ (back) and phi+ - Delta phi_m
/// (face) from the contract of CavityWakeMatrices. Returns the largest error / max |Delta phi| for
/// each eps.
void CheckWakeIdentity(const SteadyLiftingSolver& solver, const SteadyCavityHost& host, const SteadyFlow& f,
                       const std::vector<CellPick>& picks, double* err_large, double* err_small) {
  const PanelMesh& mesh = solver.mesh();
  const KeyBladeLayout& lay = solver.layout();
  const CavityWake* cw = host.cavity_wake();
  const CavityWakeMatrices* wm = host.wake_matrices();
  ASSERT_NE(cw, nullptr);
  ASSERT_NE(wm, nullptr) << host.wake_status().message;
  const std::vector<PanelGeometry> g = Geometry(mesh);
  const double jump = f.delta_phi.cwiseAbs().maxCoeff();
  *err_large = *err_small = 0;
  for (const CellPick& pick : picks) {
    const int m = pick.strip;
    ASSERT_LT(pick.age, static_cast<int>(cw->cells[m].size()));
    const int c = cw->cells[m][pick.age];
    // The cell's mesh panel: the key blade's wake panel of strip m, age `age` (at its centroid).
    int panel = -1;
    for (int p = 0; p < static_cast<int>(mesh.panels.size()); ++p) {
      const Panel& q = mesh.panels[p];
      if (q.kind == PanelKind::kWake && q.blade == 0 && q.strip == m && q.chord_index == pick.age) panel = p;
    }
    ASSERT_GE(panel, 0);
    ASSERT_LT((mesh.panels[panel].centroid - cw->point[c]).norm(), 1e-14);
    // Which side is the back: the wake normals of a strip are continuous from age 0 (checked), and
    // the age-0 one is compared with the back and face TE panels' normals.
    double age0_back = 0;
    for (int p = 0; p < static_cast<int>(mesh.panels.size()); ++p) {
      const Panel& q = mesh.panels[p];
      if (q.kind != PanelKind::kWake || q.blade != 0 || q.strip != m) continue;
      if (q.chord_index == 0) {
        const Vec3& nb = mesh.panels[lay.unknown_panel[lay.te_back[m]]].normal;
        const Vec3& nf = mesh.panels[lay.unknown_panel[lay.te_face[m]]].normal;
        age0_back = q.normal.dot(nb);
        // Reference: a sharp TE between a back panel (normal up) and a face panel (normal down);
        // the wake sheet leaves between them, so its normal has opposite signs against the two.
        EXPECT_LT(q.normal.dot(nb) * q.normal.dot(nf), 0.0) << "strip " << m;
      }
      if (q.chord_index > 0 && q.chord_index <= pick.age) {
        int prev = -1;
        for (int r = 0; r < static_cast<int>(mesh.panels.size()); ++r) {
          const Panel& o = mesh.panels[r];
          if (o.kind == PanelKind::kWake && o.blade == 0 && o.strip == m && o.chord_index == q.chord_index - 1)
            prev = r;
        }
        // Continuity of the sheet's orientation: neighbouring normals within 90 deg.
        EXPECT_GT(q.normal.dot(mesh.panels[prev].normal), 0.0);
      }
    }
    // THE FINDING: the mesh's wake normal points to the back side (the side of the back TE panel).
    EXPECT_GT(age0_back, 0.0) << "strip " << m;
    const Vec3 nrm = mesh.panels[panel].normal;
    const Vec3 back = age0_back > 0 ? nrm : Vec3(-nrm);
    const double fld = wm->field;
    const double phi_plus =
        (wm->dipole.row(c).dot(f.phi) - wm->source.row(c).dot(f.sigma) + wm->wake.row(c).dot(f.delta_phi) +
         0.5 * fld * f.delta_phi[m]) / fld;
    const double phi_minus = phi_plus - f.delta_phi[m];
    const CavityRing& ring = host.cavity_surface().rings[m];
    const double chord = ring.edge[lay.ring] - ring.edge[lay.ring / 2];  // back arclength LE -> TE
    double errs[2] = {0, 0};
    int k = 0;
    for (double eps : {1e-4, 1e-5}) {
      const double h = eps * chord;
      const double pb = FieldPotential(solver, g, f, cw->point[c] + h * back, panel);
      const double pf = FieldPotential(solver, g, f, cw->point[c] - h * back, panel);
      errs[k] = std::max(std::abs(pb - phi_plus), std::abs(pf - phi_minus)) / jump;
      std::printf("  strip %2d age %2d eps %.0e: phi+ %+.6e back %+.6e | phi- %+.6e face %+.6e | dphi_m %+.4e"
                  " -> %.2e\n", m, pick.age, eps, phi_plus, pb, phi_minus, pf, f.delta_phi[m], errs[k]);
      ++k;
    }
    *err_large = std::max(*err_large, errs[0]);
    *err_small = std::max(*err_small, errs[1]);
    if (pick.age == 0) {
      // Continuity with the body (discretisation, loose): the age-0 cell's back value lies nearer
      // the back TE panel's potential than the face one's (and the face value nearer the face).
      const double pb = f.phi[lay.te_back[m]], pf = f.phi[lay.te_face[m]];
      EXPECT_LT(std::abs(phi_plus - pb), std::abs(phi_plus - pf)) << "strip " << m;
      EXPECT_LT(std::abs(phi_minus - pf), std::abs(phi_minus - pb)) << "strip " << m;
    }
  }
}

/// Cell checks on `host` (cells of every strip).
void CheckCells(const SteadyLiftingSolver& solver, const SteadyCavityHost& host) {
  const PanelMesh& mesh = solver.mesh();
  const CavityWake* cw = host.cavity_wake();
  ASSERT_NE(cw, nullptr);
  const CavitySurface& s = host.cavity_surface();
  const int kk = solver.layout().ring, nw = mesh.wake_panels_per_strip;
  ASSERT_EQ(cw->cells.size(), s.rings.size());
  int next = 0;
  double min_back = 1, max_face = -1;
  for (int m = 0; m < static_cast<int>(cw->cells.size()); ++m) {
    const auto& cells = cw->cells[m];
    const auto& edge = cw->edge[m];
    const int nm = static_cast<int>(cells.size());
    const double target = host.wake_extent() * (s.rings[m].edge[kk] - s.rings[m].edge[kk / 2]);
    // Count: at least min(4, NW), at most NW; the last cell is the first to reach the extent.
    EXPECT_GE(nm, std::min(4, nw));
    EXPECT_LE(nm, nw);
    ASSERT_EQ(static_cast<int>(edge.size()), nm + 1);
    ASSERT_EQ(static_cast<int>(cw->centre[m].size()), nm);
    if (nm < nw) {
      EXPECT_GE(edge[nm], target) << "strip " << m;
    }
    if (nm > std::min(4, nw)) {
      EXPECT_LT(edge[nm - 1], target) << "strip " << m;
    }
    EXPECT_EQ(edge[0], 0.0);
    // THE SIGN FINDING: the wake normal points to the back. Reference: at the sharp TE the back TE
    // panel's normal points to the back, the face TE panel's to the face, and the sheet leaves
    // between them: the age-0 cell's normal has a positive product with the first, negative with
    // the second (measured: >= 0.79 and <= -0.96 for the propeller, +-0.999 for the wing).
    {
      const KeyBladeLayout& lay = solver.layout();
      const Vec3& nw0 = mesh.panels[lay.unknown_panel[lay.te_back[m]]].normal;
      const Vec3& nf0 = mesh.panels[lay.unknown_panel[lay.te_face[m]]].normal;
      Vec3 nc = Vec3::Zero();
      for (const Panel& q : mesh.panels)
        if (q.kind == PanelKind::kWake && q.blade == 0 && q.strip == m && q.chord_index == 0) nc = q.normal;
      EXPECT_GT(nc.dot(nw0), 0.5) << "strip " << m;
      EXPECT_LT(nc.dot(nf0), -0.5) << "strip " << m;
      min_back = std::min(min_back, nc.dot(nw0));
      max_face = std::max(max_face, nc.dot(nf0));
    }
    const Vec3 te = 0.5 * (mesh.nodes[mesh.BladeNode(0, m)] + mesh.nodes[mesh.BladeNode(0, m + 1)]);
    for (int a = 0; a < nm; ++a) {
      const int c = cells[a];
      EXPECT_EQ(c, next++);  // strip-major, then age
      // Arclengths: strictly increasing edge < centre < next edge.
      EXPECT_LT(edge[a], cw->centre[m][a]);
      EXPECT_LT(cw->centre[m][a], edge[a + 1]);
      // Downstream: the tangent points away from the TE (positive against TE -> cell point and
      // against the previous cell -> this cell), unit length to round-off.
      EXPECT_NEAR(cw->tangent[c].norm(), 1.0, 1e-12);
      EXPECT_GT(cw->tangent[c].dot(cw->point[c] - te), 0.0);
      if (a > 0) {
        EXPECT_GT(cw->tangent[c].dot(cw->point[c] - cw->point[c - 1]), 0.0);
      }
      EXPECT_NEAR(cw->span_tangent[c].norm(), 1.0, 1e-12);
      if (m + 1 < static_cast<int>(cw->cells.size()) && a < static_cast<int>(cw->cells[m + 1].size())) {
        EXPECT_GT(cw->span_tangent[c].dot(cw->point[cw->cells[m + 1][a]] - cw->point[c]), 0.0);
      }
      // Arclength between the control points (through the edge mid-point) vs the chord between
      // them: >=, and within 1/cos(7.5 deg) - 1 = 0.9 % for helix panel angles <= 15 deg (2 % bound).
      if (a > 0) {
        const double ds = cw->centre[m][a] - cw->centre[m][a - 1], chord = (cw->point[c] - cw->point[c - 1]).norm();
        EXPECT_GE(ds, chord * (1 - 1e-12));
        EXPECT_LT(ds, 1.02 * chord);
      }
      EXPECT_GT(cw->area[c], 0.0);
    }
  }
  EXPECT_EQ(next, cw->size());
  std::printf("age-0 wake normal . TE normal: back >= %.4f, face <= %.4f\n", min_back, max_face);
}

TEST(CavityWake, Dtmb4119CellsIdentityAndResponse) {
  const PanelMesh mesh = Mesh4119(40, 20, true);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok()) << prop.status().message;
  const SteadyLiftingSolver& solver = prop.lifting();
  SteadyCavityHost host(solver);
  CheckCells(solver, host);
  const CavityWake& cw = *host.cavity_wake();
  const auto t0 = std::chrono::steady_clock::now();
  const CavityWakeMatrices* wm = host.wake_matrices();
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_NE(wm, nullptr) << host.wake_status().message;
  const int n = solver.size(), nc = cw.size();
  std::printf("DTMB 4119 40 x 20 + hub: N %d, %d cells (%d..%d per strip), wake matrices %.2f s, %.1f MB\n", n, nc,
              static_cast<int>(cw.cells.front().size()), static_cast<int>(cw.cells.back().size()), sec,
              8e-6 * (3.0 * n * nc + nc * (solver.layout().strips() + nc)));
  EXPECT_EQ(host.wake_matrices(), wm);  // built once
  EXPECT_EQ(wm->field, 4 * kPi);
  OpenWaterPoint pt;
  ASSERT_TRUE(prop.Solve(0.7, SteadyOptions{}, &pt).ok());
  // Wake identity: inner, mid and outer strips; cells at the TE, mid and far.
  std::vector<CellPick> picks;
  for (int m : {2, 10, 17}) {
    const int last = static_cast<int>(cw.cells[m].size()) - 1;
    for (int a : {0, last / 2, last}) picks.push_back({m, a});
  }
  double e1 = 0, e2 = 0;
  CheckWakeIdentity(solver, host, pt.flow, picks, &e1, &e2);
  std::printf("wake identity: max error / max|dphi| %.2e (eps 1e-4), %.2e (eps 1e-5)\n", e1, e2);
  // Tolerance: the off-sheet points differ from the one-sided limits by h dphi/dn + O(h^2), h = eps
  // x chord (measured 1.6e-4 and 1.6e-5 of max |Delta phi| = 0.108 m^2/s at eps = 1e-4 and 1e-5:
  // linear in h, dphi/dn ~ 1.7 m/s, the normal velocity the blades induce on the sheet), so the
  // limits agree to the extrapolated ~1e-7; bounds 1e-3 and 1e-4 (6 x the measured) and the
  // tenfold drop within a factor 2. A wrong sign of the F/2 term (or phi+ taken on the face) would
  // be an error of Delta phi_m / max |Delta phi| = 0.3 .. 1.
  EXPECT_LT(e1, 1e-3);
  EXPECT_LT(e2, 1e-4);
  EXPECT_LT(e2, 0.2 * e1);

  // Response: A R = S^w at the body points, S^w recomputed here panel by panel (every blade's copy
  // of each cell); the LU solve's backward error is ~1e-13 relative.
  const PanelMesh& pm = solver.mesh();
  const std::vector<PanelGeometry> g = Geometry(pm);
  const int nw = pm.wake_panels_per_strip;
  std::vector<int> cell_of(pm.panels.size(), -1);
  for (int p = 0; p < static_cast<int>(pm.panels.size()); ++p) {
    const Panel& q = pm.panels[p];
    if (q.kind != PanelKind::kWake) continue;
    if (q.chord_index < static_cast<int>(cw.cells[q.strip].size())) cell_of[p] = cw.cells[q.strip][q.chord_index];
  }
  (void)nw;
  Eigen::MatrixXd swb = Eigen::MatrixXd::Zero(n, nc);
  const auto& pts = solver.matrices().points;
  for (int p = 0; p < static_cast<int>(pm.panels.size()); ++p)
    if (cell_of[p] >= 0)
      for (int i = 0; i < n; ++i) swb(i, cell_of[p]) += PanelInfluence(g[p], pts[i], false).source;
  Eigen::MatrixXd a = -solver.matrices().dipole;
  a.diagonal().array() += 2 * kPi;
  Eigen::MatrixXd res;
  {
    ScopedEigenSingleThread one;
    res = a * wm->response - swb;
  }
  const double rel = res.norm() / swb.norm();
  std::printf("response: ||A R - S^w|| / ||S^w|| = %.2e\n", rel);
  EXPECT_LT(rel, 1e-10);
  // The cell sources' own matrix against the same sums at the cell points (diagonal: the closed-form
  // z = 0 self source, else PanelInfluence; same kernels, so to round-off).
  for (int c : {0, nc / 2, nc - 1})
    for (int d : {0, c, nc - 1}) {
      double ref = 0;
      for (int p = 0; p < static_cast<int>(pm.panels.size()); ++p)
        if (cell_of[p] == d)
          ref += (pm.panels[p].blade == 0 && d == c) ? PanelSelfInfluence(g[p], false).source
                                                      : PanelInfluence(g[p], cw.point[c], false).source;
      EXPECT_NEAR(wm->wake_source(c, d), ref, 1e-12 * std::abs(ref));
    }
  // Far field of a unit source on a cell (sigma = 0, Delta phi = 0, body phi = -R e_c): the body
  // is closed with no flux through it, so at R_f = 100 D the potential is that of the total cell
  // source Q = sum of its copies' areas, phi -> -Q / (4 pi R_f), the body's and wake's induced
  // dipole adding O(D / R_f) = 1e-2 relative at most (measured 3e-5; bound 1e-3).
  for (int c : {cw.cells[10][0], cw.cells[17].back()}) {
    const Vec3 pf(0.3 * 100 * 0.3048, 0.8 * 100 * 0.3048, 0.52 * 100 * 0.3048);
    double q = 0, sum = 0;
    Vec3 centre = Vec3::Zero();
    int copies = 0;
    for (int p = 0; p < static_cast<int>(pm.panels.size()); ++p) {
      const Panel& pp = pm.panels[p];
      if (cell_of[p] == c) {
        q += pp.area;
        centre += pp.centroid;
        ++copies;
        sum -= PanelInfluence(g[p], pf, false).source;
      } else if (pp.kind != PanelKind::kWake && solver.layout().fold[p] >= 0) {
        sum += PanelInfluence(g[p], pf, false).dipole * -wm->response(solver.layout().fold[p], c);
      }
    }
    centre /= copies;
    EXPECT_EQ(copies, prop.lifting().mesh().blades);
    const double phi = sum / (4 * kPi), ref = -q / (4 * kPi * (pf - centre).norm());
    std::printf("cell %d far field: phi %.6e, -Q/(4 pi R) %.6e\n", c, phi, ref);
    EXPECT_NEAR(phi / ref, 1.0, 1e-3);
  }
}

TEST(CavityWake, WingCellsAndIdentity) {
  // Z = 1, planar wake z = 0 behind a rectangular wing at 4 deg: the same checks; every panel flat,
  // so the own panel's principal value is 0.
  const PanelMesh mesh = RectangularWing(20, 12);
  SteadyLiftingSolver solver(mesh);
  ASSERT_TRUE(solver.status().ok()) << solver.status().message;
  SteadyCavityHost host(solver);
  CheckCells(solver, host);
  const double alpha = 4 * kDegToRad;
  const std::vector<Vec3> v_in(solver.size(), Vec3(std::cos(alpha), 0, std::sin(alpha)));
  SteadyFlow f;
  ASSERT_TRUE(solver.Solve(v_in, 1.0, SteadyOptions{}, &f).ok());
  const CavityWake& cw = *host.cavity_wake();
  std::vector<CellPick> picks;
  for (int m : {0, 5, 11}) {
    const int last = static_cast<int>(cw.cells[m].size()) - 1;
    for (int a : {0, last / 2, last}) picks.push_back({m, a});
  }
  double e1 = 0, e2 = 0;
  CheckWakeIdentity(solver, host, f, picks, &e1, &e2);
  std::printf("wing wake identity: max error / max|dphi| %.2e (eps 1e-4), %.2e (eps 1e-5)\n", e1, e2);
  // Tolerances and reasons as for the propeller (planar wake, dphi/dn = the downwash: measured
  // 4.2e-5 and 4.2e-6 of max |Delta phi| = 0.155 m^2/s, linear in h).
  EXPECT_LT(e1, 1e-3);
  EXPECT_LT(e2, 1e-4);
  EXPECT_LT(e2, 0.2 * e1);
  // Own panel flat: principal value 0, so W_cm(c) is the other panels' sum alone; the planar wake's
  // other panels lie in the cell's plane (solid angle 0) except through the wing's thickness,
  // none in the plane z = 0 off the wake; check the matrix rows are finite and the tangent is +x.
  const CavityWakeMatrices* wm = host.wake_matrices();
  ASSERT_NE(wm, nullptr);
  EXPECT_TRUE(wm->wake.allFinite());
  for (int c = 0; c < cw.size(); ++c) EXPECT_NEAR(cw.tangent[c].x(), 1.0, 1e-12);
}

TEST(CavityWake, ExtentShortWakeAndNoCells) {
  const PanelMesh mesh = RectangularWing(12, 6);
  SteadyLiftingSolver solver(mesh);
  ASSERT_TRUE(solver.status().ok());
  SteadyCavityHost host(solver);
  ASSERT_NE(host.cavity_wake(), nullptr);
  // The default extent is 2; a smaller one gives no more cells per strip, and the setter rejects
  // a non-positive or non-finite extent (kept unchanged).
  std::vector<std::size_t> count2;
  for (const auto& c : host.cavity_wake()->cells) count2.push_back(c.size());
  EXPECT_EQ(host.wake_extent(), 2.0);
  EXPECT_EQ(host.set_wake_extent(0.0).code, StatusCode::kInvalidInput);
  EXPECT_EQ(host.set_wake_extent(std::nan("")).code, StatusCode::kInvalidInput);
  EXPECT_EQ(host.wake_extent(), 2.0);
  const CavityWakeMatrices* before = host.wake_matrices();
  ASSERT_NE(before, nullptr);
  ASSERT_TRUE(host.set_wake_extent(0.5).ok());
  CheckCells(solver, host);
  for (std::size_t m = 0; m < count2.size(); ++m) EXPECT_LT(host.cavity_wake()->cells[m].size(), count2[m]);
  const CavityWakeMatrices* after = host.wake_matrices();
  ASSERT_NE(after, nullptr);
  EXPECT_EQ(after->dipole.rows(), host.cavity_wake()->size());  // rebuilt for the new cells
  // A wake of 2 panels per strip: both are cells (at most the mesh's), fewer than 4.
  const double te = 0.5 * (1 + std::cos(kPi / 12));  // 1 - x/c of the TE station before the TE
  const PanelMesh short_mesh = RectangularWing(12, 6, 1.5 * (1 - te) / 4.0);
  ASSERT_EQ(short_mesh.wake_panels_per_strip, 2);
  SteadyLiftingSolver short_solver(short_mesh);
  ASSERT_TRUE(short_solver.status().ok());
  SteadyCavityHost short_host(short_solver);
  ASSERT_NE(short_host.cavity_wake(), nullptr);
  for (const auto& c : short_host.cavity_wake()->cells) EXPECT_EQ(c.size(), 2u);
  ASSERT_NE(short_host.wake_matrices(), nullptr);
  // No wake: the solver fails (no layout), the host has no rings and no cells.
  const PanelMesh dry = RectangularWing(12, 6, 0.0);
  ASSERT_EQ(dry.wake_panels_per_strip, 0);
  SteadyLiftingSolver dry_solver(dry);
  EXPECT_FALSE(dry_solver.status().ok());
  SteadyCavityHost dry_host(dry_solver);
  EXPECT_EQ(dry_host.cavity_wake(), nullptr);
  EXPECT_EQ(dry_host.wake_matrices(), nullptr);
  EXPECT_TRUE(dry_host.WakeInflow().empty());
  // Too few ring panels for the cavity unit (K = 6 < 8): no rings, so no cells either.
  const PanelMesh coarse = RectangularWing(3, 6);
  SteadyLiftingSolver coarse_solver(coarse);
  ASSERT_TRUE(coarse_solver.status().ok());
  SteadyCavityHost coarse_host(coarse_solver);
  EXPECT_TRUE(coarse_host.cavity_surface().rings.empty());
  EXPECT_EQ(coarse_host.cavity_wake(), nullptr);
  // A wake inflow of the wrong size is rejected by SolveSteadyCavity.
  CavitySolver cavity(host);
  const std::vector<Vec3> v_in(solver.size(), Vec3(1, 0, 0)), wrong(3, Vec3(1, 0, 0));
  CavitatingSteadyFlow out;
  EXPECT_EQ(SolveSteadyCavity(solver, &host, &cavity, v_in, 1.0, SteadyOptions{}, CavityOptions{}, &out, &wrong).code,
            StatusCode::kInvalidInput);
}

TEST(CavityWake, PropellerPassesTheWakeInflow) {
  // CavitatingPropellerSolver hands the host V_A e_x - Omega x x at the cell points (the
  // propeller's own formula, SteadyPropellerSolver::InflowAt), downstream along the cells' tangent.
  const PanelMesh mesh = Mesh4119(20, 8, false);
  SteadyPropellerSolver prop(mesh, 0.3048);
  ASSERT_TRUE(prop.status().ok());
  CavitatingPropellerSolver cav(prop);
  const CavityWake* cw = cav.host().cavity_wake();
  ASSERT_NE(cw, nullptr);
  CavityOptions co;
  co.sigma = 50.0;  // no cavity
  OpenWaterPoint wet, c;
  CavitatingFlow f;
  ASSERT_TRUE(cav.Solve(0.7, SteadyOptions{}, co, &wet, &c, &f).ok());
  const std::vector<Vec3> w = cav.host().WakeInflow();
  const std::vector<Vec3> ref = prop.InflowAt(0.7, cw->point);
  ASSERT_EQ(static_cast<int>(w.size()), cw->size());
  for (int i = 0; i < cw->size(); ++i) {
    EXPECT_EQ((w[i] - ref[i]).norm(), 0.0);  // the same formula, bit for bit
    // The relative inflow passes the TE downstream: along the wake's tangent (the helix of the
    // geometric-pitch wake is near the inflow's helix; positive, well away from 0).
    EXPECT_GT(w[i].normalized().dot(cw->tangent[i]), 0.9);
  }
  // Inflow on the blade unchanged by the refactoring: Inflow = InflowAt at the collocation points.
  double v_ref = 0;
  const std::vector<Vec3> vb = prop.Inflow(0.7, &v_ref), vb2 = prop.InflowAt(0.7, prop.lifting().matrices().points);
  EXPECT_EQ(v_ref, kSolverRps * 0.3048);
  for (std::size_t i = 0; i < vb.size(); ++i) EXPECT_EQ((vb[i] - vb2[i]).norm(), 0.0);
}

}  // namespace
}  // namespace hf

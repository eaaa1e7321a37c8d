// Symmetry plane (rigid wall, method of images) for the closed-body Morino solver
// (solver/bem/influence.hpp SymmetryPlane, solver/bem/closed_body.hpp) and the hemisphere mesh
// (tests/support/body_meshes.hpp MakeHemisphereMesh).
//
// Reference case: a hemisphere of radius a sitting on the wall y = 0 (open at the wall). With
// its image it is the full sphere, so for motions parallel to the wall it must reproduce the
// sphere: unit translation along x (the body moves, fluid at rest at infinity), dphi/dn = n_x,
// exact phi = -(a/2) cos(theta) on the surface, phi = -(a^3/2) x / r^3 in the fluid, and the
// real half carries half the sphere's added mass, m_xx = 0.5 rho V_hemisphere = (1/3) pi rho a^3
// (sign convention as in tests/verification/bem/added_mass_test.cpp: m_11 = +0.5 rho V).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "parametrization/core/error.hpp"
#include "tests/support/body_meshes.hpp"
#include "solver/bem/closed_body.hpp"
#include "solver/bem/influence.hpp"

namespace hf {
namespace {

constexpr double kRadius = 1.0;

Eigen::MatrixXd UnitTranslation(const ClosedBodySolver& s, int axis) {
  Eigen::MatrixXd sigma(s.size(), 1);
  for (int i = 0; i < s.size(); ++i) sigma(i, 0) = s.panels()[i].normal[axis];
  return sigma;
}

// --- mesh ---------------------------------------------------------------------------------

// MakeHemisphereMesh: 3 n^2 panels, 3 n^2 + 2 n + 1 nodes (Euler for a disc), all on the sphere,
// nothing below y = 0, outward normals, and the 4 n boundary edges exactly in the plane.
TEST(HemisphereMesh, OpenAtThePlaneNothingBelowIt) {
  const double a = 2.0;
  for (auto map : {CubeSphereMapping::kEquiangular, CubeSphereMapping::kEquidistant})
    for (int n : {2, 6}) {
      const PanelMesh m = MakeHemisphereMesh(a, n, map);
      ASSERT_EQ(m.panels.size(), static_cast<size_t>(3 * n * n));
      EXPECT_EQ(m.nodes.size(), static_cast<size_t>(3 * n * n + 2 * n + 1));  // V - E + F = 1
      for (const auto& x : m.nodes) {
        EXPECT_NEAR(x.norm(), a, 1e-14);  // nodes on the sphere, round-off
        EXPECT_GE(x.y(), 0.0);            // no node below the plane
      }
      Vec3 vector_area = Vec3::Zero();
      for (const auto& p : m.panels) {
        EXPECT_GT(p.centroid.y(), 0.0);               // no panel below (or on) the plane
        EXPECT_GT(p.normal.dot(p.centroid), 0.0);     // normal into the fluid = outward
        vector_area += p.area * p.normal;
      }
      // Boundary = edges used by one panel only: 4 n of them, all with both nodes in y = 0.
      std::map<std::pair<int, int>, int> edges;
      for (const auto& p : m.panels)
        for (int k = 0; k < 4; ++k) {
          const int u = p.nodes[k], v = p.nodes[(k + 1) % 4];
          ++edges[{std::min(u, v), std::max(u, v)}];
        }
      int boundary = 0;
      double worst_y = 0.0;
      for (const auto& [e, count] : edges) {
        EXPECT_LE(count, 2);  // a manifold surface
        if (count != 1) continue;
        ++boundary;
        worst_y = std::max({worst_y, std::abs(m.nodes[e.first].y()), std::abs(m.nodes[e.second].y())});
      }
      EXPECT_EQ(boundary, 4 * n);
      EXPECT_LE(worst_y, 1e-15 * a);  // boundary in y = 0 to round-off (exactly 0 by construction)
      // Closing the hemisphere with the flat equatorial 4n-gon gives a closed polyhedral surface,
      // so sum n S = +A_polygon e_y (the disc's outward normal is -e_y). Equiangular: the boundary
      // nodes are equally spaced in angle, A_polygon = 2 n a^2 sin(pi / (2 n)); round-off.
      EXPECT_NEAR(vector_area.x(), 0.0, 1e-13);
      EXPECT_NEAR(vector_area.z(), 0.0, 1e-13);
      if (map == CubeSphereMapping::kEquiangular) {
        EXPECT_NEAR(vector_area.y(), 2.0 * n * a * a * std::sin(kPi / (2.0 * n)), 1e-13);
      }
    }
  // Same panels as the upper half of the full cube-sphere (corner coordinates bitwise).
  const PanelMesh half = MakeHemisphereMesh(1.0, 4), full = MakeCubeSphereMesh(1.0, 4);
  size_t k = 0;
  for (const auto& p : full.panels) {
    if (!(p.centroid.y() > 0.0)) continue;
    ASSERT_LT(k, half.panels.size());
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(half.nodes[half.panels[k].nodes[c]], full.nodes[p.nodes[c]]);
    ++k;
  }
  EXPECT_EQ(k, half.panels.size());
  EXPECT_THROW(MakeHemisphereMesh(1.0, 3), InputError);  // n must be even
  EXPECT_THROW(MakeHemisphereMesh(1.0, 0), InputError);
  EXPECT_THROW(MakeHemisphereMesh(-1.0, 4), InputError);
}

TEST(SymmetryPlane, ReflectionAndNormalisation) {
  const SymmetryPlane p{Vec3(1.0, 2.0, -1.0), Vec3(0.0, 3.0, 4.0)};  // |normal| = 5
  const Vec3 x(0.3, -0.7, 2.0);
  // Reflection is an involution and flips the signed distance; exact up to round-off (1e-15).
  EXPECT_LT((p.Reflect(p.Reflect(x)) - x).norm(), 1e-15);
  EXPECT_NEAR(p.SignedDistance(p.Reflect(x)), -p.SignedDistance(x), 1e-15);
  EXPECT_NEAR(p.SignedDistance(x), (x - p.point).dot(Vec3(0.0, 0.6, 0.8)), 1e-15);
  EXPECT_LT((p.Reflect(x) - x).cross(Vec3(0.0, 0.6, 0.8)).norm(), 1e-15);  // along the normal
  EXPECT_LT((p.ReflectDirection(Vec3(0.0, 0.6, 0.8)) + Vec3(0.0, 0.6, 0.8)).norm(), 1e-15);
  EXPECT_EQ(p.ReflectDirection(Vec3(1.0, 0.0, 0.0)), Vec3(1.0, 0.0, 0.0));  // in-plane: unchanged
  const SymmetryPlane degenerate{Vec3::Zero(), Vec3::Zero()};
  EXPECT_THROW(degenerate.Reflect(x), Error);
}

// --- added mass: hemisphere on the wall = half the sphere ----------------------------------

struct HemiRun {
  int panels;
  double h;       // sqrt(2 pi a^2 / N): mean panel size on the hemisphere
  double kx, kz;  // m_xx / (rho V_h), m_zz / (rho V_h); exact 0.5
  Eigen::Matrix<double, 6, 6> m;
};

HemiRun Hemisphere(int n) {
  ClosedBodySolver s(MakeHemisphereMesh(kRadius, n), KernelMethod::kAuto, SymmetryPlane{});
  EXPECT_TRUE(s.status().ok()) << s.status().message;
  HemiRun r{s.size(), std::sqrt(kTwoPi * kRadius * kRadius / s.size()), 0, 0, {}};
  EXPECT_TRUE(AddedMassMatrix(s, 1.0, Vec3::Zero(), &r.m).ok());
  const double vh = 2.0 / 3.0 * kPi * std::pow(kRadius, 3);
  r.kx = r.m(0, 0) / vh;
  r.kz = r.m(2, 2) / vh;
  return r;
}

// Exact: body + image = a sphere translating along x (or z), parallel to the wall, so the real
// half has m = 0.5 rho V_h (Lamb's sphere, split evenly by symmetry). Gates: within 1 % at ~1000
// panels (as docs/validation.md H4 for the sphere), error decreasing monotonically over 300 / 972 / 2352
// panels, observed order >= 1.5 (the full sphere converges at ~2, docs/theory.md 1.6-7).
TEST(ImagePlane, HemisphereOnTheWallHasHalfTheSphereAddedMass) {
  std::vector<HemiRun> runs;
  for (int n : {10, 18, 28}) runs.push_back(Hemisphere(n));
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    const double ex = std::abs(r.kx / 0.5 - 1.0), ez = std::abs(r.kz / 0.5 - 1.0);
    std::printf("[img] hemisphere %4d panels h %.4f: m_xx/(0.5 rho V_h) %.5f  m_zz/(0.5 rho V_h) "
                "%.5f  (m_yy/(0.5 rho V_h) %.4f, max |off-diag transl| %.1e)",
                r.panels, r.h, r.kx / 0.5, r.kz / 0.5, r.m(1, 1) / (0.5 * 2.0 / 3.0 * kPi),
                std::max({std::abs(r.m(0, 1)), std::abs(r.m(0, 2)), std::abs(r.m(1, 2))}) / r.m(0, 0));
    if (k > 0) {
      const auto& p = runs[k - 1];
      const double lh = std::log(p.h / r.h);
      const double ox = std::log(std::abs(p.kx / 0.5 - 1.0) / ex) / lh;
      const double oz = std::log(std::abs(p.kz / 0.5 - 1.0) / ez) / lh;
      std::printf("  observed order x %.2f z %.2f", ox, oz);
      EXPECT_LT(ex, std::abs(p.kx / 0.5 - 1.0)) << r.panels;  // monotone decrease
      EXPECT_LT(ez, std::abs(p.kz / 0.5 - 1.0)) << r.panels;
      EXPECT_GT(ox, 1.5) << r.panels;  // ~2 expected (second order in h, as the sphere)
      EXPECT_GT(oz, 1.5) << r.panels;
    }
    std::printf("\n");
    EXPECT_LT(r.kx, 0.5);  // from below, as the sphere (chordal panels, docs/theory.md 1.6-7)
    EXPECT_LT(r.kz, 0.5);
  }
  EXPECT_NEAR(runs[1].kx, 0.5, 0.005);  // 1 % of 0.5 at 972 panels
  EXPECT_NEAR(runs[1].kz, 0.5, 0.005);
  // x and z are equivalent directions of the cube-sphere (90 degree rotation about y): equal to
  // round-off up to the far-field switch, bound 1e-8 relative.
  for (const auto& r : runs) EXPECT_NEAR(r.kx, r.kz, 1e-8);
}

// --- potential: hemisphere + wall = full sphere ---------------------------------------------

// The hemisphere mesh is the upper half of the cube-sphere and the cube-sphere is mirror
// symmetric about y = 0, so for the symmetric data sigma = n_x the image system is exactly the
// full-sphere system folded onto its upper half: the potentials agree to round-off (bound 1e-10
// a), far below the 1e-2 discretisation level. Against the exact sphere: max |phi + (a/2) cos
// theta| <= 1.3e-3 a x 1.1 at 432 hemisphere panels = 864 sphere panels (docs/theory.md 1.6-6), and
// the field potential -(a^3/2) x / r^3 within 1 % of its magnitude at r >= 1.5 a.
TEST(ImagePlane, HemispherePotentialEqualsTheFullSphere) {
  const int n = 12;
  const PanelMesh half = MakeHemisphereMesh(kRadius, n), full = MakeCubeSphereMesh(kRadius, n);
  ClosedBodySolver wall(half, KernelMethod::kAuto, SymmetryPlane{}), free(full);
  ASSERT_TRUE(wall.status().ok()) << wall.status().message;
  ASSERT_TRUE(free.status().ok()) << free.status().message;
  const Eigen::MatrixXd sig_w = UnitTranslation(wall, 0), sig_f = UnitTranslation(free, 0);
  Eigen::MatrixXd phi_w, phi_f;
  ASSERT_TRUE(wall.Solve(sig_w, &phi_w).ok());
  ASSERT_TRUE(free.Solve(sig_f, &phi_f).ok());

  // Panel potentials: hemisphere panel k = k-th upper panel of the full sphere.
  double diff_panels = 0.0, err_exact = 0.0;
  int k = 0;
  for (int i = 0; i < free.size(); ++i) {
    if (!(free.panels()[i].center.y() > 0.0)) continue;
    diff_panels = std::max(diff_panels, std::abs(phi_w(k, 0) - phi_f(i, 0)));
    const Vec3& c = wall.panels()[k].center;
    err_exact = std::max(err_exact, std::abs(phi_w(k, 0) + 0.5 * kRadius * c.x() / c.norm()));
    ++k;
  }
  ASSERT_EQ(k, wall.size());
  // Field points in the fluid, two of them on the wall.
  const std::vector<Vec3> pts = {Vec3(1.5, 0.0, 0.0),  Vec3(1.2, 0.6, -0.5), Vec3(0.0, 2.0, 0.0),
                                 Vec3(-2.0, 0.3, 1.0), Vec3(0.9, 0.0, 1.4),  Vec3(3.0, 1.0, 2.0)};
  const Eigen::VectorXd f_w = wall.PotentialAt(pts, phi_w.col(0), sig_w.col(0));
  const Eigen::VectorXd f_f = free.PotentialAt(pts, phi_f.col(0), sig_f.col(0));
  double diff_field = 0.0, err_field = 0.0;
  for (size_t p = 0; p < pts.size(); ++p) {
    const double r = pts[p].norm();
    const double exact = -0.5 * std::pow(kRadius, 3) * pts[p].x() / std::pow(r, 3);
    const double scale = 0.5 * std::pow(kRadius, 3) / (r * r);  // |phi| amplitude at r
    diff_field = std::max(diff_field, std::abs(f_w[p] - f_f[p]) / scale);
    err_field = std::max(err_field, std::abs(f_w[p] - exact) / scale);
  }
  std::printf("[img] %d hemisphere panels: max|phi_wall - phi_sphere| panels %.1e a, field %.1e "
              "(rel); vs exact: panels %.2e a, field %.2e (rel)\n",
              wall.size(), diff_panels, diff_field, err_exact, err_field);
  EXPECT_LT(diff_panels, 1e-10);  // folded system = full system (round-off)
  EXPECT_LT(diff_field, 1e-10);
  EXPECT_LT(err_exact, 1.3e-3 * 1.1);  // docs/theory.md 1.6-6 at 864 sphere panels
  EXPECT_LT(err_field, 1e-2);          // discretisation, ~1e-3 expected
}

// --- boundary condition on the wall ---------------------------------------------------------

// dphi/dn = 0 on the wall outside the body, hemisphere translating along x (U = 1): central
// differences of PotentialAt across the plane, h = 1e-4 a, at r = 1.5 a, 2 a, 3 a in several
// azimuths. By the image symmetry this is exact up to round-off / h (~1e-12): gate 1e-6 U. The
// one-sided second-order difference from the fluid side (y = 0, h, 2 h) is exact for a function
// even in y up to O(h^3): same gate. Not vacuous: the tangential velocity there matches the
// exact -(a^3/2) grad(x/r^3) (discretisation, gate 1e-2 U), and the same open hemisphere without
// the wall has |v_y| > 1e-3 U (1000 x the gate) at all these points (measured min 1.9e-3 U).
TEST(ImagePlane, NormalVelocityVanishesOnTheWall) {
  const PanelMesh mesh = MakeHemisphereMesh(kRadius, 12);
  ClosedBodySolver s(mesh, KernelMethod::kAuto, SymmetryPlane{});
  ClosedBodySolver no_wall(mesh);  // the open hemisphere alone (not a physical problem)
  ASSERT_TRUE(s.status().ok()) << s.status().message;
  ASSERT_TRUE(no_wall.status().ok()) << no_wall.status().message;
  const Eigen::MatrixXd sigma = UnitTranslation(s, 0);
  Eigen::MatrixXd phi, phi_nw;
  ASSERT_TRUE(s.Solve(sigma, &phi).ok());
  ASSERT_TRUE(no_wall.Solve(sigma, &phi_nw).ok());
  const double h = 1e-4 * kRadius;
  const Vec3 ey = Vec3::UnitY(), ex = Vec3::UnitX();
  double vy_central = 0.0, vy_one_sided = 0.0, vx_err = 0.0, vy_no_wall = 1e300;
  for (double r : {1.5, 2.0, 3.0})
    for (double az : {0.0, 0.7, 2.0, 3.5}) {
      const Vec3 p = r * kRadius * Vec3(std::cos(az), 0.0, std::sin(az));
      const Eigen::VectorXd f =
          s.PotentialAt({p + h * ey, p - h * ey, p, p + 2 * h * ey, p + h * ex, p - h * ex},
                        phi.col(0), sigma.col(0));
      vy_central = std::max(vy_central, std::abs(f[0] - f[1]) / (2 * h));
      vy_one_sided = std::max(vy_one_sided, std::abs(-3 * f[2] + 4 * f[0] - f[3]) / (2 * h));
      const double vx = (f[4] - f[5]) / (2 * h);
      const double rr = p.norm();
      const double vx_exact =
          -0.5 * std::pow(kRadius, 3) * (1.0 / std::pow(rr, 3) - 3.0 * p.x() * p.x() / std::pow(rr, 5));
      vx_err = std::max(vx_err, std::abs(vx - vx_exact));
      const Eigen::VectorXd g =
          no_wall.PotentialAt({p + h * ey, p - h * ey}, phi_nw.col(0), sigma.col(0));
      vy_no_wall = std::min(vy_no_wall, std::abs(g[0] - g[1]) / (2 * h));
    }
  std::printf("[img] wall velocity: max |v_y| central %.1e U, one-sided %.1e U; max |v_x - exact| "
              "%.1e U; open hemisphere without wall: min |v_y| %.2e U\n",
              vy_central, vy_one_sided, vx_err, vy_no_wall);
  EXPECT_LT(vy_central, 1e-6);
  EXPECT_LT(vy_one_sided, 1e-6);
  EXPECT_LT(vx_err, 1e-2);
  EXPECT_GT(vy_no_wall, 1e-3);
}

// --- a body off the wall: the leading wall correction ---------------------------------------

// Sphere of radius a, centre at distance d from the wall (d = 3 a, 5 a), 864 panels. Leading
// order in (a/d)^3 (derived: the image dipole induces w = -(a^3/2)[R U - 3 (R U.e) e]/(2 d)^3 at
// the sphere, and T = -rho/2 int phi U.n dS picks up -(3/4) rho V w.U; the same result is in
// Lamb, Hydrodynamics, art. 98 [R]): m/m_0 = 1 + (3/16)(a/d)^3 parallel to the wall and
// 1 + (3/8)(a/d)^3 normal to it, next term O((a/d)^6). Computed as the ratio to the same mesh
// without the wall (discretisation cancels to first order). Gate on the correction m/m_0 - 1:
// within 5 % of the leading term at d = 3 a ((a/d)^3 ~ 4 % neglected terms) and 3 % at d = 5 a.
TEST(ImagePlane, SphereNearAWallMatchesTheLeadingImageCorrection) {
  const PanelMesh sphere = MakeCubeSphereMesh(kRadius, 12);
  ClosedBodySolver free(sphere);
  Eigen::Matrix<double, 6, 6> m0;
  ASSERT_TRUE(AddedMassMatrix(free, 1.0, Vec3::Zero(), &m0).ok());
  for (double d : {3.0, 5.0}) {
    PanelMesh moved = sphere;
    for (auto& x : moved.nodes) x.y() += d * kRadius;
    UpdatePanelGeometry(moved);
    ClosedBodySolver s(moved, KernelMethod::kAuto, SymmetryPlane{});
    ASSERT_TRUE(s.status().ok()) << s.status().message;
    Eigen::Matrix<double, 6, 6> m;
    ASSERT_TRUE(AddedMassMatrix(s, 1.0, Vec3(0.0, d * kRadius, 0.0), &m).ok());
    const double e3 = std::pow(kRadius / d, 3);
    const double par = (m(0, 0) / m0(0, 0) - 1.0) / (3.0 / 16.0 * e3);
    const double par_z = (m(2, 2) / m0(2, 2) - 1.0) / (3.0 / 16.0 * e3);
    const double nor = (m(1, 1) / m0(1, 1) - 1.0) / (3.0 / 8.0 * e3);
    std::printf("[img] sphere at d = %.0f a from the wall: (m/m0 - 1)/leading term: parallel x %.4f "
                "z %.4f, normal %.4f\n", d, par, par_z, nor);
    const double tol = d < 4.0 ? 0.05 : 0.03;
    EXPECT_NEAR(par, 1.0, tol) << d;
    EXPECT_NEAR(par_z, 1.0, tol) << d;
    EXPECT_NEAR(nor, 1.0, tol) << d;
  }
}

// --- input checks and the default path -------------------------------------------------------

int FirstBehind(const PanelMesh& mesh, const SymmetryPlane& p) {
  for (size_t i = 0; i < mesh.panels.size(); ++i)
    if (p.SignedDistance(mesh.panels[i].centroid) < 0.0) return static_cast<int>(i);
  return -1;
}

TEST(ImagePlane, InvalidWallIsReported) {
  // A full sphere through the plane: panels below it -> kInvalidInput naming the first one.
  const PanelMesh full = MakeCubeSphereMesh(kRadius, 4);
  const SymmetryPlane y0{};
  ClosedBodySolver through(full, KernelMethod::kAuto, y0);
  EXPECT_EQ(through.status().code, StatusCode::kInvalidInput);
  const int first = FirstBehind(full, y0);
  ASSERT_GE(first, 0);
  EXPECT_NE(through.status().message.find("panel " + std::to_string(first) + " "),
            std::string::npos) << through.status().message;
  // The hemisphere under a tilted wall y + 0.3 x = 0: part of its lowest ring on the x < 0 side
  // is behind the plane.
  const PanelMesh half = MakeHemisphereMesh(kRadius, 6);
  const SymmetryPlane tilted{Vec3::Zero(), Vec3(0.3, 1.0, 0.0)};
  const int first_half = FirstBehind(half, tilted);
  ASSERT_GT(first_half, 0);  // panel 0 (on the x > 0 face) is in front: the check is not trivial
  ClosedBodySolver tilted_s(half, KernelMethod::kAuto, tilted);
  EXPECT_EQ(tilted_s.status().code, StatusCode::kInvalidInput);
  EXPECT_NE(tilted_s.status().message.find("panel " + std::to_string(first_half) + " "),
            std::string::npos) << tilted_s.status().message;
  // The fluid on the wrong side (normal -y): every panel is behind, panel 0 named.
  ClosedBodySolver flipped(half, KernelMethod::kAuto,
                           SymmetryPlane{Vec3::Zero(), Vec3(0.0, -1.0, 0.0)});
  EXPECT_EQ(flipped.status().code, StatusCode::kInvalidInput);
  EXPECT_NE(flipped.status().message.find("panel 0 "), std::string::npos);
  // Zero or non-finite normal, non-finite point.
  ClosedBodySolver zero(half, KernelMethod::kAuto, SymmetryPlane{Vec3::Zero(), Vec3::Zero()});
  EXPECT_EQ(zero.status().code, StatusCode::kInvalidInput);
  ClosedBodySolver nan_n(half, KernelMethod::kAuto,
                         SymmetryPlane{Vec3::Zero(), Vec3(0.0, std::nan(""), 0.0)});
  EXPECT_EQ(nan_n.status().code, StatusCode::kInvalidInput);
  ClosedBodySolver inf_p(half, KernelMethod::kAuto,
                         SymmetryPlane{Vec3(0.0, HUGE_VAL, 0.0), Vec3::UnitY()});
  EXPECT_EQ(inf_p.status().code, StatusCode::kInvalidInput);
  // Solve and AddedMassMatrix return the construction status.
  Eigen::MatrixXd phi;
  EXPECT_EQ(through.Solve(Eigen::MatrixXd::Zero(through.size(), 1), &phi).code,
            StatusCode::kInvalidInput);
  Eigen::Matrix<double, 6, 6> m;
  EXPECT_EQ(AddedMassMatrix(zero, 1000.0, Vec3::Zero(), &m).code, StatusCode::kInvalidInput);
}

TEST(ImagePlane, DefaultPathUnchangedAndNormalIsNormalised) {
  const PanelMesh full = MakeCubeSphereMesh(kRadius, 6);
  ClosedBodySolver two(full), three(full, KernelMethod::kAuto, std::nullopt);
  ASSERT_TRUE(two.status().ok());
  EXPECT_FALSE(two.wall().has_value());
  EXPECT_EQ(two.influence().dipole, three.influence().dipole);  // bitwise: same code path
  EXPECT_EQ(two.influence().source, three.influence().source);
  // A plane given with a non-unit normal (and another in-plane point) is the same plane:
  // identical matrices up to the round-off of the normalisation (bound 1e-12).
  const PanelMesh half = MakeHemisphereMesh(kRadius, 6);
  ClosedBodySolver unit(half, KernelMethod::kAuto, SymmetryPlane{});
  ClosedBodySolver scaled(half, KernelMethod::kAuto,
                          SymmetryPlane{Vec3(0.4, 0.0, -2.0), Vec3(0.0, 7.5, 0.0)});
  ASSERT_TRUE(unit.status().ok() && scaled.status().ok()) << scaled.status().message;
  ASSERT_TRUE(unit.wall().has_value());
  EXPECT_LT((unit.influence().dipole - scaled.influence().dipole).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((unit.influence().source - scaled.influence().source).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace hf

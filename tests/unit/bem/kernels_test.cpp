// docs/validation.md H1 / docs/theory.md 1.6 items 1-4 and 8: the constant source and dipole panel
// kernels (solver/bem/kernels.hpp) against tensor Gauss quadrature, central finite differences,
// the jump relations across the panel, the twisted-panel identities and the far-field table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "parametrization/core/error.hpp"
#include "solver/bem/kernels.hpp"
#include "parametrization/core/quadrature.hpp"
#include "tests/unit/bem/panel_quadrature.hpp"

namespace hf {
namespace {

using test::IntegrateBilinear;

Vec3 RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

/// A random convex quad (or triangle when `triangle`): corners at increasing angles around the
/// origin with radii in [0.6, 1.0] (x stretched by 1.3), in a randomly oriented plane through a
/// random point. Corners counter-clockwise about the returned plane normal.
std::array<Vec3, 4> RandomFlatQuad(std::mt19937& rng, bool triangle) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const Vec3 n = RandomUnit(rng);
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const Vec3 origin(uni(rng), uni(rng), uni(rng));
  std::array<Vec3, 4> x;
  for (int k = 0; k < 4; ++k) {
    const double ang = 0.5 * kPi * (k + 0.4 * (uni(rng) - 0.5));
    const double rad = 0.6 + 0.4 * uni(rng);
    x[k] = origin + 1.3 * rad * std::cos(ang) * t1 + rad * std::sin(ang) * t2;
  }
  if (triangle) x[3] = x[2];  // collapsed edge 3 -> 4
  return x;
}

/// Normalised error |a - b| / (|b| + scale).
double NErr(double a, double b, double scale) { return std::abs(a - b) / (std::abs(b) + scale); }
double NErr(const Vec3& a, const Vec3& b, double scale) {
  return (a - b).norm() / (b.norm() + scale);
}

struct Probe {
  Vec3 p;
  double r;  // distance from the area centroid [m]
};

/// Field points at R/d in `radii` about the area centroid, random directions with |cos| to the
/// normal >= 0.25 on both sides (so the point is at least ~0.12 d off the panel plane at R = 0.5 d).
std::vector<Probe> Probes(const PanelGeometry& g, std::mt19937& rng, const std::vector<double>& radii,
                          int per_radius) {
  std::vector<Probe> out;
  for (double rr : radii)
    for (int s = 0; s < per_radius; ++s) {
      Vec3 dir;
      do {
        dir = RandomUnit(rng);
      } while (std::abs(dir.dot(g.normal)) < 0.25);
      out.push_back({g.area_centroid + rr * g.diagonal * dir, rr * g.diagonal});
    }
  return out;
}

TEST(GaussLegendre, IntegratesPolynomialsExactly) {
  for (int n : {1, 2, 5, 20, 60}) {
    const GaussRule r = GaussLegendre(n);
    double sum_w = 0.0, m = 0.0;
    for (int i = 0; i < n; ++i) {
      sum_w += r.w[i];
      m += r.w[i] * std::pow(r.x[i], 2 * n - 2);
    }
    EXPECT_NEAR(sum_w, 2.0, 1e-14) << n;                        // exact: 2
    EXPECT_NEAR(m, 2.0 / (2.0 * n - 1.0), 1e-14) << n;         // exact: int x^(2n-2) = 2/(2n-1)
    EXPECT_TRUE(std::is_sorted(r.x.begin(), r.x.end()));
  }
}

TEST(PanelGeometry, FrameAreaAndMoments) {
  // Unit square in the z = 0 plane, CCW seen from +z.
  const PanelGeometry g = MakePanelGeometry(
      {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  EXPECT_NEAR((g.normal - Vec3::UnitZ()).norm(), 0.0, 1e-15);   // n = (x3-x1)x(x4-x2)/|..|
  EXPECT_NEAR(g.area, 1.0, 1e-15);
  EXPECT_NEAR(g.diagonal, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR((g.area_centroid - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(g.ixx, 1.0 / 12.0, 1e-15);                         // int x^2 dA of a unit square
  EXPECT_NEAR(g.iyy, 1.0 / 12.0, 1e-15);
  EXPECT_NEAR(g.ixy, 0.0, 1e-15);
  EXPECT_TRUE(g.flat);
  EXPECT_THROW(MakePanelGeometry({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 0)}),
               Error);  // zero area
}

// docs/theory.md 1.6 item 1: S, D, grad S, grad D vs 48x48 Gauss on random flat quads and triangles,
// points 0.5-10 d from the area centroid on both sides; tolerance 1e-8, normalised by the
// magnitude scale of each quantity (A/R, A/R^2, A/R^2, A/R^3) added to |reference| since D and the
// gradient components pass through zero.
TEST(PanelKernels, ExactFormsMatchGaussQuadrature) {
  std::mt19937 rng(20240611);
  double worst[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 12; ++trial) {
    const auto x = RandomFlatQuad(rng, trial % 4 == 3);
    const PanelGeometry g = MakePanelGeometry(x);
    for (const Probe& pr : Probes(g, rng, {0.5, 0.75, 1.0, 2.0, 3.0, 5.0, 10.0}, 4)) {
      const auto e = PanelInfluence(g, pr.p, true, KernelMethod::kExact);
      const auto q = IntegrateBilinear(x, pr.p, 48);
      const double a = g.area, r = pr.r;
      worst[0] = std::max(worst[0], NErr(e.source, q.source, a / r));
      worst[1] = std::max(worst[1], NErr(e.dipole, q.dipole, a / (r * r)));
      worst[2] = std::max(worst[2], NErr(e.grad_source, q.grad_source, a / (r * r)));
      worst[3] = std::max(worst[3], NErr(e.grad_dipole, q.grad_dipole, a / (r * r * r)));
    }
  }
  RecordProperty("worst_S", std::to_string(worst[0]));
  RecordProperty("worst_D", std::to_string(worst[1]));
  EXPECT_LT(worst[0], 1e-8) << "S vs quadrature";       // docs/theory.md 1.6-1: 1e-8
  EXPECT_LT(worst[1], 1e-8) << "D vs quadrature";
  EXPECT_LT(worst[2], 1e-8) << "grad S vs quadrature";
  EXPECT_LT(worst[3], 1e-8) << "grad D vs quadrature";
  std::printf("[H1] worst normalised error vs 48x48 Gauss: S %.2e D %.2e gradS %.2e gradD %.2e\n",
              worst[0], worst[1], worst[2], worst[3]);
}

// docs/theory.md 1.6 item 2: gradients vs central differences of the potentials, h = 1e-6 d,
// tolerance 1e-6 (normalised as above). Run for every kernel method, since the far-field
// gradients are the exact derivatives of the expansions. Catches a wrong sign of grad D.
TEST(PanelKernels, GradientsMatchCentralDifferences) {
  std::mt19937 rng(7);
  for (KernelMethod method :
       {KernelMethod::kExact, KernelMethod::kSecondMoment, KernelMethod::kMonopole}) {
    double worst_s = 0.0, worst_d = 0.0;
    for (int trial = 0; trial < 8; ++trial) {
      const auto x = RandomFlatQuad(rng, trial % 4 == 1);
      const PanelGeometry g = MakePanelGeometry(x);
      for (const Probe& pr : Probes(g, rng, {0.3, 0.5, 1.0, 2.0, 4.0, 10.0}, 3)) {
        const auto e = PanelInfluence(g, pr.p, true, method);
        const double h = 1e-6 * g.diagonal;
        Vec3 fd_s, fd_d;
        for (int k = 0; k < 3; ++k) {
          Vec3 dp = Vec3::Zero();
          dp[k] = h;
          const auto plus = PanelInfluence(g, pr.p + dp, false, method);
          const auto minus = PanelInfluence(g, pr.p - dp, false, method);
          fd_s[k] = (plus.source - minus.source) / (2 * h);
          fd_d[k] = (plus.dipole - minus.dipole) / (2 * h);
        }
        const double a = g.area, r = pr.r;
        worst_s = std::max(worst_s, NErr(e.grad_source, fd_s, a / (r * r)));
        worst_d = std::max(worst_d, NErr(e.grad_dipole, fd_d, a / (r * r * r)));
      }
    }
    EXPECT_LT(worst_s, 1e-6) << "grad S vs FD, method " << static_cast<int>(method);  // 1.6-2
    EXPECT_LT(worst_d, 1e-6) << "grad D vs FD, method " << static_cast<int>(method);  // 1.6-2
    std::printf("[H1] method %d: worst grad-vs-FD error S %.2e D %.2e\n",
                static_cast<int>(method), worst_s, worst_d);
  }
}

// docs/theory.md 1.6 item 3: jump relations at the control point and at an off-centre point.
TEST(PanelKernels, JumpRelationsAcrossThePanel) {
  // Unit square at height h on its axis: solid angle of a 2a x 2b rectangle,
  // Omega = 4 atan(a b / (h sqrt(a^2 + b^2 + h^2))) (exact; = 6.2718716 at h = 1e-3, a = b = 1/2).
  // Note: docs/theory.md 1.3 quotes 6.2709 "for a unit panel" at z = 1e-3, which is not the unit
  // square (its panel is not specified); the exact value is used here.
  const PanelGeometry sq = MakePanelGeometry(
      {Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0), Vec3(0.5, 0.5, 0), Vec3(-0.5, 0.5, 0)});
  for (double h : {1e-3, 0.1, 1.0, 2.0}) {
    const double exact = 4.0 * std::atan(0.25 / (h * std::sqrt(0.5 + h * h)));
    EXPECT_NEAR(PanelInfluence(sq, Vec3(0, 0, h), false).dipole, exact, 1e-13) << h;
    EXPECT_NEAR(PanelInfluence(sq, Vec3(0, 0, -h), false).dipole, -exact, 1e-13) << h;
  }
  // S at the centre of a square of side a: 4 a ln(1 + sqrt 2) (exact integral in polar form).
  EXPECT_NEAR(PanelSelfInfluence(sq, false).source, 4.0 * std::log(1.0 + std::sqrt(2.0)), 1e-13);

  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    const auto x = RandomFlatQuad(rng, trial == 5);
    const PanelGeometry g = MakePanelGeometry(x);
    const Vec3& n = g.normal;
    const double eps = 1e-9 * g.diagonal;
    // Two on-panel points: the control point and a point 60 % of the way to corner 2.
    for (const Vec3& c : {g.center, Vec3(g.center + 0.6 * (x[1] - g.center))}) {
      const auto up = PanelInfluence(g, c + eps * n, true);
      const auto dn = PanelInfluence(g, c - eps * n, true);
      EXPECT_NEAR(up.dipole, kTwoPi, 1e-7);   // D -> +2 pi from the fluid side
      EXPECT_NEAR(dn.dipole, -kTwoPi, 1e-7);  // D -> -2 pi from inside
      EXPECT_NEAR(up.source, dn.source, 1e-7 * g.diagonal);  // S continuous
      const Vec3 jt = (up.grad_source - dn.grad_source) - (up.grad_source - dn.grad_source).dot(n) * n;
      EXPECT_LT(jt.norm(), 1e-6);  // tangential grad S continuous
      EXPECT_NEAR((up.grad_source - dn.grad_source).dot(n), -4.0 * kPi, 1e-6);  // dS/dn jumps by -4 pi
      EXPECT_LT((up.grad_dipole - dn.grad_dipole).norm(),
                1e-6 * up.grad_dipole.norm() + 1e-9);  // grad D continuous (vortex ring)
    }
    // Self terms at the control point: the z = 0 closed form and fluid-side limits.
    const auto self = PanelSelfInfluence(g, true);
    const auto up = PanelInfluence(g, g.center + eps * n, true);
    EXPECT_NEAR(self.dipole, 0.0, 1e-12);                           // principal value, flat panel
    EXPECT_NEAR(self.source, up.source, 1e-7 * g.diagonal);         // S_ii = limit
    EXPECT_NEAR((self.grad_source - up.grad_source).norm(), 0.0, 1e-6);  // fluid-side limit
    EXPECT_NEAR(self.grad_source.dot(n), -kTwoPi, 1e-12);            // dS_ii/dn = -2 pi
    EXPECT_LT((self.grad_dipole - up.grad_dipole).norm(), 1e-6 * up.grad_dipole.norm());
  }
}

// docs/theory.md 1.2 / 1.6 item 4: a strongly twisted panel, the unit square with corner 3 raised by
// 0.25 (the extreme twist of docs/theory.md 1.2: corners +-0.0625 off the mean plane).
TEST(PanelKernels, TwistedPanelDipoleIsBoundaryOnly) {
  const std::array<Vec3, 4> x = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.25), Vec3(0, 1, 0)};
  const PanelGeometry g = MakePanelGeometry(x);
  EXPECT_FALSE(g.flat);
  EXPECT_NEAR(g.twist, 0.0625 / std::sqrt(1.0 + 2.0 * 0.125 * 0.125), 1e-15);
  std::mt19937 rng(11);
  double worst_diag = 0.0, worst_quad = 0.0, worst_grad = 0.0, worst_src = 0.0;
  for (const Probe& pr : Probes(g, rng, {0.75, 1.0, 2.0, 3.0, 6.0}, 8)) {
    const auto e = PanelInfluence(g, pr.p, true, KernelMethod::kExact);
    const double other = DipoleOtherDiagonal(g, pr.p);
    const auto q = IntegrateBilinear(x, pr.p, 48);
    const double a = g.area, r = pr.r;
    worst_diag = std::max(worst_diag, NErr(e.dipole, other, a / (r * r)));
    worst_quad = std::max(worst_quad, NErr(e.dipole, q.dipole, a / (r * r)));
    worst_grad = std::max(worst_grad, NErr(e.grad_dipole, q.grad_dipole, a / (r * r * r)));
    if (r >= g.diagonal) worst_src = std::max(worst_src, NErr(e.source, q.source, 0.0));
  }
  EXPECT_LT(worst_diag, 1e-12);  // (1,2,3)+(1,3,4) = (1,2,4)+(2,3,4): round-off
  EXPECT_LT(worst_quad, 1e-8);   // = bilinear-surface quadrature (docs/theory.md 1.6: 8 digits)
  EXPECT_LT(worst_grad, 1e-8);   // vortex-ring gradient = bilinear quadrature
  // Source on the flat projection: docs/theory.md 1.2(a) quotes 0.8 % at ~1 panel size for a
  // 0.25-panel-size corner offset; here we require <= 1 % at R >= d.
  EXPECT_LT(worst_src, 1e-2);
  std::printf("[H1] twisted panel: D diag split %.1e, D vs quad %.1e, gradD vs quad %.1e, "
              "flat-projection S vs bilinear S %.2e (R >= d)\n",
              worst_diag, worst_quad, worst_grad, worst_src);
  // Self term: principal value = fluid-side limit minus 2 pi. Reference: the split whose fold
  // (diagonal) lies on the inside of the bilinear surface at the centre, evaluated at
  // c + 1e-7 d n, so the point is on the fluid side of both surfaces; the other split's fold lies
  // on the fluid side and its value there is -2 pi + PV (the point is between the surfaces:
  // "evaluate at c + eps n" is only safe with the right split).
  const PanelInfluenceResult self = PanelSelfInfluence(g, false);
  const Vec3 pf = g.center + 1e-7 * g.diagonal * g.normal;
  const double d13 = PanelInfluence(g, pf, false, KernelMethod::kExact).dipole;
  const double d24 = DipoleOtherDiagonal(g, pf);
  const double fluid = std::abs(d13 - kTwoPi) < std::abs(d24 - kTwoPi) ? d13 : d24;
  EXPECT_NEAR(std::abs(d13 - d24), 4.0 * kPi, 1e-5);  // the two splits differ by 4 pi here
  EXPECT_NEAR(self.dipole, fluid - kTwoPi, 1e-5);     // limit at 1e-7 d: O(1e-6) error
  std::printf("[H1] twisted panel principal value D_ii = %.6e\n", self.dipole);
}

// docs/theory.md 1.4 / 1.6 item 8: far-field errors over 400 random directions for a quad of
// aspect ~1.3 (d = max diagonal, R from the area centroid), must stay within 2x the table:
//   R/d      S monopole  S 2nd moment  D point dipole*  D 2nd moment*   (* relative to A/R^2)
//   2        1.2e-2      3.2e-4        2.7e-2           1.1e-3
//   3        5.2e-3      7.9e-5        1.3e-2           2.5e-4
//   5        1.9e-3      1.5e-5        4.6e-3           3.8e-5
//   10       4.6e-4      1.7e-6        1.2e-3           4.1e-6
TEST(PanelKernels, FarFieldExpansionsReproduceTheTable) {
  const std::array<Vec3, 4> x = {Vec3(0, 0, 0), Vec3(1.3, 0.1, 0), Vec3(1.4, 1.0, 0),
                                 Vec3(-0.1, 0.9, 0)};
  const PanelGeometry g = MakePanelGeometry(x);
  const double table[4][5] = {{2, 1.2e-2, 3.2e-4, 2.7e-2, 1.1e-3},
                              {3, 5.2e-3, 7.9e-5, 1.3e-2, 2.5e-4},
                              {5, 1.9e-3, 1.5e-5, 4.6e-3, 3.8e-5},
                              {10, 4.6e-4, 1.7e-6, 1.2e-3, 4.1e-6}};
  std::mt19937 rng(400);
  std::printf("[H1] far field, R/d: S mono, S 2nd, D dipole, D 2nd (worst of 400 directions)\n");
  for (const auto& row : table) {
    double err[4] = {0, 0, 0, 0};
    for (int s = 0; s < 400; ++s) {
      const double r = row[0] * g.diagonal;
      const Vec3 p = g.area_centroid + r * RandomUnit(rng);
      const auto ex = PanelInfluence(g, p, false, KernelMethod::kExact);
      const auto mo = PanelInfluence(g, p, false, KernelMethod::kMonopole);
      const auto sm = PanelInfluence(g, p, false, KernelMethod::kSecondMoment);
      const double scale_d = g.area / (r * r);
      err[0] = std::max(err[0], std::abs(mo.source - ex.source) / ex.source);
      err[1] = std::max(err[1], std::abs(sm.source - ex.source) / ex.source);
      err[2] = std::max(err[2], std::abs(mo.dipole - ex.dipole) / scale_d);
      err[3] = std::max(err[3], std::abs(sm.dipole - ex.dipole) / scale_d);
    }
    std::printf("[H1]   %4.0f  %.2e  %.2e  %.2e  %.2e\n", row[0], err[0], err[1], err[2], err[3]);
    for (int c = 0; c < 4; ++c) EXPECT_LT(err[c], 2.0 * row[c + 1]) << "R/d " << row[0] << " col " << c;
    EXPECT_LT(err[1], err[0]);  // the second moment improves on the monopole
    EXPECT_LT(err[3], err[2]);
  }
}

// The automatic method uses the documented switch distances and is continuous to the expansion
// error there.
TEST(PanelKernels, AutomaticSwitchDistances) {
  const std::array<Vec3, 4> x = {Vec3(0, 0, 0), Vec3(1.3, 0.1, 0), Vec3(1.4, 1.0, 0),
                                 Vec3(-0.1, 0.9, 0)};
  const PanelGeometry g = MakePanelGeometry(x);
  const Vec3 dir = Vec3(0.3, 0.4, 0.866).normalized();
  auto at = [&](double rr, KernelMethod m) {
    return PanelInfluence(g, g.area_centroid + rr * g.diagonal * dir, true, m);
  };
  EXPECT_EQ(at(2.99, KernelMethod::kAuto).source, at(2.99, KernelMethod::kExact).source);
  EXPECT_EQ(at(3.01, KernelMethod::kAuto).source, at(3.01, KernelMethod::kSecondMoment).source);
  EXPECT_EQ(at(7.99, KernelMethod::kAuto).dipole, at(7.99, KernelMethod::kSecondMoment).dipole);
  // kAuto keeps the second-moment expansion beyond 3 d (no monopole switch at 8 d).
  EXPECT_EQ(at(8.01, KernelMethod::kAuto).dipole, at(8.01, KernelMethod::kSecondMoment).dipole);
  // Jumps at the switch points: within the table's expansion errors (2.5e-4 at 3 d, ~1e-3 at 8 d).
  const double s3 = at(3.0, KernelMethod::kExact).source;
  EXPECT_LT(std::abs(at(3.0, KernelMethod::kSecondMoment).source - s3) / s3, 2e-4);
  const double s8 = at(8.0, KernelMethod::kSecondMoment).source;
  EXPECT_LT(std::abs(at(8.0, KernelMethod::kMonopole).source - s8) / s8, 1e-3);
}

}  // namespace
}  // namespace hf

// docs/validation.md S6: slender uniform cantilever rotating about an axis through its root,
// perpendicular to it (docs/theory.md 6). Southwell: omega^2 = omega_0^2 + a Omega^2 with
// a = 1.192 for the first flapwise mode (motion along the shaft axis) and a - 1 = 0.192 for the
// first lead-lag (in-plane) mode, where spin softening -Omega^2 M_P removes 1. Second flap mode
// a = 6.48 reported (and checked loosely). C3D20 (full integration), 40 elements along the length.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"

namespace hf {
namespace {

constexpr double kPi = std::numbers::pi;

struct Fit {
  double a = 0;          // least-squares slope of (omega^2 - omega_0^2) against Omega^2, through 0
  double a_free = 0;     // slope with a free intercept (omega_0^2 fitted too)
  double max_resid = 0;  // largest |omega^2 - omega_0^2 - a Omega^2| / omega_0^2 (curvature)
};

Fit FitSouthwell(const std::vector<double>& Omega, const std::vector<double>& omega_hz) {
  const double w00 = std::pow(2 * kPi * omega_hz[0], 2);
  double sxy = 0, sxx = 0, sx = 0, sy = 0;
  const int n = static_cast<int>(Omega.size());
  for (int i = 0; i < n; ++i) {
    const double x = Omega[i] * Omega[i], y = std::pow(2 * kPi * omega_hz[i], 2);
    sxy += x * (y - w00);
    sxx += x * x;
    sx += x;
    sy += y;
  }
  Fit f;
  f.a = sxy / sxx;
  double sxy2 = 0, sxx2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = Omega[i] * Omega[i], y = std::pow(2 * kPi * omega_hz[i], 2);
    sxy2 += (x - sx / n) * (y - sy / n);
    sxx2 += (x - sx / n) * (x - sx / n);
    f.max_resid = std::max(f.max_resid, std::abs(y - w00 - f.a * x) / w00);
  }
  f.a_free = sxy2 / sxx2;
  return f;
}

TEST(SouthwellS6, FlapAndLeadLagCoefficients) {
  // L / h = 100 (flap), L / b = 50 (lag): Euler-Bernoulli slender; flap along z = shaft axis.
  const double L = 1.0, b = 0.02, h = 0.01;
  BoxMeshOptions bo;
  bo.length = L;
  bo.width = b;
  bo.height = h;
  bo.nx = 40;
  bo.ny = 2;
  bo.nz = 1;
  bo.type = ElementType::kHex20;
  bo.element_kind = FeElement::kHex20;  // C3D20
  const SolidMesh mesh = BuildBoxMesh(bo);
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  RotationOptions base;
  base.axis = Eigen::Vector3d::UnitZ();
  base.origin = Eigen::Vector3d(0, 0.5 * b, 0.5 * h);  // axis through the centre of the root section

  const ModalOptions mo{.num_modes = 6};
  const ModalResult r0 = SolveModal(K, M, mo);
  ASSERT_TRUE(r0.status.ok()) << r0.status.message;
  // Identify the first two flap (bending about y, motion along z) modes and the first lag mode.
  std::vector<int> flap, lag;
  for (int k = 0; k < r0.eigenvalues.size(); ++k) {
    const ModeType t = ClassifyMode(mesh, as.dofs().Expand(r0.modes.col(k)), Eigen::Vector3d::UnitX(),
                                    Eigen::Vector3d::UnitZ());
    if (t == ModeType::kBending) flap.push_back(k);
    if (t == ModeType::kEdgewise) lag.push_back(k);
  }
  ASSERT_GE(flap.size(), 2u);
  ASSERT_GE(lag.size(), 1u);

  // Sweep: Omega / omega_0 = 0, 0.1, 0.2, 0.3 of the mode being fitted (S6: Omega <= 0.3 omega_0).
  const auto sweep = [&](double omega0, int mode_at_rest, const char* name) {
    std::vector<double> Omega, rpm;
    for (double s : {0.0, 0.1, 0.2, 0.3}) {
      Omega.push_back(s * omega0);
      rpm.push_back(s * omega0 * 60 / (2 * kPi));
    }
    const CampbellResult c = CampbellSweep(as, K, M, rpm, mo, base);
    EXPECT_TRUE(c.status.ok()) << c.status.message;
    std::vector<double> f;
    for (int i = 0; i < c.frequencies_hz.rows(); ++i) {
      f.push_back(c.frequencies_hz(i, mode_at_rest));  // MAC-tracked column of the mode
      EXPECT_GT(c.tracking_mac(i, mode_at_rest), 0.99) << name;
    }
    const Fit fit = FitSouthwell(Omega, f);
    std::printf("S6 %-12s f0 = %9.4f Hz  f(0.3 omega0) = %9.4f Hz  a = %.4f (free intercept %.4f), curvature %.1e\n",
                name, f[0], f.back(), fit.a, fit.a_free, fit.max_resid);
    RecordProperty(std::string("a_") + name, std::to_string(fit.a));
    return fit;
  };
  const double w_flap1 = std::sqrt(r0.eigenvalues[flap[0]]);
  const double w_flap2 = std::sqrt(r0.eigenvalues[flap[1]]);
  const double w_lag1 = std::sqrt(r0.eigenvalues[lag[0]]);
  const Fit f1 = sweep(w_flap1, flap[0], "flap1");
  const Fit l1 = sweep(w_lag1, lag[0], "lag1");
  const Fit f2 = sweep(w_flap1, flap[1], "flap2");  // Omega <= 0.3 omega_1, as in the tabulated 6.48
  (void)w_flap2;

  // Reference: Southwell coefficient of the first flap mode of a uniform cantilever, hub radius 0:
  // 1.192 (docs/theory.md 6, docs/validation.md S6); tolerance +/- 0.02.
  EXPECT_NEAR(f1.a, 1.192, 0.02);
  // Reference: lead-lag a - 1 = 0.192 (spin softening -Omega^2 M_P); tolerance +/- 0.02.
  EXPECT_NEAR(l1.a, 0.192, 0.02);
  // Reference: second flap mode 6.48 (docs/theory.md 6); tolerance +/- 0.1 (informative, not in S6).
  EXPECT_NEAR(f2.a, 6.48, 0.1);
  // Southwell's form is linear in Omega^2: a free-intercept fit gives the same slope (0.5 %).
  EXPECT_NEAR(f1.a_free, f1.a, 5e-3 * f1.a);
}

}  // namespace
}  // namespace hf

// docs/validation.md S4: Olson & Lindberg (1968) cylindrically curved cantilever plate ("fan blade"),
// clamped along one curved edge; measured frequencies from
// studies/data/plate_vibration/olson_lindberg_1968_curved_fan_blade.yaml. Geometry and material of
// studies/cases/curved_fan_blade.yaml; one layer of C3D20R, uniform chordwise spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/verification/fem/fem_cases.hpp"

namespace hf {
namespace {

// Measured natural frequencies, modes 1-7 [Hz] ('Experimental' column of the data file).
constexpr double kMeasured[7] = {86.6, 135.5, 258.9, 350.6, 395.2, 531.1, 743.2};

std::vector<double> FanBladeFrequencies(int nc, int nr, int* dofs) {
  const FoilSurface surface(test::CurvedFanBlade());
  const IsotropicMaterial mat(206.84e9, 0.3, 7747.73);  // steel (data file): E [Pa], nu, rho [kg/m^3]
  const SolidMesh mesh = test::MeshOf(surface, nc, nr, FeElement::kHex20R, Spacing::kUniform);
  const test::LabelledModes r = test::SolveLabelled(mesh, mat, 8);
  EXPECT_TRUE(r.modal.status.ok()) << r.modal.status.message;
  for (Eigen::Index k = 0; k < r.modal.residuals.size(); ++k)
    EXPECT_LT(r.modal.residuals[k], 1e-6) << "mode " << k;  // ||K x - lambda M x|| / ||K x||
  *dofs = r.dofs;
  std::vector<double> f(r.modal.frequencies_hz.data(), r.modal.frequencies_hz.data() + 8);
  std::printf("S4 %2dx%2d C3D20R (%6d DOFs, %.2f s):", nc, nr, r.dofs, r.seconds);
  for (double v : f) std::printf(" %8.2f", v);
  std::printf("\n");
  return f;
}

TEST(CurvedFanBladeS4, SevenModesVsMeasuredAndFirstOrderConvergence) {
  // In-plane element size h = 1 / n; meshes n x n elements (chordwise_panels 2n, spanwise_panels n).
  const std::vector<int> n = {10, 20, 30};
  std::vector<std::vector<double>> f;
  for (int m : n) {
    int dofs = 0;
    f.push_back(FanBladeFrequencies(m, m, &dofs));
  }
  const std::vector<double>& fine = f.back();
  std::printf("S4 mode  measured   %dx%d   error   (5 %% met?)\n", n.back(), n.back());
  double lo = 1e9, hi = -1e9;
  int within5 = 0;
  std::string met;
  for (int k = 0; k < 7; ++k) {
    const double err = fine[k] / kMeasured[k] - 1;
    lo = std::min(lo, err);
    hi = std::max(hi, err);
    if (std::abs(err) < 0.05) {
      ++within5;
      met += std::to_string(k + 1) + " ";
    }
    std::printf("S4 %4d %9.1f %9.2f %+7.2f %%  %s\n", k + 1, kMeasured[k], fine[k], 100 * err,
                std::abs(err) < 0.05 ? "yes" : "no");
    // Reference: measured frequency of mode k + 1 (Olson & Lindberg 1968), sorted order = measured
    // order; tolerance 5 % (docs/validation.md S4; today -4.0 % .. +2.9 %).
    EXPECT_NEAR(fine[k], kMeasured[k], 0.05 * kMeasured[k]) << "mode " << k + 1;
  }
  std::printf("S4 spread of the errors: %+.2f %% .. %+.2f %%; within 5 %%: %d of 7 (modes %s)\n", 100 * lo, 100 * hi,
              within5, met.c_str());
  RecordProperty("within_5_percent", met);
  RecordProperty("spread_percent", std::to_string(100 * lo) + " .. " + std::to_string(100 * hi));
  // Modes 7 and 8 lie close together (measured order kept if 7 < 8, checked by the sort itself).
  std::printf("S4 modes 7, 8 on the finest mesh: %.2f, %.2f Hz (%.2f %% apart)\n", fine[6], fine[7],
              100 * (fine[7] / fine[6] - 1));

  // Convergence under refinement (docs/validation.md S4: one layer of Hex20R converges at roughly first
  // order in the in-plane size). Observed order p from three meshes with ratio r: assumes
  // f(h) = f* + C h^p; for n = 10, 20, 30 solve (f1 - f2)/(f2 - f3) = (1 - 2^-p)/(2^-p - 3^-p).
  for (int k = 0; k < 7; ++k) {
    const double d1 = f[0][k] - f[1][k], d2 = f[1][k] - f[2][k];
    double p_lo = 0.1, p_hi = 6;  // bisection on the ratio function (monotone in p)
    const double target = d1 / d2;
    for (int it = 0; it < 60; ++it) {
      const double p = 0.5 * (p_lo + p_hi);
      const double g = (1 - std::pow(2.0, -p)) / (std::pow(2.0, -p) - std::pow(3.0, -p));
      (g < target ? p_lo : p_hi) = p;
    }
    const double p = 0.5 * (p_lo + p_hi);
    const double extrap = f[2][k] - d2 * std::pow(3.0, -p) / (std::pow(2.0, -p) - std::pow(3.0, -p));
    std::printf("S4 mode %d: 10->20 %+.2f Hz, 20->30 %+.2f Hz, observed order %.2f, extrapolated %.2f Hz (%+.2f %% vs "
                "measured)\n",
                k + 1, -d1, -d2, p, extrap, 100 * (extrap / kMeasured[k] - 1));
    // Monotone convergence from above: each refinement lowers the frequency by less than the last.
    EXPECT_GT(d1, 0) << "mode " << k + 1;
    EXPECT_GT(d2, 0) << "mode " << k + 1;
    EXPECT_LT(d2, d1) << "mode " << k + 1;
    // Observed order roughly first (docs/validation.md S4 note): 0.7 < p < 1.6 (p measured 0.93-1.42 for
    // modes 1-5 and 7). Mode 6 converges faster (p = 2.7 on these meshes) and is only reported.
    if (k != 5) {
      EXPECT_GT(p, 0.7) << "mode " << k + 1;
      EXPECT_LT(p, 1.6) << "mode " << k + 1;
    }
  }
}

}  // namespace
}  // namespace hf

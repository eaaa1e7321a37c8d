// docs/validation.md S5: 30 deg pre-twisted cantilever plate (Young (2007) sect. 4.1, Fig. 7), geometry and
// material of studies/cases/twisted_plate.yaml. Element study: Hex8 (C3D8), Hex8I (C3D8I), Hex20
// (C3D20) and Hex20R (C3D20R) on 10 x 10 x 1 elements (chordwise_panels 20, spanwise_panels 10,
// uniform chordwise spacing), plus a C3D20R refinement series. The paper's measured values are not
// in our data: the converged quadratic elements are the reference. Frequency parameter
// lambda = omega A^2 sqrt(rho H / D), D = E H^3 / (12 (1 - nu^2)), A = span.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>

#include "tests/verification/fem/fem_cases.hpp"

namespace hf {
namespace {

constexpr double kSpan = 0.1524, kH = 0.00254, kE = 71.3e9, kNu = 0.3, kRho = 2795.7;  // 7075-T6

double Lambda(double f_hz) {
  const double D = kE * kH * kH * kH / (12 * (1 - kNu * kNu));
  return 2 * std::numbers::pi * f_hz * kSpan * kSpan * std::sqrt(kRho * kH / D);
}

std::vector<double> Lambdas(FeElement kind, int nc, int nr, int* dofs = nullptr) {
  const FoilSurface surface(test::TwistedPlate());
  const IsotropicMaterial mat(kE, kNu, kRho);
  const SolidMesh mesh = test::MeshOf(surface, nc, nr, kind, Spacing::kUniform);
  const test::LabelledModes r = test::SolveLabelled(mesh, mat, 5);
  EXPECT_TRUE(r.modal.status.ok()) << r.modal.status.message;
  for (Eigen::Index k = 0; k < r.modal.residuals.size(); ++k)
    EXPECT_LT(r.modal.residuals[k], 1e-6) << "mode " << k;  // ||K x - lambda M x|| / ||K x||
  std::vector<double> l;
  for (Eigen::Index k = 0; k < 5; ++k) l.push_back(Lambda(r.modal.frequencies_hz[k]));
  std::printf("S5 %-7s %2dx%2dx1 (%5d DOFs):", ToString(kind).c_str(), nc, nr, r.dofs);
  for (int k = 0; k < 5; ++k)
    std::printf(" %8.3f (%6.1f Hz, %-8s)", l[k], r.modal.frequencies_hz[k], ToString(r.types[k]).c_str());
  std::printf("\n");
  if (dofs) *dofs = r.dofs;
  return l;
}

TEST(TwistedPlateS5, ElementStudyAndRefinement) {
  // Reference solution: C3D20R refinement series (converged value = finest mesh, 30x30x1; the
  // 40x40x1 mesh of Hex20RRefinementLong changes it by < 0.3 %).
  std::vector<std::vector<double>> ref;
  for (int n : {10, 20, 30}) ref.push_back(Lambdas(FeElement::kHex20R, n, n));
  const std::vector<double>& converged = ref.back();
  for (int k = 0; k < 5; ++k) {
    const double d1 = std::abs(ref[1][k] - ref[0][k]), d2 = std::abs(ref[2][k] - ref[1][k]);
    std::printf("S5 C3D20R mode %d: change 10->20 %.4f, 20->30 %.4f\n", k + 1, d1, d2);
    // Convergence: the change shrinks under refinement (tolerance: strict) and 20x20 agrees with
    // 30x30 to 0.5 %.
    EXPECT_LT(d2, d1) << "mode " << k + 1;
    EXPECT_NEAR(ref[1][k], converged[k], 0.005 * converged[k]) << "mode " << k + 1;
  }

  const std::vector<double> hex8 = Lambdas(FeElement::kHex8, 10, 10);
  const std::vector<double> hex8i = Lambdas(FeElement::kHex8I, 10, 10);
  const std::vector<double> hex20 = Lambdas(FeElement::kHex20, 10, 10);
  const std::vector<double>& hex20r = ref[0];
  const std::vector<double> hex8i_20 = Lambdas(FeElement::kHex8I, 20, 20);
  const std::vector<double> hex20_20 = Lambdas(FeElement::kHex20, 20, 20);

  std::printf("S5 lambda table (10x10x1 unless noted; reference C3D20R 30x30x1)\n");
  std::printf("S5 mode   C3D8    C3D8I   C3D20   C3D20R | C3D8I 20x20  C3D20 20x20  C3D20R 20x20  C3D20R 30x30\n");
  for (int k = 0; k < 5; ++k) {
    std::printf("S5 %4d %7.3f %7.3f %7.3f %7.3f | %11.3f %12.3f %13.3f %13.3f\n", k + 1, hex8[k], hex8i[k], hex20[k],
                hex20r[k], hex8i_20[k], hex20_20[k], ref[1][k], converged[k]);
    RecordProperty("lambda" + std::to_string(k + 1),
                   "C3D8 " + std::to_string(hex8[k]) + ", C3D8I " + std::to_string(hex8i[k]) + ", C3D20 " +
                       std::to_string(hex20[k]) + ", C3D20R " + std::to_string(hex20r[k]) + ", converged " +
                       std::to_string(converged[k]));
  }
  // Reference: Young (2007) Fig. 7 -- C3D8 (full 2x2x2, one layer) shear-locks: lambda_1 more than
  // 10 % above the converged value.
  EXPECT_GT(hex8[0], 1.10 * converged[0]);
  for (int k = 0; k < 5; ++k) {
    // Reference: Fig. 7 -- C3D8I, C3D20, C3D20R agree; tolerance against the converged C3D20R on
    // the 10x10x1 mesh: 3 % for modes 1-3, 7 % for modes 4-5 (mode 4 = third bending has ~2.5
    // half-waves over 10 elements: C3D8I is +6.4 %, C3D20 +3.1 % there); 1.5 % for all modes on 20x20x1.
    const double tol10 = k < 3 ? 0.03 : 0.07;
    EXPECT_NEAR(hex8i[k], converged[k], tol10 * converged[k]) << "C3D8I mode " << k + 1;
    EXPECT_NEAR(hex20[k], converged[k], tol10 * converged[k]) << "C3D20 mode " << k + 1;
    EXPECT_NEAR(hex20r[k], converged[k], tol10 * converged[k]) << "C3D20R mode " << k + 1;
    EXPECT_NEAR(hex8i_20[k], converged[k], 0.015 * converged[k]) << "C3D8I 20x20 mode " << k + 1;
    EXPECT_NEAR(hex20_20[k], converged[k], 0.015 * converged[k]) << "C3D20 20x20 mode " << k + 1;
    // Refinement brings C3D8I and C3D20 closer to the reference, or within 0.3 % of it: C3D8I is
    // non-conforming and may converge from below (mode 1: +0.12 % on 10x10, -0.25 % on 20x20).
    const double floor = 0.003 * converged[k];
    EXPECT_LE(std::abs(hex8i_20[k] - converged[k]), std::max(std::abs(hex8i[k] - converged[k]), floor))
        << "C3D8I " << k + 1;
    EXPECT_LE(std::abs(hex20_20[k] - converged[k]), std::max(std::abs(hex20[k] - converged[k]), floor))
        << "C3D20 " << k + 1;
  }
}

// Long: the C3D20R series continued to 40x40x1 (34,200 DOFs) -- the 30x30x1 reference of the test
// above is within 0.3 % of it, and the changes keep shrinking.
TEST(TwistedPlateS5, Hex20RRefinementLong) {
  std::vector<std::vector<double>> ref;
  for (int n : {20, 30, 40}) ref.push_back(Lambdas(FeElement::kHex20R, n, n));
  for (int k = 0; k < 5; ++k) {
    const double d1 = std::abs(ref[1][k] - ref[0][k]), d2 = std::abs(ref[2][k] - ref[1][k]);
    std::printf("S5 C3D20R mode %d: lambda 20x20 %.4f, 30x30 %.4f, 40x40 %.4f (changes %.4f, %.4f)\n", k + 1, ref[0][k],
                ref[1][k], ref[2][k], d1, d2);
    EXPECT_LT(d2, d1) << "mode " << k + 1;  // convergence: strictly shrinking changes
    // Reference: 40x40x1; tolerance 0.3 % for the 30x30x1 reference used above.
    EXPECT_NEAR(ref[1][k], ref[2][k], 0.003 * ref[2][k]) << "mode " << k + 1;
  }
}

}  // namespace
}  // namespace hf

// docs/validation.md S3: cantilever elliptic hydrofoil in air (Young (2007) sect. 4.2, eq. 51). Geometry
// and material of studies/cases/elliptic_hydrofoil.yaml; one layer of C3D20R (+ C3D15 wedges at the
// sharp LE and TE), clamped root. The bending modes are picked by ClassifyMode (span +y, thickness
// +z), not by index: modes 3+ include twist and edgewise modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/verification/fem/fem_cases.hpp"

namespace hf {
namespace {

// Seed paper eq. 51 (Timoshenko beam of the elliptic section): bending modes 1 and 2 [Hz].
constexpr double kEq51[2] = {17.73, 111.06};

TEST(EllipticHydrofoilS3, BendingModesVsEq51AndRefinement) {
  const FoilSurface surface(test::EllipticHydrofoil());
  const IsotropicMaterial mat(72e9, 0.3, 2800);  // E [Pa], nu, rho [kg/m^3] (docs/validation.md S3)
  struct Mesh {
    int nc, nr;  // elements chordwise (= chordwise_panels / 2), spanwise (= spanwise_panels)
  };
  const std::vector<Mesh> meshes = {{10, 10}, {20, 20}, {30, 30}};
  std::vector<std::vector<double>> f;
  for (const Mesh& m : meshes) {
    // Default chordwise spacing of the case (cosine: clustered at the LE and TE).
    const SolidMesh mesh = test::MeshOf(surface, m.nc, m.nr, FeElement::kHex20R, Spacing::kCosine);
    const test::LabelledModes r = test::SolveLabelled(mesh, mat, 6);
    ASSERT_TRUE(r.modal.status.ok()) << r.modal.status.message;
    for (Eigen::Index k = 0; k < r.modal.residuals.size(); ++k)
      EXPECT_LT(r.modal.residuals[k], 1e-6) << "mode " << k;  // ||K x - lambda M x|| / ||K x||
    const std::vector<double> fb = r.Of(ModeType::kBending);
    ASSERT_GE(fb.size(), 2u) << m.nc << "x" << m.nr;
    f.push_back({fb[0], fb[1]});
    std::printf("S3 %2dx%2d C3D20R (%6d DOFs, %.2f s): modes", m.nc, m.nr, r.dofs, r.seconds);
    for (Eigen::Index k = 0; k < r.modal.frequencies_hz.size(); ++k)
      std::printf(" %.3f(%s)", r.modal.frequencies_hz[k], ToString(r.types[k]).c_str());
    std::printf("\n   bending 1 = %.3f Hz (eq. 51 %.2f, %+.2f %%), bending 2 = %.3f Hz (eq. 51 %.2f, %+.2f %%)\n",
                fb[0], kEq51[0], 100 * (fb[0] / kEq51[0] - 1), fb[1], kEq51[1], 100 * (fb[1] / kEq51[1] - 1));
  }
  // The case mesh 20 x 20 (chordwise_panels 40, spanwise_panels 20) and the finest mesh.
  for (int i : {1, 2})
    for (int k = 0; k < 2; ++k) {
      // Reference: eq. 51 (17.73 Hz, 111.06 Hz); tolerance 3 % (docs/validation.md S3; the clamped 3-D
      // solid is ~1.5-2 % stiffer than the beam).
      EXPECT_NEAR(f[i][k], kEq51[k], 0.03 * kEq51[k]) << "mesh " << i << " bending mode " << k + 1;
    }
  for (int k = 0; k < 2; ++k) {
    const double d1 = std::abs(f[1][k] - f[0][k]), d2 = std::abs(f[2][k] - f[1][k]);
    std::printf("S3 bending %d: change 10->20 %.4f Hz, 20->30 %.4f Hz (ratio %.2f)\n", k + 1, d1, d2, d2 / d1);
    // Convergence: the change between successive meshes shrinks (tolerance: strictly), and the two
    // finest meshes agree to 0.5 %.
    EXPECT_LT(d2, d1) << "bending mode " << k + 1;
    EXPECT_NEAR(f[2][k], f[1][k], 0.005 * f[2][k]) << "bending mode " << k + 1;
    // Monotone from above (conforming-like behaviour of the quadratic elements on this case).
    EXPECT_GE(f[0][k], f[1][k] - 1e-9);
    EXPECT_GE(f[1][k], f[2][k] - 1e-9);
  }
}

}  // namespace
}  // namespace hf

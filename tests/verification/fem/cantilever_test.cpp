// docs/validation.md S2: straight cantilever, rectangular section, C3D20R with 2 elements across the
// width and one layer through the thickness: static tip deflection vs Timoshenko beam theory and
// the first three bending frequencies vs Euler-Bernoulli, with refinement convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/static_solver.hpp"

namespace hf {
namespace {

constexpr double kE = 210e9, kNu = 0.3, kRho = 7850.0;

SolidMesh Beam(double L, double b, double h, int nx, int ny, int nz, FeElement kind = FeElement::kHex20R) {
  BoxMeshOptions o;
  o.length = L;
  o.width = b;
  o.height = h;
  o.nx = nx;
  o.ny = ny;
  o.nz = nz;
  o.type = ElementType::kHex20;
  o.element_kind = kind;
  return BuildBoxMesh(o);
}

// Tip deflection under a transverse tip load P (uniform shear traction on the end face x = L).
double TipDeflection(const SolidMesh& mesh, const Material& mat, double L, double b, double h, double P) {
  const Assembler as(mesh, mat);
  std::vector<FaceTraction> loads;
  for (int e = 0; e < as.num_elements(); ++e) {
    const auto X = as.ElementCoords(e);
    for (int face = 0; face < FaceCount(as.formulation(e)); ++face) {
      bool on_end = true;
      for (int a : FaceNodes(as.formulation(e), face)) on_end = on_end && std::abs(X(a, 0) - L) < 1e-9;
      if (on_end)
        loads.push_back({e, face, [=](const Eigen::Vector3d&, const Eigen::Vector3d&) {
                           return Eigen::Vector3d(0, 0, P / (b * h));
                         }});
    }
  }
  const Eigen::VectorXd f = as.FaceLoad(loads);
  EXPECT_NEAR(f.sum(), P, 1e-9 * P);  // total load = P (consistent face loads)
  const StaticResult r = SolveStatic(as.Stiffness(), f);
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_LT(r.relative_residual, 1e-8);
  const Eigen::VectorXd u = as.dofs().Expand(r.u);
  // Average w over the nodes of the end face.
  double w = 0;
  int count = 0;
  for (std::size_t a = 0; a < mesh.nodes.size(); ++a)
    if (std::abs(mesh.nodes[a].x() - L) < 1e-9) {
      w += u[3 * a + 2];
      ++count;
    }
  return w / count;
}

double TimoshenkoTip(double L, double b, double h, double P, double E, double nu) {
  const double I = b * h * h * h / 12.0, A = b * h, G = E / (2 * (1 + nu));
  const double kappa = 10.0 * (1 + nu) / (12.0 + 11.0 * nu);  // Cowper's rectangle shear coefficient
  return P * L * L * L / (3 * E * I) + P * L / (kappa * G * A);
}

TEST(CantileverS2, StaticTipDeflectionVsTimoshenko) {
  const double L = 1.0, h = 0.05, b = 0.1, P = 1000.0;  // L/h = 20
  struct Case {
    double nu;
    int nx, ny, nz;
    double tol;
  };
  // With nu = 0.3 the fully clamped root face suppresses the Poisson contraction, which stiffens
  // the 3-D solid by about 0.7 % against beam theory (converged value -0.72 % at 80x4x2); with
  // nu = 0 that effect vanishes and the element must match Timoshenko closely.
  for (const Case& c : {Case{0.3, 40, 4, 2, 0.01}, Case{0.0, 20, 2, 1, 0.002}}) {
    const IsotropicMaterial mat(kE, c.nu, kRho);
    const double reference = TimoshenkoTip(L, b, h, P, kE, c.nu);
    const double w = TipDeflection(Beam(L, b, h, c.nx, c.ny, c.nz), mat, L, b, h, P);
    const double err = (w - reference) / reference;
    std::printf("S2 static nu=%.1f %dx%dx%d: w_tip = %.6e m, Timoshenko = %.6e m, error %+.3f %%\n", c.nu, c.nx, c.ny,
                c.nz, w, reference, 100 * err);
    // Reference: Timoshenko tip deflection PL^3/(3EI) + PL/(kappa G A); tolerance 1 % (S2), 0.2 % for nu = 0.
    EXPECT_LT(std::abs(err), c.tol) << "nu = " << c.nu;
  }
}

// First three flapwise bending frequencies (mode labels from ClassifyMode).
std::vector<double> BendingFrequencies(const SolidMesh& mesh, const Material& mat, int count) {
  const Assembler as(mesh, mat);
  const ModalResult r = SolveModal(as.Stiffness(), as.Mass(), {.num_modes = 12});
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  std::vector<double> f;
  for (int k = 0; k < r.eigenvalues.size() && static_cast<int>(f.size()) < count; ++k) {
    EXPECT_LT(r.residuals[k], 1e-6) << "mode " << k;  // per-mode residual ||Kx - lambda M x|| / ||Kx||
    const Eigen::VectorXd u = as.dofs().Expand(r.modes.col(k));
    if (ClassifyMode(mesh, u, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()) == ModeType::kBending)
      f.push_back(r.frequencies_hz[k]);
  }
  return f;
}

TEST(CantileverS2, BendingFrequenciesVsEulerBernoulliAndConvergence) {
  // L/h = 50 keeps the shear and rotary-inertia corrections of mode 3 below ~0.4 %.
  const double L = 1.0, h = 0.02, b = 0.04;
  const IsotropicMaterial mat(kE, kNu, kRho);
  const double I = b * h * h * h / 12.0, A = b * h;
  const double beta_l[3] = {1.8751, 4.6941, 7.8548};
  std::vector<double> exact;
  for (double bl : beta_l) exact.push_back(bl * bl / (2 * std::numbers::pi * L * L) * std::sqrt(kE * I / (kRho * A)));
  std::vector<std::vector<double>> errors;
  for (int nx : {10, 20, 40}) {
    const std::vector<double> f = BendingFrequencies(Beam(L, b, h, nx, 2, 1), mat, 3);
    ASSERT_EQ(f.size(), 3u) << "nx = " << nx;
    std::vector<double> e;
    for (int k = 0; k < 3; ++k) {
      e.push_back((f[k] - exact[k]) / exact[k]);
      std::printf("S2 modal nx=%d: bending mode %d f = %.4f Hz, Euler-Bernoulli %.4f Hz, error %+.3f %%\n", nx, k + 1,
                  f[k], exact[k], 100 * e.back());
    }
    errors.push_back(e);
  }
  for (int k = 0; k < 3; ++k) {
    // Reference: Euler-Bernoulli beta_n L = 1.8751, 4.6941, 7.8548; tolerance 1 % (S2) on the finest mesh.
    EXPECT_LT(std::abs(errors[2][k]), 0.01) << "mode " << k + 1;
    // Refinement: the discretisation error of mode 3 does not grow (quadratic elements converge from above).
  }
  EXPECT_LE(std::abs(errors[2][2]), std::abs(errors[0][2]) + 1e-4);
  EXPECT_LE(std::abs(errors[1][2]), std::abs(errors[0][2]) + 1e-4);
}

}  // namespace
}  // namespace hf

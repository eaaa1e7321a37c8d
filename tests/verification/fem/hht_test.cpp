// docs/validation.md S7: HHT-alpha on a single-DOF oscillator (order 2, spectral radius, energy) and a
// small FE model (energy conservation for alpha = 0, extra diagonal terms).
#include "solver/fem/hht.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "solver/fem/assembler.hpp"
#include "tests/support/box_mesh.hpp"

namespace hf {
namespace {

SparseMatrix Scalar(double x) {
  SparseMatrix A(1, 1);
  A.insert(0, 0) = x;
  A.makeCompressed();
  return A;
}

// Free vibration d0 = 1, v0 = 0 of omega = 2 pi up to t = 1.125 (not at a peak of d, where the
// phase error would enter only quadratically): state error |d - cos wt| + |v/w + sin wt|.
double SdofError(double alpha, int steps) {
  const double omega = 2 * std::numbers::pi, t_end = 1.125;
  HhtIntegrator hht(Scalar(1.0), SparseMatrix(), Scalar(omega * omega), {.alpha = alpha, .dt = 1.0 / steps});
  EXPECT_TRUE(hht.Init(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)).ok());
  hht.Run([](double) { return Eigen::VectorXd::Zero(1); }, t_end);
  EXPECT_NEAR(hht.time(), t_end, 1e-9);
  return std::abs(hht.d()[0] - std::cos(omega * t_end)) + std::abs(hht.v()[0] / omega + std::sin(omega * t_end));
}

TEST(HhtS7, GlobalErrorOrderTwo) {
  for (double alpha : {0.0, -0.1, -1.0 / 3.0}) {
    const double e1 = SdofError(alpha, 200), e2 = SdofError(alpha, 400);
    const double order = std::log2(e1 / e2);
    std::printf("S7 alpha=%.4f: error(dt=1/200) = %.3e, error(dt=1/400) = %.3e, observed order %.3f\n", alpha, e1, e2,
                order);
    // Reference: second-order accuracy (docs/theory.md 8: 2.00, 1.99, 1.98); tolerance 2 +/- 0.1 (S7).
    EXPECT_NEAR(order, 2.0, 0.1) << "alpha = " << alpha;
  }
}

// Amplification matrix of the undamped SDOF in the state (d, v, a) from one step applied to the
// three unit states; spectral radius at omega dt -> infinity.
double SpectralRadius(double alpha, double omega_dt) {
  const double dt = 1.0, omega = omega_dt / dt;
  HhtIntegrator hht(Scalar(1.0), SparseMatrix(), Scalar(omega * omega), {.alpha = alpha, .dt = dt});
  EXPECT_TRUE(hht.Init(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)).ok());
  Eigen::Matrix3d A;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
    hht.SetState(Eigen::VectorXd::Constant(1, e[0]), Eigen::VectorXd::Constant(1, e[1]), Eigen::VectorXd::Constant(1, e[2]));
    hht.Step(Eigen::VectorXd::Zero(1));
    A.col(j) << hht.d()[0], hht.v()[0], hht.a()[0];
  }
  return Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues().cwiseAbs().maxCoeff();
}

// At alpha = -1/3 the limit eigenvalue is defective (double root), so the radius approaches its
// limit only like (omega dt)^-1/2 or so; omega dt = 1e8 is still well inside double precision.
constexpr double kLargeOmegaDt = 1e8;

TEST(HhtS7, HighFrequencySpectralRadius) {
  for (double alpha : {-0.05, -0.1, -1.0 / 3.0, 0.0}) {
    const double rho = SpectralRadius(alpha, kLargeOmegaDt), expect = (1 + alpha) / (1 - alpha);
    std::printf("S7 alpha=%.4f: rho(omega dt = %.0e) = %.6f, (1+alpha)/(1-alpha) = %.6f\n", alpha, kLargeOmegaDt, rho, expect);
    // Reference: rho_inf = (1 + alpha)/(1 - alpha) (0.9048, 0.8182, 0.5, 1); tolerance 1e-3 (S7).
    EXPECT_NEAR(rho, expect, 1e-3) << "alpha = " << alpha;
  }
  // Unconditional stability: rho <= 1 over omega dt (to round-off).
  for (double w : {0.1, 1.0, 3.0, 10.0, 100.0}) EXPECT_LE(SpectralRadius(-0.1, w), 1.0 + 1e-12);
}

TEST(HhtS7, EnergyConservedForAlphaZero) {
  // SDOF: trapezoidal rule conserves 1/2 m v^2 + 1/2 k d^2 exactly (linear, undamped).
  const double omega = 3.0;
  HhtIntegrator sdof(Scalar(2.0), SparseMatrix(), Scalar(2.0 * omega * omega), {.alpha = 0.0, .dt = 0.3});
  ASSERT_TRUE(sdof.Init(Eigen::VectorXd::Ones(1), Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Zero(1)).ok());
  const double e0 = sdof.Energy();
  sdof.Run([](double) { return Eigen::VectorXd::Zero(1); }, 300.0);
  EXPECT_NEAR(sdof.Energy() / e0, 1.0, 1e-11);  // Reference: exact conservation, round-off over 1000 steps

  // FE cantilever plate, random initial displacement, alpha = 0: energy constant; alpha < 0 dissipates.
  BoxMeshOptions o;
  o.length = 0.4;
  o.width = 0.2;
  o.height = 0.02;
  o.nx = 4;
  o.ny = 2;
  o.element_kind = FeElement::kHex20R;
  const SolidMesh mesh = BuildBoxMesh(o);
  const IsotropicMaterial mat(70e9, 0.33, 2700.0);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  const Eigen::VectorXd d0 = 1e-4 * Eigen::VectorXd::Random(K.rows());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(K.rows());
  for (double alpha : {0.0, -0.1}) {
    HhtIntegrator fe(M, SparseMatrix(), K, {.alpha = alpha, .dt = 1e-4});
    ASSERT_TRUE(fe.Init(d0, zero, zero).ok());
    const double e_start = fe.Energy();
    fe.Run([&](double) { return zero; }, 0.02);
    if (alpha == 0.0) {
      EXPECT_NEAR(fe.Energy() / e_start, 1.0, 1e-9);  // Reference: exact conservation (alpha = 0)
    } else {
      EXPECT_LT(fe.Energy(), 0.9 * e_start);  // high-frequency content is damped numerically
    }
  }
}

TEST(HhtS7, ForcedDampedSteadyStateAndExtraDiagonals) {
  // m = 1 (0.6 in M + 0.4 as extra diagonal), c = 2 zeta omega (all as extra diagonal), k = omega^2,
  // F = sin(Omega t). Steady amplitude |X| = 1 / sqrt((k - m Omega^2)^2 + (c Omega)^2).
  const double omega = 2 * std::numbers::pi, zeta = 0.1, Om = 0.8 * omega;
  HhtIntegrator hht(Scalar(0.6), SparseMatrix(), Scalar(omega * omega), {.alpha = -0.05, .dt = 1e-3},
                    Eigen::VectorXd::Constant(1, 0.4), Eigen::VectorXd::Constant(1, 2 * zeta * omega));
  ASSERT_TRUE(hht.Init(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1)).ok());
  double amp = 0;
  hht.Run([&](double t) { return Eigen::VectorXd::Constant(1, std::sin(Om * t)); }, 30.0,
          [&](double t, const Eigen::VectorXd& d, const Eigen::VectorXd&, const Eigen::VectorXd&) {
            if (t > 25.0) amp = std::max(amp, std::abs(d[0]));
          });
  const double exact = 1.0 / std::hypot(omega * omega - Om * Om, 2 * zeta * omega * Om);
  // Reference: exact steady-state amplitude; tolerance 0.5 % (transient decayed: e^{-zeta omega 25} ~ 1e-7).
  EXPECT_NEAR(amp / exact, 1.0, 5e-3);
  std::string why;
  EXPECT_FALSE((HhtOptions{.alpha = 0.2, .dt = 1e-3}).Validate(&why));
  EXPECT_NE(why.find("-1/3 <= alpha <= 0"), std::string::npos);
}

}  // namespace
}  // namespace hf

#include "solver/fem/material.hpp"

#include <cmath>

#include "parametrization/core/error.hpp"

namespace hf {

IsotropicMaterial::IsotropicMaterial(double youngs_modulus, double poisson_ratio, double density)
    : youngs_modulus_(youngs_modulus), poisson_ratio_(poisson_ratio), density_(density) {
  HF_INPUT_CHECK(std::isfinite(youngs_modulus) && youngs_modulus > 0.0, "youngs_modulus",
                 "Young's modulus E = " << youngs_modulus << " Pa; allowed range: E > 0");
  HF_INPUT_CHECK(std::isfinite(poisson_ratio) && poisson_ratio > -1.0 && poisson_ratio < 0.5,
                 "poisson_ratio",
                 "Poisson's ratio nu = " << poisson_ratio << "; allowed range: -1 < nu < 0.5");
  HF_INPUT_CHECK(std::isfinite(density) && density > 0.0, "density",
                 "density rho = " << density << " kg/m^3; allowed range: rho > 0");
  const double E = youngs_modulus, nu = poisson_ratio;
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  const double mu = E / (2.0 * (1.0 + nu));
  D_.setZero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) D_(i, j) = lambda;
    D_(i, i) = lambda + 2.0 * mu;
    D_(3 + i, 3 + i) = mu;
  }
}

}  // namespace hf

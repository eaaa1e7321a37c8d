/// \file quadrature.hpp
/// \brief Gauss-Legendre rules on [-1, 1] (used by the kernel tests as the reference integration
/// over flat and bilinear panels, and available for curved-panel source integration).
#pragma once

#include <vector>

namespace hf {

/// An n-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 2n - 1.
struct GaussRule {
  std::vector<double> x;  ///< abscissae, ascending
  std::vector<double> w;  ///< weights, sum 2
};

/// Gauss-Legendre rule by Newton iteration on P_n (three-term recurrence) from the Tricomi
/// initial guess cos(pi (i - 1/4)/(n + 1/2)); abscissae and weights to ~1e-15. Requires n >= 1.
GaussRule GaussLegendre(int n);

}  // namespace hf

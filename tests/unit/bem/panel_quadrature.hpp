/// \file panel_quadrature.hpp
/// \brief Test reference: tensor Gauss-Legendre integration of the source and dipole kernels over
/// the bilinear surface spanned by four corners (flat panels are a special case). Used by the
/// kernel tests (docs/validation.md H1) as the independent reference for the closed forms.
#pragma once

#include <array>

#include "parametrization/core/types.hpp"
#include "parametrization/core/quadrature.hpp"

namespace hf::test {

struct QuadratureInfluence {
  double source = 0.0;
  double dipole = 0.0;
  Vec3 grad_source = Vec3::Zero();
  Vec3 grad_dipole = Vec3::Zero();
};

/// Integrates 1/r, (P-q).N/r^3 and their P-gradients over x(u, v) = bilinear map of the corners,
/// (u, v) in [-1, 1]^2 with corner k at (-1,-1), (1,-1), (1,1), (-1,1); N dudv = x_u x x_v dudv
/// (the orientation of (x3 - x1) x (x4 - x2)).
inline QuadratureInfluence IntegrateBilinear(const std::array<Vec3, 4>& x, const Vec3& p, int n) {
  const GaussRule rule = GaussLegendre(n);
  QuadratureInfluence out;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double u = rule.x[a], v = rule.x[b], w = rule.w[a] * rule.w[b];
      const Vec3 q = 0.25 * ((1 - u) * (1 - v) * x[0] + (1 + u) * (1 - v) * x[1] +
                             (1 + u) * (1 + v) * x[2] + (1 - u) * (1 + v) * x[3]);
      const Vec3 xu = 0.25 * ((1 - v) * (x[1] - x[0]) + (1 + v) * (x[2] - x[3]));
      const Vec3 xv = 0.25 * ((1 - u) * (x[3] - x[0]) + (1 + u) * (x[2] - x[1]));
      const Vec3 nd = xu.cross(xv) * w;  // vector area element
      const double da = nd.norm();
      const Vec3 r = p - q;
      const double r1 = r.norm();
      const double r3 = r1 * r1 * r1, r5 = r3 * r1 * r1;
      out.source += da / r1;
      out.dipole += r.dot(nd) / r3;
      out.grad_source += -r * (da / r3);
      out.grad_dipole += nd / r3 - 3.0 * r * (r.dot(nd) / r5);
    }
  return out;
}

}  // namespace hf::test

#include "solver/bem/kernels.hpp"

#include <algorithm>
#include <cmath>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

/// van Oosterom-Strackee solid angle from the corner vectors R = vertex - P and their norms.
inline double SolidAngleR(const Vec3& ra, const Vec3& rb, const Vec3& rc, double na, double nb,
                          double nc) {
  const double num = ra.dot(rb.cross(rc));
  const double den = na * nb * nc + ra.dot(rb) * nc + ra.dot(rc) * nb + rb.dot(rc) * na;
  return 2.0 * std::atan2(num, den);
}

/// Edge integral L = int_edge dl / r = ln[(ra + rb + d)/(ra + rb - d)], clamped on the edge itself.
inline double EdgeLog(double ra, double rb, double d) {
  const double s = ra + rb;
  const double den = std::max(s - d, 1e-300 + 1e-15 * d);
  return std::log((s + d) / den);
}

/// Vortex-ring term of edge (a -> b) for grad_P D with Ra = xa - P, Rb = xb - P:
/// (Rb x Ra)(|Ra| + |Rb|) / (|Ra||Rb|(|Ra||Rb| + Ra.Rb)).
inline Vec3 RingEdge(const Vec3& ra, const Vec3& rb, double na, double nb) {
  const double prod = na * nb;
  const double den = prod * (prod + ra.dot(rb));
  if (!(den > 1e-300)) return Vec3::Zero();  // P on the edge line segment or collapsed edge
  return rb.cross(ra) * ((na + nb) / den);
}

struct Corners {
  std::array<Vec3, 4> r;   // vertex - P, local frame
  std::array<double, 4> n; // norms
};

inline Corners CornerVectors(const std::array<Vec3, 4>& local, const Vec3& pl) {
  Corners c;
  for (int k = 0; k < 4; ++k) {
    c.r[k] = local[k] - pl;
    c.n[k] = c.r[k].norm();
  }
  return c;
}

/// Numerator and denominator of the van Oosterom-Strackee half angle, Omega = 2 atan2(num, den).
inline void HalfAngleTerms(const Vec3& ra, const Vec3& rb, const Vec3& rc, double na, double nb, double nc,
                           double* num, double* den) {
  *num = ra.dot(rb.cross(rc));
  *den = na * nb * nc + ra.dot(rb) * nc + ra.dot(rc) * nb + rb.dot(rc) * na;
}

/// -[Omega(1,2,3) + Omega(1,3,4)]. When both denominators are positive (each half angle in
/// (-pi/2, pi/2), i.e. each triangle subtends less than pi: every point but the closest ones) the
/// two half angles are added with one atan2 as the arguments of (den1 + i num1)(den2 + i num2),
/// whose sum then stays in (-pi, pi) (no branch change); otherwise two atan2 as before, so the
/// value is the two-triangle one everywhere (incl. the +-4 pi cases of docs/theory.md 1.2).
inline double QuadDipole(const Corners& c) {
  double n1, d1, n2, d2;
  HalfAngleTerms(c.r[0], c.r[1], c.r[2], c.n[0], c.n[1], c.n[2], &n1, &d1);
  HalfAngleTerms(c.r[0], c.r[2], c.r[3], c.n[0], c.n[2], c.n[3], &n2, &d2);
  if (d1 > 0.0 && d2 > 0.0) return -2.0 * std::atan2(n1 * d2 + n2 * d1, d1 * d2 - n1 * n2);
  return -2.0 * (std::atan2(n1, d1) + std::atan2(n2, d2));
}

inline Vec3 RingGradient(const Corners& c) {
  Vec3 g = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) & 3;
    g += RingEdge(c.r[k], c.r[k1], c.n[k], c.n[k1]);
  }
  return g;
}

/// Exact closed forms, local frame. `pl` = field point in the local frame. Outputs local.
void ExactLocal(const PanelGeometry& g, const Vec3& pl, bool grads, PanelInfluenceResult& out,
                bool self) {
  const Corners t = CornerVectors(g.local, pl);  // true corners
  double d_true = QuadDipole(t);
  if (self) d_true = std::remainder(d_true, kTwoPi);  // principal value (docs/theory.md 1.3)
  Corners f;                                          // flat projection
  double d_flat = 0.0;
  if (g.flat) {
    f = t;
    d_flat = self ? 0.0 : d_true;
  } else {
    for (int k = 0; k < 4; ++k) {
      f.r[k] = Vec3(g.local[k].x() - pl.x(), g.local[k].y() - pl.y(), -pl.z());
      f.n[k] = f.r[k].norm();
    }
    d_flat = self ? 0.0 : QuadDipole(f);
  }
  double s = 0.0, gx = 0.0, gy = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double dk = g.edge_length[k];
    if (dk <= 0.0) continue;  // collapsed edge
    const int k1 = (k + 1) & 3;
    const double l = EdgeLog(f.n[k], f.n[k1], dk);
    const double delta = f.r[k].x() * g.nu_x[k] + f.r[k].y() * g.nu_y[k];
    s += delta * l;
    gx -= l * g.nu_x[k];
    gy -= l * g.nu_y[k];
  }
  out.source = s - pl.z() * d_flat;
  out.dipole = d_true;
  if (grads) {
    // Fluid-side limit for the own panel: dS/dn = -D_flat -> -2 pi (docs/theory.md 1.5).
    out.grad_source = Vec3(gx, gy, self ? -kTwoPi : -d_flat);
    out.grad_dipole = RingGradient(t);
  }
}

void MonopoleLocal(const PanelGeometry& g, double X, double Y, double Z, bool grads,
                   PanelInfluenceResult& out) {
  const double r2 = X * X + Y * Y + Z * Z;
  const double ir = 1.0 / std::sqrt(r2);
  const double ir3 = ir * ir * ir;
  out.source = g.area * ir;
  out.dipole = g.area * Z * ir3;
  if (grads) {
    const Vec3 R(X, Y, Z);
    out.grad_source = -g.area * ir3 * R;
    const double ir5 = ir3 * ir * ir;
    out.grad_dipole = g.area * (Vec3(0.0, 0.0, ir3) - 3.0 * Z * ir5 * R);
  }
}

void SecondMomentLocal(const PanelGeometry& g, double X, double Y, double Z, bool grads,
                       PanelInfluenceResult& out) {
  MonopoleLocal(g, X, Y, Z, grads, out);
  const double r2 = X * X + Y * Y + Z * Z;
  const double ir2 = 1.0 / r2;
  const double ir = std::sqrt(ir2);
  const double ir3 = ir * ir2, ir5 = ir3 * ir2, ir7 = ir5 * ir2;
  const double irx = g.ixx * X + g.ixy * Y, iry = g.ixy * X + g.iyy * Y;  // I R (I n = 0)
  const double q = X * irx + Y * iry;                                      // R^T I R
  const double tr = g.ixx + g.iyy;                                         // tr I
  out.source += 1.5 * q * ir5 - 0.5 * tr * ir3;
  const double bracket = 5.0 * q * ir7 - tr * ir5;
  out.dipole += 1.5 * Z * bracket;
  if (grads) {
    const Vec3 R(X, Y, Z);
    const Vec3 ir_vec(irx, iry, 0.0);
    out.grad_source += 3.0 * ir5 * ir_vec + (-7.5 * q * ir7 + 1.5 * tr * ir5) * R;
    const double ir9 = ir7 * ir2;
    out.grad_dipole += 1.5 * bracket * Vec3::UnitZ() +
                       1.5 * Z * (10.0 * ir7 * ir_vec + (-35.0 * q * ir9 + 5.0 * tr * ir7) * R);
  }
}

inline Vec3 ToLocal(const PanelGeometry& g, const Vec3& v) {
  return Vec3(g.e1.dot(v), g.e2.dot(v), g.normal.dot(v));
}
inline Vec3 ToGlobal(const PanelGeometry& g, const Vec3& v) {
  return v.x() * g.e1 + v.y() * g.e2 + v.z() * g.normal;
}

}  // namespace

PanelGeometry MakePanelGeometry(const std::array<Vec3, 4>& corners) {
  PanelGeometry g;
  g.corners = corners;
  const Vec3 a = corners[2] - corners[0];
  const Vec3 b = corners[3] - corners[1];
  const Vec3 axb = a.cross(b);
  const double two_area = axb.norm();
  g.diagonal = std::max(a.norm(), b.norm());
  HF_VERIFY(two_area > 1e-14 * g.diagonal * g.diagonal && g.diagonal > 0.0,
            "panel with zero area (|(x3 - x1) x (x4 - x2)| = " << two_area << ")");
  g.area = 0.5 * two_area;
  g.normal = axb / two_area;
  g.e1 = a.normalized();
  g.e2 = g.normal.cross(g.e1);
  g.center = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  for (int k = 0; k < 4; ++k) {
    g.local[k] = ToLocal(g, corners[k] - g.center);
    g.twist = std::max(g.twist, std::abs(g.local[k].z()));
  }
  g.flat = g.twist <= 1e-12 * g.diagonal;
  if (g.flat)
    for (auto& c : g.local) c.z() = 0.0;
  // Edges of the projected panel.
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) & 3;
    const double dx = g.local[k1].x() - g.local[k].x();
    const double dy = g.local[k1].y() - g.local[k].y();
    const double d = std::hypot(dx, dy);
    if (d <= 1e-12 * g.diagonal) {
      g.edge_length[k] = 0.0;
      continue;
    }
    g.edge_length[k] = d;
    g.nu_x[k] = dy / d;
    g.nu_y[k] = -dx / d;
  }
  // Area centroid and second moments of the projected polygon (Green's theorem, exact).
  double a2 = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) & 3;
    const double x0 = g.local[k].x(), y0 = g.local[k].y();
    const double x1 = g.local[k1].x(), y1 = g.local[k1].y();
    const double c = x0 * y1 - x1 * y0;
    a2 += c;
    sx += (x0 + x1) * c;
    sy += (y0 + y1) * c;
    sxx += (x0 * x0 + x0 * x1 + x1 * x1) * c;
    syy += (y0 * y0 + y0 * y1 + y1 * y1) * c;
    sxy += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * c;
  }
  const double area_poly = 0.5 * a2;
  g.cx = sx / (6.0 * area_poly);
  g.cy = sy / (6.0 * area_poly);
  g.ixx = sxx / 12.0 - area_poly * g.cx * g.cx;
  g.iyy = syy / 12.0 - area_poly * g.cy * g.cy;
  g.ixy = sxy / 24.0 - area_poly * g.cx * g.cy;
  g.area_centroid = g.center + g.cx * g.e1 + g.cy * g.e2;
  return g;
}

PanelInfluenceResult PanelInfluence(const PanelGeometry& g, const Vec3& p, bool want_gradients,
                                    KernelMethod method) {
  const Vec3 pl = ToLocal(g, p - g.center);
  const double X = pl.x() - g.cx, Y = pl.y() - g.cy, Z = pl.z();
  if (method == KernelMethod::kAuto) {
    const double r2 = (X * X + Y * Y + Z * Z) / (g.diagonal * g.diagonal);
    method = r2 < kExactBelowDiagonals * kExactBelowDiagonals ? KernelMethod::kExact
             : r2 < kSecondMomentBelowDiagonals * kSecondMomentBelowDiagonals
                 ? KernelMethod::kSecondMoment
                 : KernelMethod::kMonopole;
  }
  PanelInfluenceResult out;
  switch (method) {
    case KernelMethod::kExact:
    case KernelMethod::kAuto:
      ExactLocal(g, pl, want_gradients, out, false);
      break;
    case KernelMethod::kSecondMoment:
      SecondMomentLocal(g, X, Y, Z, want_gradients, out);
      break;
    case KernelMethod::kMonopole:
      MonopoleLocal(g, X, Y, Z, want_gradients, out);
      break;
  }
  if (want_gradients) {
    out.grad_source = ToGlobal(g, out.grad_source);
    out.grad_dipole = ToGlobal(g, out.grad_dipole);
  }
  return out;
}

PanelInfluenceResult PanelSelfInfluence(const PanelGeometry& g, bool want_gradients) {
  PanelInfluenceResult out;
  ExactLocal(g, Vec3::Zero(), want_gradients, out, true);
  if (want_gradients) {
    out.grad_source = ToGlobal(g, out.grad_source);
    out.grad_dipole = ToGlobal(g, out.grad_dipole);
  }
  return out;
}

double PanelDipole(const PanelGeometry& g, const Vec3& p) {
  Corners c;
  for (int k = 0; k < 4; ++k) {
    c.r[k] = g.corners[k] - p;
    c.n[k] = c.r[k].norm();
  }
  return QuadDipole(c);
}

double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p) {
  const Vec3 ra = a - p, rb = b - p, rc = c - p;
  return SolidAngleR(ra, rb, rc, ra.norm(), rb.norm(), rc.norm());
}

double DipoleOtherDiagonal(const PanelGeometry& g, const Vec3& p) {
  const auto& x = g.corners;
  return -(TriangleSolidAngle(x[0], x[1], x[3], p) + TriangleSolidAngle(x[1], x[2], x[3], p));
}

}  // namespace hf

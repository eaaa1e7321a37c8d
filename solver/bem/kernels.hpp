/// \file kernels.hpp
/// \brief Influence kernels of a constant-strength source and normal dipole on one quadrilateral
/// panel (docs/theory.md 1.1-1.4): potentials and their gradients with respect to the field point.
/// These are the panel integrals of G and dG/dn_q in the paper's eq. 13 (Young 2007), on flat or
/// twisted quadrilaterals rather than the hyperboloidal panels of the paper (sect. 2.5.5).
///
/// Conventions (docs/theory.md section 0):
/// - G = 1/r, r = |P - q| (the paper's G = 1/R), no 1/(4 pi) inside the coefficients.
/// - Source potential  \f$S(P) = \int\int 1/r \, dS > 0\f$ [m].
/// - Dipole potential  \f$D(P) = \int\int \partial_{n_q}(1/r)\,dS = \int\int (P-q)\cdot n / r^3\,dS\f$
///   [-], the solid angle subtended by the panel, positive when P lies on the side n points to.
/// - Corners x1..x4 counter-clockwise seen from the fluid, so that
///   n = (x3 - x1) x (x4 - x2) / |...| points into the fluid. One collapsed edge (a repeated node,
///   i.e. a triangle) is allowed.
///
/// Methods:
/// - exact (near field): the dipole is the van Oosterom-Strackee solid angle of the two triangles
///   (1,2,3) + (1,3,4) of the *true* corners, so a twisted (non-planar) panel is handled exactly
///   (a constant dipole depends only on the boundary, docs/theory.md 1.2); its gradient is the
///   vortex-ring (Biot-Savart) sum over the four straight edges, also exact for twisted panels.
///   The source and its gradient are the closed forms of docs/theory.md 1.1 on the flat
///   projection of the panel onto its mean plane (normal = diagonal cross product, through the
///   corner average); for a twisted panel this is an O(twist) approximation (docs/theory.md 1.2,
///   option (a)).
/// - second moment (R >= 3 d in kAuto): S and D expanded to second order about the area centroid with
///   the flat panel's second-moment tensor; the gradients are the exact derivatives of these
///   expansions (so the finite-difference consistency also holds in the far field).
/// - monopole / point dipole (KernelMethod::kMonopole only; kAuto no longer switches to it): S = A/R, D = A R.n/R^3 and their exact derivatives.
///   Here d = the longer panel diagonal and R = |P - c_A| with c_A the area centroid
///   (docs/theory.md 1.4 recommendation; worst-case errors ~2.5e-4 at the first switch and ~1e-3
///   at the second, relative to A/R and A/R^2 respectively).
///
/// Sources: Hess & Smith (1967); van Oosterom & Strackee (1983), IEEE Trans. Biomed. Eng. 30(2);
/// Newman (1986), J. Eng. Math. 20; Katz & Plotkin (2001) ch. 10; expansions derived in
/// docs/theory.md 1.4.
#pragma once

#include <array>
#include <limits>

#include "parametrization/core/types.hpp"

namespace hf {

/// Switch distances of the automatic kernel, in units of the panel's longer diagonal d.
inline constexpr double kExactBelowDiagonals = 3.0;         ///< R < 3 d: exact closed forms
/// 3 d <= R: second moment everywhere (the monopole switch at 8 d cost ~1e-3 in propeller
/// influence sums, too much for the steady propeller solver, so it is no longer used).
inline constexpr double kSecondMomentBelowDiagonals = std::numeric_limits<double>::infinity();

/// Which formula PanelInfluence uses.
enum class KernelMethod {
  kAuto,          ///< by distance: exact / second moment / monopole (thresholds above)
  kExact,         ///< closed forms at any distance
  kSecondMoment,  ///< second-moment expansion at any distance (far field only)
  kMonopole,      ///< point source / point dipole at any distance (far field only)
};

/// Per-panel data precomputed once (frame, projected corners, edges, area, moments).
/// All "local" quantities are in the panel frame {e1, e2, e3 = n} with origin at `center`.
struct PanelGeometry {
  Vec3 center = Vec3::Zero();      ///< corner average (control point, on the bilinear surface) [m]
  Vec3 e1 = Vec3::UnitX();         ///< in-plane unit vector along the diagonal x3 - x1
  Vec3 e2 = Vec3::UnitY();         ///< e3 x e1
  Vec3 normal = Vec3::UnitZ();     ///< e3: (x3 - x1) x (x4 - x2) / |...|, into the fluid
  std::array<Vec3, 4> corners{};   ///< true corners, global [m]
  std::array<Vec3, 4> local{};     ///< true corners in the local frame (z = out-of-plane offset)
  std::array<double, 4> edge_length{};  ///< d_k = |xi_{k+1} - xi_k| of the projected edge k [m]
  std::array<double, 4> nu_x{};    ///< outward in-plane normal of projected edge k, e1 component
  std::array<double, 4> nu_y{};    ///< ... e2 component
  double area = 0.0;               ///< |(x3 - x1) x (x4 - x2)| / 2 = projected area [m^2]
  double diagonal = 0.0;           ///< max(|x3 - x1|, |x4 - x2|) [m]
  Vec3 area_centroid = Vec3::Zero();  ///< centroid of the projected panel, global [m]
  double cx = 0.0, cy = 0.0;       ///< area centroid in the local frame [m]
  double ixx = 0.0, ixy = 0.0, iyy = 0.0;  ///< second moments about c_A, local axes [m^4]
  double twist = 0.0;              ///< max |z| of the true corners off the mean plane [m]
  bool flat = true;                ///< twist <= 1e-12 d: true and projected corners coincide
};

/// Builds the panel data from its four corners (a collapsed edge repeats a corner).
/// Throws hf::Error when the panel has (numerically) zero area.
PanelGeometry MakePanelGeometry(const std::array<Vec3, 4>& corners);

/// Source and dipole potentials of a unit-strength panel at a field point, and optionally their
/// gradients with respect to the field point P.
struct PanelInfluenceResult {
  double source = 0.0;              ///< S [m]
  double dipole = 0.0;              ///< D [-]
  Vec3 grad_source = Vec3::Zero();  ///< grad_P S [-]
  Vec3 grad_dipole = Vec3::Zero();  ///< grad_P D [1/m]
};

/// S, D (and gradients when `want_gradients`) at field point `p` [m].
/// P must not lie on the panel itself (use PanelSelfInfluence for the own control point) nor on
/// one of its edges (the edge logarithm is singular there; it is clamped to a large finite value).
PanelInfluenceResult PanelInfluence(const PanelGeometry& panel, const Vec3& p, bool want_gradients,
                                    KernelMethod method = KernelMethod::kAuto);

/// Exact dipole potential D alone (the two-triangle solid angle of the true corners, as in
/// PanelInfluence's exact branch, computed in global axes), e.g. for wake panels whose source is
/// never needed. P must not lie on the panel.
double PanelDipole(const PanelGeometry& panel, const Vec3& p);

/// Self influence at the panel's own control point `center` (docs/theory.md 1.3):
/// - source: closed form with z = 0 on the flat projection (S is continuous across the panel);
/// - dipole: the principal value (0 for a flat panel; small for a twisted one), i.e. the
///   fluid-side limit minus 2 pi. The solver carries the 2 pi explicitly. Computed as the
///   triangle solid angle at the centre reduced modulo 2 pi (the centre lies off the two triangles
///   of a twisted panel, where the triangle value equals the bilinear-surface value +- 2 pi);
/// - grad source: fluid-side limit, tangential closed form minus 2 pi n (dS/dn = -D -> -2 pi);
/// - grad dipole: vortex-ring value at the centre (continuous through the panel).
PanelInfluenceResult PanelSelfInfluence(const PanelGeometry& panel, bool want_gradients);

/// Solid angle of the triangle (a, b, c) seen from p (van Oosterom & Strackee 1983):
/// Omega = 2 atan2(R_a.(R_b x R_c), |R_a||R_b||R_c| + (R_a.R_b)|R_c| + (R_a.R_c)|R_b| +
/// (R_b.R_c)|R_a|), R = vertex - p. Negative when p is on the side of (b - a) x (c - a).
double TriangleSolidAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p);

/// Dipole potential of the panel with the corners split along the other diagonal,
/// -[Omega(1,2,4) + Omega(2,3,4)] (used by the tests; equals D away from the panel).
double DipoleOtherDiagonal(const PanelGeometry& panel, const Vec3& p);

}  // namespace hf

/// \file surface_velocity.hpp
/// \brief Total surface velocity q = V_in + grad phi (the rigid-blade velocity of paper eq. 7) on
/// the key blade from the panel potentials, by differentiation along the (non-orthogonal) panel
/// grid lines (docs/theory.md 2.6; never from the hypersingular on-surface derivative of the
/// integral equation).
///
/// On key-blade surface panel (k, j) with unit chordwise tangent s (ring direction, k increasing:
/// face TE -> LE -> back TE) and unit spanwise tangent v (j increasing) of the panel itself
/// (Panel::tangent_chord / tangent_span: mid-edge to mid-edge, in the panel plane) and
/// cos(theta) = s.v:
///   dphi/ds, dphi/dv = slope at the panel of the quadratic through three consecutive panel values
///   along the grid line (2nd order; one-sided at the TE ends of the ring and at the root and tip
///   strips; linear when a line has only two panels), the abscissa being the surface arclength
///   between control points: |c_a - m| + |m - c_b| with m the midpoint of the shared edge. The
///   ring runs continuously around the leading edge (face and back share the LE node), so the
///   differences straddle the LE with the arclength around the section (docs/theory.md 2.6; the
///   straight chord between the two LE control points is ~40 % shorter at 20 panels per side).
///   q_s = V_in.s + dphi/ds, q_v = V_in.v + dphi/dv, and [D]
///   \f[ q_t = \frac{(q_s - \cos\theta\,q_v)\,s + (q_v - \cos\theta\,q_s)\,v}{\sin^2\theta}. \f]
///   (s and v must lie in the panel plane: dotting V_in with a tangent that has a normal component
///   adds (V_in.n)(t.n) to q_s, large at the LE where V_in.n ~ |V_in|.)
/// The normal component of the total velocity vanishes by the boundary condition sigma = -V_in.n
/// (paper eq. 16), so q = q_t. Caps and hub panels (not on the grid) get the tangential part of
/// V_in only (no perturbation velocity); the force integration leaves the caps out (forces.hpp).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "solver/bem/propeller_influence.hpp"

namespace hf {

/// Slope at x_t of the quadratic through (x0, f0), (x1, f1), (x2, f2) (distinct abscissae).
double QuadraticSlope(double x0, double x1, double x2, double f0, double f1, double f2, double x_t);

/// Total velocity q [m/s] (relative to the blade) at every unknown of `layout`.
/// \param phi perturbation potential per unknown [m^2/s]
/// \param v_in inflow velocity V_in at the collocation points [m/s]
/// Returns kNumericalError for a degenerate grid (sin(theta) ~ 0 or coincident control points).
Status SurfaceVelocity(const PanelMesh& mesh, const KeyBladeLayout& layout,
                       const Eigen::VectorXd& phi, const std::vector<Vec3>& v_in,
                       std::vector<Vec3>* q);

}  // namespace hf

/// \file deformed_mesh.hpp
/// \brief The BEM panel mesh of an elastically deformed propeller (or foil), and the nose-tail
/// pitch of a blade section measured on a panel mesh (static hydroelastic iteration).
///
/// Node layout relied on (panel_mesh.hpp, panel_mesher.cpp):
/// - blade b's nodes are ids [b K (MR + 1), (b + 1) K (MR + 1)), the key blade's nodes turned by
///   +2 pi b / Z about +x (RotateToBlade: y towards z);
/// - the hub (optional) shares the blade root nodes by id (its sector edges c = 0 and c = nh are
///   blade root nodes), and adds its own nodes after the blade nodes;
/// - the wake of blade b, strip row j (the helix starting at TE node BladeNode(0, j, b)) is the TE
///   node itself (age a = 0) followed by NW nodes of its own; wake panel (b, strip j, age a) has
///   corners {w(j, a), w(j, a + 1), w(j + 1, a + 1), w(j + 1, a)}.
/// The solid mesh's nodes [0, bem_nodes) are the key blade's panel nodes (solid_mesh.hpp), so a FE
/// displacement of those nodes is the key-blade displacement used here.
#pragma once

#include <vector>

#include "parametrization/core/types.hpp"
#include "parametrization/meshing/panel_mesh.hpp"

namespace hf {

/// Panel mesh of the deformed blades: a copy of `mesh` with
/// - blade b's node n moved by R_b u_n, where u_n = key_blade_displacement[n] (the displacement of
///   key-blade node n, n = 0 .. nodes_per_blade - 1) [m] and R_b the rotation by +2 pi b / Z about
///   +x (all blades deform alike: steady, circumferentially uniform loading);
/// - hub nodes of their own left in place (the hub is rigid; the root nodes it shares with the
///   blades are blade nodes, clamped in the FE model, so they move with the blade - by zero);
/// - every wake node of strip row j of blade b translated by the displacement of its TE node
///   (the wake sheet keeps its shape and stays attached to the deformed TE; docs/theory.md 2.4);
/// - centroids, normals, tangents and areas of all panels recomputed (UpdatePanelGeometry).
/// Foils (`is_propeller` false) have one blade and no rotation; a wake, if any, is translated in
/// the same way. Throws hf::InputError when key_blade_displacement.size() != nodes_per_blade, an
/// entry is not finite, or a foil mesh has more than one blade.
PanelMesh DeformPanelMesh(const PanelMesh& mesh, const std::vector<Vec3>& key_blade_displacement,
                          bool is_propeller);

/// Nose-tail line of one blade section, measured on a (possibly deformed) propeller panel mesh.
///
/// le and te are the nose (chord station 0) and tail (station N) points of the section at radius
/// r = r/R * R. The pitch is that of the helix through le and te about the shaft axis:
///   P = 2 pi (te.x - le.x) / (theta_te - theta_le),   tan(phi) = P / (2 pi r),
/// theta = atan2(z, y), so phi = atan2(dx, r dtheta) is the angle of the nose-tail line on the
/// developed cylinder of radius r relative to the propeller plane, positive with the TE downstream
/// of the LE (x) and at larger theta (the blade turns towards -theta): the convention of
/// blade_geometry.hpp, where phi = atan(P / (2 pi r)) on the undeformed blade.
struct SectionPitch {
  double r_over_R = 0.0;         ///< section radius r/R of the measurement
  double pitch_angle_rad = 0.0;  ///< phi = atan2(dx, r dtheta) [rad] (see above)
  double pitch_over_D = 0.0;     ///< P/D = pi (r/R) tan(phi)
  double chord = 0.0;            ///< developed nose-tail length sqrt(dx^2 + (r dtheta)^2) [m]
  Vec3 le = Vec3::Zero();        ///< nose point [m]
  Vec3 te = Vec3::Zero();        ///< tail point [m]
  /// Angle [rad] of the straight chord te - le against the plane (e_theta, e_r), i.e.
  /// atan2((te - le).e_x, (te - le).e_theta) with e_theta = (0, -sin t, cos t) at the angle t of
  /// (le + te)/2. It exceeds pitch_angle_rad on a helical section (the straight chord cuts the
  /// cylinder: tan = tan(phi) h / sin(h), h = dtheta/2; +1.37 deg at 0.7R of DTMB 4119), but a rigid
  /// rotation of the section by dphi about the radial line through its mid-chord point changes it
  /// by exactly dphi, while it changes pitch_angle_rad by about
  /// dphi (sin(h)/h + tan^2(phi) cos(h)) / (1 + tan^2(phi)) (0.92 dphi there).
  double chord_line_angle_rad = 0.0;
};

/// Measures the nose-tail pitch of blade `blade`'s section at r/R on `mesh` (a propeller mesh).
///
/// Eulerian section: for each spanwise node row j the LE node (ring index RingIndex(kFace, 0); the
/// mid-point of the face and back station-0 nodes on a blunt LE) and TE node (station N; ring 0 on
/// a closed TE) are taken; the LE point at radius r is interpolated linearly in r between the two
/// rows whose LE radii rho = sqrt(y^2 + z^2) bracket r (rows ordered by increasing radius), and the
/// TE point likewise on the TE radii. The interpolation is done on the cylindrical coordinates
/// (x, rho, theta) of the two row points, so the interpolated point lies on the cylinder of radius
/// r (a straight Cartesian blend would cut inside it). At a node row this is exact (to round-off);
/// between rows the LE and TE lines are replaced by their chords in (x, theta) versus r, a second
/// order error: on DTMB 4119, about 0.03 t (1 - t) (dr/R)^2 rad for row spacing dr/R and weight t
/// (1.1e-5 rad at 0.7R on the 40 x 20 mesh; 3.1e-4 rad with a Cartesian blend). Measure at a node
/// row where possible. `radius_R` is R [m], `diameter` is D = 2R [m] (checked).
/// Throws hf::InputError when r/R lies outside the mesh's radial range (the rows' LE and TE radii,
/// to 1e-12 R), R or D is not positive or inconsistent, `blade` is out of range, or the row radii
/// do not increase along the span (a folded mesh).
SectionPitch MeasureSectionPitch(const PanelMesh& mesh, double radius_R, double diameter,
                                 double r_over_R, int blade = 0);

/// Material-section variant: the rows and interpolation weights are found on `reference` (the
/// undeformed mesh, same topology), and the LE and TE points are taken with those weights from
/// `mesh` (the deformed one). It measures the deformed position of the material section that was at
/// r/R before the deformation (what "the pitch change of the 0.7R section" means in an FE
/// post-processing), where the first overload measures the section the deformed blade has at the
/// radius r. The two differ by the radial displacement times the radial pitch gradient. Throws as
/// above, and hf::InputError when the two meshes differ in topology.
SectionPitch MeasureSectionPitch(const PanelMesh& mesh, const PanelMesh& reference, double radius_R,
                                 double diameter, double r_over_R, int blade = 0);

}  // namespace hf

/// \file body_meshes.hpp
/// \brief Panel meshes of closed validation bodies (sphere, ellipsoid, prolate spheroid) for the
/// closed-body BEM tests (docs/validation.md H2-H4). Straight-edged quadrilaterals whose nodes lie
/// on the exact surface; shared nodes (watertight); normals into the fluid (outward), corners
/// counter-clockwise seen from outside. Panel kind is left at its default (kBlade); the strip and
/// chord_index fields hold the panel's grid indices.
#pragma once

#include "parametrization/meshing/panel_mesh.hpp"

namespace hf {

/// How the cube faces are mapped onto the sphere.
enum class CubeSphereMapping {
  kEquidistant,  ///< uniform grid on each cube face, projected radially
  kEquiangular,  ///< uniform in angle on each face (x = tan(pi/4 u)), more uniform panel sizes
};

/// Cube-sphere of radius `radius` [m] with n x n panels on each of the 6 faces (6 n^2 panels,
/// 6 n^2 + 2 nodes). Requires n >= 1, radius > 0 (hf::InputError otherwise).
PanelMesh MakeCubeSphereMesh(double radius, int n,
                             CubeSphereMapping mapping = CubeSphereMapping::kEquiangular);

/// Hemisphere y >= 0 of radius `radius` [m], open at the plane y = 0 (no panels on it): the
/// panels of MakeCubeSphereMesh(radius, n, mapping) with y >= 0, i.e. the whole +y face and the
/// upper halves of the four side faces, 3 n^2 panels and 3 n^2 + 2 n + 1 nodes (Euler V - E + F
/// = 1 for a disc). The 4 n boundary nodes lie exactly in y = 0 (the lattice midline maps to
/// tan(0) = 0); with kEquiangular they are equally spaced in angle, 2 pi / (4 n). Same panels,
/// corner order (normals outward, into the fluid) and strip/chord_index as the full cube-sphere,
/// so the full sphere is its "body + image" under a symmetry plane y = 0 (closed_body.hpp).
/// Requires n even and >= 2, radius > 0 (hf::InputError otherwise).
PanelMesh MakeHemisphereMesh(double radius, int n,
                             CubeSphereMapping mapping = CubeSphereMapping::kEquiangular);

/// Ellipsoid with semi-axes (a, b, c) along (x, y, z) [m]: the cube-sphere of unit radius
/// stretched affinely, so nodes lie on the ellipsoid (panels are stretched with it).
PanelMesh MakeEllipsoidCubeMesh(double a, double b, double c, int n,
                                CubeSphereMapping mapping = CubeSphereMapping::kEquiangular);

/// Spheroid of revolution about the x axis, semi-axis `a` along x and `b` radially [m], on a
/// latitude-longitude grid in the parametric angle t: x = -a cos t, r = b sin t,
/// t_i = pi i / n_axial (i = 0..n_axial; clustered towards the poles in x), n_circ meridians.
/// The poles are single nodes; the panels touching them are triangles (collapsed edge).
/// n_axial * n_circ panels. Requires n_axial >= 2, n_circ >= 3, a > 0, b > 0.
PanelMesh MakeSpheroidMesh(double a, double b, int n_axial, int n_circ);

}  // namespace hf

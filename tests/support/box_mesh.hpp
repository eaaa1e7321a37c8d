/// \file box_mesh.hpp
/// \brief Structured box (beam, plate, patch) meshes for tests and verification cases.
#pragma once

#include <cstdint>

#include "parametrization/meshing/solid_mesh.hpp"

namespace hf {

/// A box [0, L] x [0, W] x [0, H] split into nx x ny x nz cells.
struct BoxMeshOptions {
  double length = 1.0;  ///< L along x [m]
  double width = 1.0;   ///< W along y [m]
  double height = 1.0;  ///< H along z [m]
  int nx = 1, ny = 1, nz = 1;
  /// kHex20 / kHex8: one brick per cell; kWedge15 / kWedge6: each cell split into two wedges along
  /// the diagonal of its xy quad (triangles in xy, extrusion along z).
  ElementType type = ElementType::kHex20;
  FeElement element_kind = FeElement::kHex20;  ///< copied into SolidMesh::element_kind
  /// Random displacement of the interior cell corners, as a fraction of the smallest cell size
  /// (< 0.25 keeps the elements valid). Mid-edge nodes stay at the midpoints of straight edges.
  double perturbation = 0.0;
  std::uint32_t seed = 12345;
  bool clamp_x0 = true;  ///< clamped_nodes = all nodes on x = 0
};

/// Builds the box mesh (ABAQUS node order, positive Jacobians).
SolidMesh BuildBoxMesh(const BoxMeshOptions& options);

/// Nodes on the boundary of the box (any face), within 1e-9 of the box size.
std::vector<int> BoxBoundaryNodes(const SolidMesh& mesh, const BoxMeshOptions& options);

}  // namespace hf

/// \file solid_mesh.hpp
/// \brief FEM solid mesh of the key blade: quadratic elements, one (or more) layers through the thickness.
///
/// Element (i, j[, l]) spans chord stations i..i+1 (LE to TE), spanwise rows j..j+1 and thickness
/// layer l (face = layer 0 side, back = last layer side). Interior elements are 20-node hexahedra,
/// local axes xi along the chord, eta along the span, zeta from face to back; where the section
/// closes (sharp LE or TE) the element is a 15-node wedge whose triangles lie in the chord-thickness
/// plane and whose extrusion runs along the span. Node order is ABAQUS/CalculiX (C3D20, C3D15), see
/// docs/theory.md 5.1 and 5.3. For the linear comparison elements (Hex8, Hex8I) only corner nodes
/// exist and the closing elements are 6-node wedges.
///
/// The outer corner nodes ARE the BEM blade nodes of the key blade: node id n < K (MR + 1) is BEM
/// node n, with bit-identical coordinates, so panel-node maps need no search (as in the paper,
/// Young 2007 sect. 2.8).
#pragma once

#include <string>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "parametrization/meshing/panel_mesh.hpp"

namespace hf {

enum class ElementType : int { kHex20 = 0, kWedge15 = 1, kHex8 = 2, kWedge6 = 3 };
int NodesPerElement(ElementType t);
std::string ToString(ElementType t);

struct SolidElement {
  ElementType type = ElementType::kHex20;
  std::vector<int> nodes;   ///< ABAQUS order
  int chord_index = 0;      ///< i
  int strip = 0;            ///< j
  int layer = 0;            ///< l
};

struct SolidMesh {
  std::vector<Vec3> nodes;             ///< [m]
  std::vector<SolidElement> elements;
  std::vector<int> clamped_nodes;      ///< all nodes of the root section (eta = 0)
  /// Surface parameters of each node: (x/c, eta, t) = chordwise and spanwise parameters of the
  /// BladeSurface and the through-thickness fraction (0 = face, 1 = back, 0.5 on a closed LE/TE).
  std::vector<Eigen::Vector3d> node_param;
  int bem_nodes = 0;                   ///< ids [0, bem_nodes) coincide with the BEM key-blade nodes
  int layers = 1;
  bool quadratic = true;
  FeElement element_kind = FeElement::kHex20R;
};

/// Builds the solid mesh; `panels` must come from BuildPanelMesh on the same surface and options.
SolidMesh BuildSolidMesh(const BladeSurface& surface, const PanelMesh& panels,
                         const MeshOptions& options);

/// Jacobian quality of a solid mesh at the integration points of the stiffness rule and at the
/// 3x3x3 (wedge: 6x3) mass rule.
struct JacobianReport {
  double min_det = 0.0;          ///< smallest det J over all elements and points [m^3]
  int min_det_element = -1;      ///< element of min_det
  double worst_ratio = 1.0;      ///< smallest per-element min(det J)/max(det J)
  int worst_ratio_element = -1;
  int non_positive = 0;          ///< number of elements with det J <= 0 at some point
};
JacobianReport CheckJacobians(const SolidMesh& mesh);

/// Solid volume by integration of det J (3x3x3 Gauss; wedges 6-point triangle x 3 Gauss) [m^3].
double SolidVolume(const SolidMesh& mesh);

}  // namespace hf

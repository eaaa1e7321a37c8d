/// \file panel_mesh.hpp
/// \brief BEM surface mesh: quadrilateral panels (possibly with one collapsed edge) on Z blades,
/// optional hub and helical trailing wakes.
///
/// Node numbering of the key blade (blade 0): node(k, j) = j * K + k, ring index k = 0..K-1 around
/// the section, spanwise j = 0..MR. The ring starts at the trailing edge on the face, runs along the
/// face to the LE and back along the back to the TE: face chord stations i = N..0, then back
/// stations i = 0..N (N = NC/2), where a closed LE or TE contributes one shared node. For a sharp
/// section K = NC, so NNODE = NC (MR + 1) blade nodes, as in the paper (Young 2007, eq. 41).
/// Blade b's nodes follow at offset b * NNODE (its geometry is the key blade turned by
/// 2 pi b / Z).
///
/// Panels are ordered so that n = (x3 - x1) x (x4 - x2) / |...| points into the fluid and the
/// panel area is |(x3 - x1) x (x4 - x2)| / 2 (the exact vector area of any surface spanning the
/// four straight edges, so the vector areas of a closed mesh cancel to round-off).
#pragma once

#include <array>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/mesh_options.hpp"

namespace hf {

enum class PanelKind : int { kBlade = 0, kTipCap = 1, kRootCap = 2, kHub = 3, kWake = 4 };
enum class PanelSide : int { kFace = 0, kBack = 1, kEdge = 2, kCap = 3, kHub = 4, kWake = 5 };

struct Panel {
  std::array<int, 4> nodes{};  ///< corner node ids (a collapsed edge repeats a node)
  Vec3 centroid = Vec3::Zero(); ///< control point: mean of the four corners [m]
  Vec3 normal = Vec3::Zero();   ///< unit normal into the fluid
  Vec3 tangent_chord = Vec3::Zero();  ///< unit tangent along the ring direction (k increasing)
  Vec3 tangent_span = Vec3::Zero();   ///< unit tangent along j increasing
  double area = 0.0;           ///< [m^2]
  PanelKind kind = PanelKind::kBlade;
  PanelSide side = PanelSide::kFace;
  int blade = 0;               ///< 0 .. Z-1
  int strip = 0;               ///< spanwise strip j (wake: strip m)
  int chord_index = 0;         ///< ring index k (wake: age a; hub: local index)
};

struct PanelMesh {
  std::vector<Vec3> nodes;       ///< all nodes [m]
  std::vector<Panel> panels;     ///< blade panels of all blades first, then caps, hub, wake
  int blades = 1;
  int ring_nodes = 0;            ///< K
  int chordwise_panels = 0;      ///< NC (surface panels per section, excluding blunt edges)
  int chord_stations = 0;        ///< N + 1 stations per side
  int spanwise_panels = 0;       ///< MR
  int nodes_per_blade = 0;       ///< K (MR + 1)
  int wake_panels_per_strip = 0; ///< NW
  std::vector<double> eta;       ///< spanwise parameters of the MR + 1 node rows
  std::vector<double> xc;        ///< chordwise x/c of the N + 1 stations
  bool leading_edge_closed = true;   ///< one shared LE node per section
  bool trailing_edge_closed = true;  ///< one shared TE node per section

  /// Node id of ring index k, spanwise row j, blade b.
  int BladeNode(int k, int j, int b = 0) const { return b * nodes_per_blade + j * ring_nodes + k; }
  /// Ring index of chord station i (0 = LE .. N = TE) on `side`.
  int RingIndex(Side side, int i) const;
  /// Panels of the given kind (ids into `panels`).
  std::vector<int> PanelsOfKind(PanelKind kind) const;
  /// Sum of n_i S_i over the given panels (zero for a closed surface).
  Vec3 VectorArea(const std::vector<int>& panel_ids) const;
  /// Volume enclosed by the given closed set of bilinear panels, by the divergence theorem
  /// V = 1/3 int x . n dS, integrated exactly on each bilinear patch (2x2 Gauss).
  double EnclosedVolume(const std::vector<int>& panel_ids) const;
  /// Volume of blade b between its root and tip sections, V = int_blade x n_x dS over the blade
  /// surface panels only (divergence theorem with F = (x, 0, 0)): the root and tip sections lie on
  /// cylinders r = const (propeller) or planes y = const (foil), where n_x = 0, so the caps add
  /// nothing for the true geometry and the flat cap panels' chordal error does not enter.
  /// Exact 2x2 Gauss integration on each bilinear patch; converges at second order in the panel size.
  double BladeVolume(int blade = 0) const;
};

/// Builds the panel mesh of `surface`. Throws hf::InputError on inconsistent options
/// (e.g. a wake requested on a blunt trailing edge).
PanelMesh BuildPanelMesh(const BladeSurface& surface, const MeshOptions& options);

/// Recomputes centroid, normal, tangents and area of every panel from the node coordinates.
void UpdatePanelGeometry(PanelMesh& mesh);

}  // namespace hf

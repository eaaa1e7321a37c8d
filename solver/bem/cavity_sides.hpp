/// \file cavity_sides.hpp
/// \brief The chordwise sides the cavity unit (cavity_solver.hpp) works on: every strip of a
/// CavityHost surface split at the detachment into its back (ring index rising from the LE) and its
/// face (falling), with arclengths, tangents and the wetted panels ahead of the detachment. Internal
/// to solver/bem.
#pragma once

#include <vector>

#include "parametrization/core/types.hpp"
#include "solver/bem/cavity_host.hpp"

namespace hf {

/// Largest |cos theta| = |t.v| between the chordwise and spanwise grid lines of a strip the cavity
/// unit treats like any other; beyond it (the tip strips of a propeller) the strip stays wetted, or
/// with CavityOptions::tip_strips cavitates without the cross-flow terms.
constexpr double kMaxGridSkew = 0.95;

/// One side of one strip, panels in flow order from the detachment (the LE, or `offset` panels
/// downstream of it), then (with a CavityWake) the wake cells of its strip behind the TE, indexed
/// cell_base + c (the host's size + the cell), which a supercavity covers.
struct SideGeometry {
  int ring = 0;
  Side side = Side::kBack;
  std::vector<int> panel;     ///< unknowns downstream from the detachment, then the wake cells
  int body = 0;               ///< panels on the body (the first `body` of `panel`)
  std::vector<Vec3> point;    ///< control points of `panel` [m]
  std::vector<double> xe;     ///< panel-edge arclengths from the detachment (size panels + 1; the wake's continue from the TE) [m]
  std::vector<double> xc;     ///< control-point arclengths from the detachment [m]
  std::vector<Vec3> t;        ///< downstream unit tangents
  std::vector<Vec3> w;        ///< unit in-plane normals to t towards the tip (zero in 2-D)
  int up[3] = {-1, -1, -1};   ///< wetted unknowns ahead of the detachment (across the LE when it is there), nearest first
  double up_xi[3] = {0, 0, 0};///< their arclengths (negative) [m]
  double total = 0;           ///< detachment to TE arclength, xe[body] [m]
  double detachment = 0;      ///< LE to detachment arclength [m]
  int offset = 0;             ///< panels from the LE to the detachment
  int inboard = -1;           ///< the same side of the strip inboard, -1 on the root strip
  int outboard = -1;          ///< the same side of the strip outboard, -1 on the tip strip
  double skew = 0;            ///< max |cos theta| = |t.v| over the side's panels
};

/// The sides of every strip, ring-major (back, then face: side index 2 m + face); the detachment of
/// side i is offsets[i] panels downstream of the LE (offsets.size() = 2 x rings); with `wake`, the
/// wake cells of every strip follow its TE on both sides, numbered cell_base + c.
std::vector<SideGeometry> BuildSides(const CavitySurface& s, const std::vector<int>& offsets,
                                     const CavityWake* wake = nullptr, int cell_base = 0);

/// The cavity end of a length: panel e and its cavitating fraction f.
void EndPanel(const SideGeometry& g, double l, int* e, double* f);

}  // namespace hf

/// \file mesh_options.hpp
/// \brief Options shared by the panel (BEM) and solid (FEM) meshers.
#pragma once

#include <string>
#include <vector>

#include "parametrization/core/enum_table.hpp"

namespace hf {

enum class Spacing { kUniform, kCosine, kHalfCosineTip, kHalfCosineRoot };
/// The names of the spacings in a case file (enum_table.hpp).
inline constexpr std::array<EnumName<Spacing>, 4> kSpacingNames = {{
    {Spacing::kUniform, "uniform"},
    {Spacing::kCosine, "cosine"},
    {Spacing::kHalfCosineTip, "half_cosine_tip"},
    {Spacing::kHalfCosineRoot, "half_cosine_root"},
}};
constexpr const auto& NameTable(Spacing) { return kSpacingNames; }
Spacing ParseSpacing(const std::string& name, const std::string& key);
std::string ToString(Spacing s);
/// Parameter of grid line i of n on [0, 1]. kCosine: 0.5 (1 - cos(pi t)); kHalfCosineTip:
/// sin(pi t / 2) (clusters at 1, the tip); kHalfCosineRoot: 1 - cos(pi t / 2), t = i / n.
double SpacingParameter(Spacing s, double t);

/// Parameter of lattice line k of the quadratic solid mesh, k = 0 .. 2 n (n intervals): the grid
/// line k / 2 for even k, and for odd k (a mid-edge node) the mean of the parameters of its two
/// grid lines. Not SpacingParameter(s, k / 2n): the clustered spacings are quadratic in t at their
/// clustered end (cosine at both ends, half-cosine at one), which would put the mid-edge node of the
/// end interval at its quarter point: a singular (quarter-point) element with det J -> 0 at the
/// edge (found on the DTMB 4119 tip and trailing edge).
double LatticeParameter(Spacing s, int k, int n);

enum class FeElement { kHex20R, kHex20, kHex8, kHex8I };
/// The names of the solid elements in a case file (enum_table.hpp).
inline constexpr std::array<EnumName<FeElement>, 4> kFeElementNames = {{
    {FeElement::kHex20R, "hex20r"},
    {FeElement::kHex20, "hex20"},
    {FeElement::kHex8, "hex8"},
    {FeElement::kHex8I, "hex8i"},
}};
constexpr const auto& NameTable(FeElement) { return kFeElementNames; }
FeElement ParseFeElement(const std::string& name, const std::string& key);
std::string ToString(FeElement e);

struct WakeOptions {
  bool enabled = true;           ///< propellers with a sharp TE only
  double revolutions = 3.0;      ///< wake length [rev], (0, 20]
  double panel_angle_deg = 6.0;  ///< angular length of one wake panel [deg], [0.5, 30]
  /// "geometric": the local blade pitch P(r); "constant": pitch_over_D at every radius;
  /// "table": P_w/D interpolated (not-a-knot cubic) in table_pitch_over_D over table_r_over_R.
  std::string pitch = "geometric";
  double pitch_over_D = 1.0;     ///< used when pitch == "constant"
  std::vector<double> table_r_over_R;      ///< used when pitch == "table"
  std::vector<double> table_pitch_over_D;  ///< used when pitch == "table"
};

struct HubOptions {
  bool enabled = false;
  double upstream_over_D = 0.3;    ///< hub length upstream of the blade LE [D]
  double downstream_over_D = 0.3;  ///< hub length downstream of the blade TE [D]
  double nose_over_D = 0.1;        ///< axial length of each elliptic end closure [D]
  int circumferential_panels = 8;  ///< between two blades
  int upstream_panels = 8;
  int downstream_panels = 8;
};

struct MeshOptions {
  int chordwise_panels = 40;       ///< NC: panels around a section (NC/2 per side), even, >= 4
  int spanwise_panels = 20;        ///< MR: spanwise strips, >= 2
  Spacing chordwise_spacing = Spacing::kCosine;
  Spacing spanwise_spacing = Spacing::kUniform;
  bool root_cap = true;            ///< close the root section with panels (no hub)
  WakeOptions wake;
  HubOptions hub;
  FeElement fe_element = FeElement::kHex20R;
  int fe_layers = 1;               ///< elements through the thickness, [1, 8]
  /// Throws hf::InputError naming the field (e.g. "chordwise_panels", "fe_layers", "wake.revolutions",
  /// "hub.nose_over_D", "wake.table_r_over_R[2]") on a bad value.
  void Validate() const;
};

}  // namespace hf

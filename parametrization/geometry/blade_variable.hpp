/// \file blade_variable.hpp
/// \brief Blade design variables: named offsets or scale factors on the control values of the
/// radial distributions of a propeller, with bounds.
///
/// A variable acts on one control value (index >= 0) or on all of them (index = -1) of one
/// distribution: offset mode v_k <- v_k + x, scale mode v_k <- v_k * x. The initial design is
/// x = 0 (offset, linear) or x = 1 (scale), so x = initial always reproduces the baseline blade.
#pragma once

#include <string>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"

namespace hf {

enum class BladeQuantity { kChord, kPitch, kSkew, kRake, kCamber, kThickness };
/// The names of the blade quantities (BladeVariable::quantity, as a case file spells them; enum_table.hpp).
inline constexpr std::array<EnumName<BladeQuantity>, 6> kBladeQuantityNames = {{
    {BladeQuantity::kChord, "chord"},
    {BladeQuantity::kPitch, "pitch"},
    {BladeQuantity::kSkew, "skew"},
    {BladeQuantity::kRake, "rake"},
    {BladeQuantity::kCamber, "camber"},
    {BladeQuantity::kThickness, "thickness"},
}};
constexpr const auto& NameTable(BladeQuantity) { return kBladeQuantityNames; }
BladeQuantity ParseBladeQuantity(const std::string& name, const std::string& key);
std::string ToString(BladeQuantity q);

struct BladeVariable {
  std::string name;                 ///< appears in results (x_final, history.csv)
  BladeQuantity quantity = BladeQuantity::kPitch;
  int index = -1;                   ///< control value index, -1 = all
  /// kOffset: v_k += x; kScale: v_k *= x; kLinear: v_k += x (r_k - r_0) / (r_last - r_0), an offset
  /// growing linearly from 0 at the root station to x at the last one (linear skew, rake, twist).
  enum class Mode { kOffset, kScale, kLinear } mode = Mode::kOffset;
  double lower = -1.0, upper = 1.0; ///< bounds on x
  double initial() const { return mode == Mode::kScale ? 1.0 : 0.0; }
};

/// The names of the modes (BladeVariable::mode, as a case file spells them; enum_table.hpp).
inline constexpr std::array<EnumName<BladeVariable::Mode>, 3> kBladeVariableModeNames = {{
    {BladeVariable::Mode::kOffset, "offset"},
    {BladeVariable::Mode::kScale, "scale"},
    {BladeVariable::Mode::kLinear, "linear"},
}};
constexpr const auto& NameTable(BladeVariable::Mode) { return kBladeVariableModeNames; }

/// Checks one variable against the blade: finite bounds, lower <= upper (equal bounds fix it), the
/// start value initial() inside them, a control index among the distribution's stations (or -1).
/// Throws hf::InputError with key `key` + ".lower" or ".index", naming the variable and the values.
void CheckBladeVariable(const BladeVariable& v, const PropellerParams& p, const std::string& key);

/// The bounds part of that check, for any variable named `name` whose start is 1 (`scale`) or 0.
void CheckVariableBounds(const std::string& name, double lower, double upper, bool scale, const std::string& key);

/// Applies one variable's value x to `p` (offset or scale of its control values; no bounds check,
/// no validation).
void ApplyBladeVariable(const BladeVariable& v, double x, PropellerParams* p);

/// The distribution of `q` in `p` (mutable / const).
RadialDistribution& Distribution(PropellerParams& p, BladeQuantity q);
const RadialDistribution& Distribution(const PropellerParams& p, BladeQuantity q);

}  // namespace hf

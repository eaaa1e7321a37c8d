/// \file design_vector.hpp
/// \brief Design variables: named offsets or scale factors on the control values of the radial
/// distributions of a propeller, with bounds.
///
/// A variable acts on one control value (index >= 0) or on all of them (index = -1) of one
/// distribution: offset mode v_k <- v_k + x, scale mode v_k <- v_k * x. The initial design is
/// x = 0 (offset) or x = 1 (scale), so x = initial always reproduces the baseline blade.
#pragma once

#include <string>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"

namespace hf {

enum class BladeQuantity { kChord, kPitch, kSkew, kRake, kCamber, kThickness };
BladeQuantity ParseBladeQuantity(const std::string& name, const std::string& key);
std::string ToString(BladeQuantity q);

struct DesignVariable {
  std::string name;                 ///< appears in results (x_final, history.csv)
  BladeQuantity quantity = BladeQuantity::kPitch;
  int index = -1;                   ///< control value index, -1 = all
  enum class Mode { kOffset, kScale } mode = Mode::kOffset;
  double lower = -1.0, upper = 1.0; ///< bounds on x
  double initial() const { return mode == Mode::kOffset ? 0.0 : 1.0; }
};

class DesignVector {
 public:
  DesignVector() = default;
  DesignVector(PropellerParams baseline, std::vector<DesignVariable> variables);  // validates

  int size() const { return static_cast<int>(vars_.size()); }
  const std::vector<DesignVariable>& variables() const { return vars_; }
  std::vector<double> Initial() const;
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;
  /// The blade for design x (size() entries). Throws hf::InputError if x violates the bounds or
  /// the resulting blade is invalid (PropellerParams::Validate).
  PropellerParams Apply(const std::vector<double>& x) const;
  const PropellerParams& baseline() const { return base_; }

 private:
  PropellerParams base_;
  std::vector<DesignVariable> vars_;
};

/// The distribution of `q` in `p` (mutable / const).
RadialDistribution& Distribution(PropellerParams& p, BladeQuantity q);
const RadialDistribution& Distribution(const PropellerParams& p, BladeQuantity q);

}  // namespace hf

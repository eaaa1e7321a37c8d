/// \file design_vector.hpp
/// \brief A list of blade design variables on one baseline blade (test support): the design
/// vector x, its bounds and the blade it gives. The optimiser keeps its variables in the propeller
/// design problem; tests use this to check the variables alone.
#pragma once

#include <vector>

#include "parametrization/geometry/blade_variable.hpp"

namespace hf {

class DesignVector {
 public:
  DesignVector() = default;
  DesignVector(PropellerParams baseline, std::vector<BladeVariable> variables);  // validates

  int size() const { return static_cast<int>(vars_.size()); }
  const std::vector<BladeVariable>& variables() const { return vars_; }
  std::vector<double> Initial() const;
  std::vector<double> Lower() const;
  std::vector<double> Upper() const;
  /// The blade for design x (size() entries). Throws hf::InputError if x violates the bounds or
  /// the resulting blade is invalid (PropellerParams::Validate).
  PropellerParams Apply(const std::vector<double>& x) const;
  const PropellerParams& baseline() const { return base_; }

 private:
  PropellerParams base_;
  std::vector<BladeVariable> vars_;
};

}  // namespace hf

#include "tests/support/design_vector.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

DesignVector::DesignVector(PropellerParams baseline, std::vector<BladeVariable> variables)
    : base_(std::move(baseline)), vars_(std::move(variables)) {
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    const auto& v = vars_[i];
    const std::string key = "variables[" + std::to_string(i) + "]";
    HF_INPUT_CHECK(!v.name.empty(), key + ".name", "design variable " << i << " has no name");
    for (std::size_t j = 0; j < i; ++j)
      HF_INPUT_CHECK(vars_[j].name != v.name, key + ".name", "design variable name '" << v.name << "' is used twice");
    CheckBladeVariable(v, base_, key);
  }
}

std::vector<double> DesignVector::Initial() const {
  std::vector<double> x;
  for (const auto& v : vars_) x.push_back(v.initial());
  return x;
}

std::vector<double> DesignVector::Lower() const {
  std::vector<double> x;
  for (const auto& v : vars_) x.push_back(v.lower);
  return x;
}

std::vector<double> DesignVector::Upper() const {
  std::vector<double> x;
  for (const auto& v : vars_) x.push_back(v.upper);
  return x;
}

PropellerParams DesignVector::Apply(const std::vector<double>& x) const {
  HF_VERIFY(static_cast<int>(x.size()) == size(),
            "design vector has " << x.size() << " entries, expected " << size());
  PropellerParams p = base_;
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    const auto& v = vars_[i];
    HF_INPUT_CHECK(x[i] >= v.lower && x[i] <= v.upper, "variables[" + std::to_string(i) + "]",
                   "design variable '" << v.name << "' = " << x[i] << " is outside [" << v.lower << ", "
                                       << v.upper << "]");
    ApplyBladeVariable(v, x[i], &p);
  }
  p.Validate();
  return p;
}

}  // namespace hf

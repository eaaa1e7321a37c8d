// Loader: the design variables of optimize.variables, on their own (phase 1) and against the blade
// (loader.hpp).
#include <cmath>
#include <map>
#include <sstream>

#include "parametrization/geometry/blade_variable.hpp"
#include "studies/config/key_path.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {
namespace {

const std::vector<std::string> kVariableKeys = {"name", "quantity", "index", "mode", "lower", "upper"};

/// The quantities a design variable may change: those of the blade, and Young's modulus.
std::vector<std::string> VariableQuantities() {
  std::vector<std::string> q = EnumNames<BladeQuantity>();
  q.push_back("youngs_modulus");
  return q;
}

}  // namespace

/// optimize.variables: a list of {name, quantity, index, mode, lower, upper}.
void Loader::CheckVariables(const YAML::Node& list, const std::string& path) const {
  if (!list.IsSequence() || list.size() == 0)
    throw Fail(list, path, "expected a list of design variables ({name, quantity, index, mode, lower, upper}), got " + Describe(list));
  for (std::size_t i = 0; i < list.size(); ++i) CheckVariableEntry(list, i, path + "[" + std::to_string(i) + "]");
}

void Loader::CheckVariableEntry(const YAML::Node& list, std::size_t i, const std::string& at) const {
  const YAML::Node item = list[i];
  if (!item.IsMap()) throw Fail(item, at, "expected a mapping {name, quantity, index, mode, lower, upper}, got " + Describe(item));
  for (auto it = item.begin(); it != item.end(); ++it) {
    const YAML::Node k = it->first;
    const std::string name = k.IsScalar() ? k.Scalar() : "";
    if (std::find(kVariableKeys.begin(), kVariableKeys.end(), name) == kVariableKeys.end()) {
      std::string msg = "unknown key '" + name + "' of a design variable (allowed: " + Join(kVariableKeys, ", ") + ")";
      const std::string guess = ClosestName(name, kVariableKeys);
      if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
      throw Fail(k, at + "." + name, msg);
    }
    CheckVariableField(name, it->second, at + "." + name);
  }
  for (const char* req : {"name", "quantity", "lower", "upper"})
    if (!item[req]) throw Fail(item, at + "." + req, std::string("required key '") + req + "' of a design variable is missing");
  const double lo = *ParseDoubleText(item["lower"].Scalar()), hi = *ParseDoubleText(item["upper"].Scalar());
  if (lo > hi) {
    std::ostringstream os;
    os << "lower bound " << item["lower"].Scalar() << " of '" << item["name"].Scalar() << "' is above its upper bound "
       << item["upper"].Scalar();
    throw Fail(item["lower"], at + ".lower", os.str());
  }
  for (std::size_t j = 0; j < i; ++j)
    if (list[j]["name"] && list[j]["name"].Scalar() == item["name"].Scalar())
      throw Fail(item["name"], at + ".name", "design variable name '" + item["name"].Scalar() + "' is used twice (first in entry " +
                                                 std::to_string(j) + ")");
}

/// One field `name` of a design variable, with its value `v` (key `key` in messages).
void Loader::CheckVariableField(const std::string& name, const YAML::Node& v, const std::string& key) const {
  if (!v.IsScalar()) throw Fail(v, key, "expected a single value, got " + Describe(v));
  const std::string text = v.Scalar();
  const std::vector<std::string> quantities = VariableQuantities();
  if (name == "quantity" && std::find(quantities.begin(), quantities.end(), text) == quantities.end()) {
    std::string msg = "unknown quantity '" + text + "'; allowed: " + Join(quantities, ", ");
    const std::string guess = ClosestName(text, quantities);
    if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
    throw Fail(v, key, msg);
  }
  if (name == "mode" && !FromName<BladeVariable::Mode>(text))
    throw Fail(v, key, "mode '" + text + "' is not one of: " + JoinedNames<BladeVariable::Mode>());
  if (name == "index") {
    const auto n = ParseIntText(text);
    if (!n || *n < -1) throw Fail(v, key, "expected a station index >= 0, or -1 for all stations, got '" + text + "'");
  }
  if (name == "lower" || name == "upper") {
    const auto d = ParseDoubleText(text);
    if (!d || !std::isfinite(*d)) throw Fail(v, key, "expected a finite number, got '" + text + "'");
  }
}

/// The checks of a design variable that need the blade: the start value (1 for scale, 0 for
/// offset and linear) inside the bounds, the station index among the distribution's stations,
/// Young's modulus only as a scale factor with a positive lower bound.
void Loader::CheckVariableAgainstBlade(const PropellerVariable& v, const YAML::Node& item, const std::string& at,
                                       const RunConfig& cfg) const {
  CheckVariableLimits(v, item, at, cfg);
  // The parametrization's checks (blade_variable.hpp), reported at this entry's node.
  try {
    if (v.youngs_modulus) {
      CheckVariableBounds(v.name, v.lower, v.upper, true, at);
      if (!(v.lower > 0)) throw InputError(at + ".lower", "the scale of Young's modulus must stay above 0");
    } else if (cfg.propeller) {
      CheckBladeVariable(v.blade, *cfg.propeller, at);
    }
  } catch (const InputError& err) {
    const std::string field = LastComponent(err.key());
    throw Fail(item[field] ? item[field] : item, err.key(), err.what());
  }
}

/// The bounds of a design variable, from the schema range of its quantity: an offset (mode offset,
/// or the tip value of mode linear) no wider than that range (an offset of rake_over_D in [-1, 1]
/// lies in [-2, 2]); a scale factor of a blade quantity in [0, kMaxBladeScale]; a scale of Young's
/// modulus that keeps E in the range of material.youngs_modulus.
void Loader::CheckVariableLimits(const PropellerVariable& v, const YAML::Node& item, const std::string& at,
                                 const RunConfig& cfg) const {
  // Assumption: a design study scales a blade quantity by less than 10 (the shipped studies use
  // 0.7-1.6); a larger factor leaves every range the schema allows for that quantity.
  constexpr double kMaxBladeScale = 10.0;
  static const std::map<std::string, std::string> key_of = {
      {"chord", "chord_over_D"}, {"pitch", "pitch_over_D"},   {"skew", "skew_deg"},
      {"rake", "rake_over_D"},   {"camber", "camber_over_c"}, {"thickness", "thickness"}};
  const bool e = v.youngs_modulus;
  const std::string path =
      e ? std::string("material.youngs_modulus") : std::string(kDistributions) + "." + key_of.at(ToName(v.blade.quantity));
  const KeySpec& spec = *FindKey(path);
  HF_VERIFY(spec.min && spec.max, "no finite range for " << spec.path);
  double lo = 0.0, hi = 0.0;
  std::string why;
  if (e) {
    lo = spec.min->value / cfg.material.youngs_modulus;
    hi = spec.max->value / cfg.material.youngs_modulus;
    why = "E = " + FormatNumber(cfg.material.youngs_modulus) + " Pa times the scale must stay in " +
          spec.RangeText() + " Pa (material.youngs_modulus)";
  } else if (v.blade.mode == BladeVariable::Mode::kScale) {
    lo = 0.0;
    hi = kMaxBladeScale;
    why = "a scale factor of a blade quantity lies in [0, " + FormatNumber(kMaxBladeScale) + "]";
  } else {
    hi = spec.max->value - spec.min->value;
    lo = -hi;
    why = "an offset of " + LastComponent(spec.path) + " cannot exceed the width of its range " +
          spec.RangeText();
  }
  for (const char* field : {"lower", "upper"}) {
    const double b = std::string(field) == "lower" ? v.lower : v.upper;
    if (b < lo || b > hi) {
      throw Fail(item[field], at + "." + field,
                 std::string(field) + " bound " + item[field].Scalar() + " of '" + v.name + "' is outside [" +
                     FormatNumber(lo) + ", " + FormatNumber(hi) + "]: " + why);
    }
  }
}

}  // namespace hf::config_detail

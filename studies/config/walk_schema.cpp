// Loader, phase 1: every key of the document against the schema, every value's type and range
// (loader.hpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "studies/config/key_path.hpp"
#include "studies/config/loader.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf::config_detail {
namespace {

constexpr long long kMaxInt = 1000000000;

}  // namespace

void Loader::Walk(const YAML::Node& map, const std::string& path) {
  std::map<std::string, YAML::Mark> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: it->first lives in a temporary
    if (!key.IsScalar()) throw Fail(key, path, "keys must be plain names, got " + Describe(key));
    const std::string name = key.Scalar();
    const std::string child = path.empty() ? name : path + "." + name;
    if (auto s = seen.find(name); s != seen.end()) {
      throw Fail(key, child, "duplicate key (first given on line " + std::to_string(Line(s->second)) + ")");
    }
    seen[name] = key.Mark();
    key_marks_[child] = key.Mark();
    const YAML::Node value = it->second;
    if (const KeySpec* spec = FindKey(child)) {
      values_[child] = value;
      CheckValue(*spec, value, child);
    } else if (IsSection(child)) {
      if (!value.IsMap()) {
        throw Fail(value.IsNull() ? key : value, child,
                   "expected a mapping of keys (" + Join(ChildNames(child), ", ") + "), got " + Describe(value));
      }
      Walk(value, child);
    } else {
      throw Fail(key, child, UnknownKeyMessage(name, path));
    }
  }
}

std::string Loader::UnknownKeyMessage(const std::string& name, const std::string& parent) {
  const std::vector<std::string> siblings = ChildNames(parent);
  std::string msg = "unknown key '" + name + "'";
  std::string suggestion = ClosestName(name, siblings);
  if (!suggestion.empty()) {
    msg += "; did you mean '" + suggestion + "'?";
  } else {
    // The right name in the wrong place?
    std::string elsewhere;
    for (const KeySpec& k : Schema()) {
      if (LastComponent(k.path) == name) {
        elsewhere = k.path;
        break;
      }
    }
    if (!elsewhere.empty()) msg += "; did you mean '" + elsewhere + "'? (it belongs in '" + Parent(elsewhere) + "')";
  }
  msg += " (allowed " + (parent.empty() ? std::string("at the top level") : "in '" + parent + "'") + ": " +
         Join(siblings, ", ") + ")";
  return msg;
}

void Loader::CheckValue(const KeySpec& spec, const YAML::Node& value, const std::string& path) const {
  if (spec.type == KeyType::kVariableList) {
    CheckVariables(value, path);
    return;
  }
  if (spec.type == KeyType::kDoubleList) {
    CheckList(spec, value, path);
    return;
  }
  CheckScalar(spec, value, path);
}

void Loader::CheckList(const KeySpec& spec, const YAML::Node& value, const std::string& path) const {
  if (!value.IsSequence()) throw Fail(value, path, "expected a list of numbers, got " + Describe(value));
  if (value.size() == 0 && !StartsWith(path, "optimize.frequencies.")) throw Fail(value, path, "the list is empty");
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (path == "flow.advance_ratios" && value[i].IsScalar()) {
      // J = V_A/(n D) <= 0 has no open-water meaning: say so rather than quote the interval.
      const auto j = ParseDoubleText(value[i].Scalar());
      if (j && std::isfinite(*j) && !(*j > 0)) {
        throw Fail(value[i], path + "[" + std::to_string(i) + "]",
                   "advance ratio J = " + value[i].Scalar() +
                       " must be positive (J = V_A/(n D) > 0: a propeller advancing ahead; bollard pull J = 0 "
                       "is not supported by the steady wake model)");
      }
    }
    CheckNumber(spec, value[i], path + "[" + std::to_string(i) + "]", false);
    if (spec.integers) {  // mode numbers and orders (the range check above has bounded them)
      const double v = *ParseDoubleText(value[i].Scalar());
      if (v != std::round(v))
        throw Fail(value[i], path + "[" + std::to_string(i) + "]", "expected a whole number, got " + FormatNumber(v));
    }
  }
}

void Loader::CheckScalar(const KeySpec& spec, const YAML::Node& value, const std::string& path) const {
  if (!value.IsScalar()) {
    const std::string want = spec.type == KeyType::kInt      ? "an integer"
                             : spec.type == KeyType::kDouble ? "a number"
                             : spec.type == KeyType::kBool   ? "true or false"
                             : spec.type == KeyType::kEnum   ? "one of " + Join(spec.allowed, ", ")
                                                             : "a string";
    throw Fail(value, path, "expected " + want + ", got " + Describe(value));
  }
  const std::string& s = value.Scalar();
  switch (spec.type) {
    case KeyType::kInt:
      CheckNumber(spec, value, path, true);
      break;
    case KeyType::kDouble:
      CheckNumber(spec, value, path, false);
      break;
    case KeyType::kBool:
      if (!ParseBoolText(s)) throw Fail(value, path, "expected true or false, got '" + s + "'");
      break;
    case KeyType::kEnum:
      if (std::find(spec.allowed.begin(), spec.allowed.end(), s) == spec.allowed.end()) {
        std::string msg = "value '" + s + "' is not one of: " + Join(spec.allowed, ", ");
        const std::string guess = ClosestName(s, spec.allowed);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
        throw Fail(value, path, msg);
      }
      break;
    case KeyType::kString:
      if (s.empty()) throw Fail(value, path, "expected a non-empty string");
      break;
    case KeyType::kDoubleList:
    case KeyType::kVariableList:
      break;
  }
}

void Loader::CheckNumber(const KeySpec& spec, const YAML::Node& value, const std::string& path, bool integer) const {
  if (!value.IsScalar()) {
    throw Fail(value, path, std::string("expected ") + (integer ? "an integer" : "a number") + ", got " +
                                Describe(value));
  }
  const std::string& s = value.Scalar();
  double v = 0.0;
  if (integer) {
    auto i = ParseIntText(s);
    if (!i && LooksLikeInteger(s)) throw Fail(value, path, OutOfRangeMessage(spec, s));  // beyond 64 bits
    if (!i) {
      throw Fail(value, path,
                 std::string("expected an integer, got '") + s + "'" + (ParseDoubleText(s) ? " (not a whole number)" : ""));
    }
    if (std::llabs(*i) > kMaxInt) throw Fail(value, path, OutOfRangeMessage(spec, s));
    v = static_cast<double>(*i);
  } else {
    switch (ParseDoubleChecked(s, &v)) {
      case NumberText::kOverflow: throw Fail(value, path, OutOfRangeMessage(spec, s));
      case NumberText::kInvalid: throw Fail(value, path, "expected a number, got '" + s + "'");
      case NumberText::kValue: break;
    }
    if (!std::isfinite(v)) throw Fail(value, path, "expected a finite number, got '" + s + "'");
  }
  if (!spec.InRange(v)) throw Fail(value, path, OutOfRangeMessage(spec, s));
  if (spec.even && static_cast<long long>(v) % 2 != 0) throw Fail(value, path, "value " + s + " must be even");
}

}  // namespace hf::config_detail

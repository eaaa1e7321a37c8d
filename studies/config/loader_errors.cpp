// Loader: errors at the YAML position of a key or value (loader.hpp).
#include "studies/config/error_location.hpp"
#include "studies/config/key_path.hpp"
#include "studies/config/loader.hpp"

namespace hf::config_detail {

ConfigError Loader::Fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
  YAML::Mark m = at.Mark();
  // yaml-cpp marks a missing value ("diameter:" then a line break) at the next token, often on
  // the next line: such an error is reported at its key.
  if ((m.line < 0 || at.IsNull()) && key_marks_.count(key)) m = key_marks_.at(key);
  return ConfigError(file_, Line(m), Col(m), key, message);
}

ConfigError Loader::FailAt(const YAML::Mark& m, const std::string& key, const std::string& message) const {
  return ConfigError(file_, Line(m), Col(m), key, message);
}

ConfigError Loader::FailKey(const std::string& key, const std::string& message) const {
  std::string p = key;
  while (!p.empty() && !key_marks_.count(p)) p = Parent(p);
  if (p.empty()) return ConfigError(file_, 1, 1, key, message);
  return FailAt(key_marks_.at(p), key, message);
}

ConfigError Loader::FailValue(const std::string& key, int index, const std::string& message) const {
  const YAML::Node& n = values_.at(key);
  const std::string shown = index >= 0 ? key + "[" + std::to_string(index) + "]" : key;
  if (index >= 0 && n.IsSequence() && index < static_cast<int>(n.size())) return Fail(n[index], shown, message);
  return Fail(n, shown, message);
}

ConfigError Loader::Missing(const std::string& key) const {
  const KeySpec* spec = FindKey(key);
  std::string msg = "required key is missing";
  if (spec && spec->type == KeyType::kEnum) msg += " (one of: " + Join(spec->allowed, ", ") + ")";
  if (spec && !spec->description.empty()) msg += "; " + spec->description;
  return FailKey(key, msg);
}

ConfigError Loader::LocateHere(const InputError& e) const {
  auto [raw, index] = SplitIndex(e.key());
  const std::string path = ToSchemaPath(raw, kind_);
  return Locator(file_, root_, csv_, csv_lines_).Error(path, index, e.what());
}

}  // namespace hf::config_detail

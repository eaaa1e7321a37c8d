#include "studies/config/error_location.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "studies/config/key_path.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace config_detail {

std::string ToSchemaPath(const std::string& key, GeometryKind kind) {
  if (key.empty() || FindKey(key) || IsSection(key)) return key;
  static const std::map<std::string, std::string> exact = {
      {"mesh.fe_element", "mesh.fe.element"}, {"mesh.fe_layers", "mesh.fe.layers"},
      {"mesh.element", "mesh.fe.element"},    {"mesh.layers", "mesh.fe.layers"}};
  if (auto it = exact.find(key); it != exact.end()) return it->second;
  const bool propeller = kind == GeometryKind::kPropeller;
  const std::string branch = propeller ? "geometry.propeller." : "geometry.foil.";
  std::string last = LastComponent(key);
  static const std::map<std::string, std::string> prop_alias = {
      {"chord", "chord_over_D"},   {"pitch", "pitch_over_D"},          {"skew", "skew_deg"},
      {"rake", "rake_over_D"},     {"camber", "camber_over_c"},        {"r", "r_over_R"},
      {"r_R", "r_over_R"},         {"abscissae", "r_over_R"},          {"c_D", "chord_over_D"},
      {"P_D", "pitch_over_D"},     {"rake_D", "rake_over_D"},          {"fmax_c", "camber_over_c"},
      {"tmax_c", "thickness"},     {"thickness_over_diameter", "thickness_reference"}};
  static const std::map<std::string, std::string> foil_alias = {{"camber", "camber_over_chord"}};
  const auto& alias = propeller ? prop_alias : foil_alias;
  if (auto it = alias.find(last); it != alias.end()) last = it->second;
  const bool is_mesh = StartsWith(key, "mesh");
  const KeySpec* best = nullptr;
  int best_score = -1;
  for (const KeySpec& k : Schema()) {
    if (LastComponent(k.path) != last) continue;
    const bool in_mesh = StartsWith(k.path, "mesh.");
    if (is_mesh != in_mesh) continue;
    if (!in_mesh && !StartsWith(k.path, branch)) continue;
    // Prefer the longest common prefix with the given key, then values over enum choices.
    int common = 0;
    while (common < static_cast<int>(std::min(k.path.size(), key.size())) && k.path[common] == key[common]) {
      ++common;
    }
    const int score = common * 2 + (k.type == KeyType::kEnum ? 0 : 1);
    if (score > best_score) {
      best_score = score;
      best = &k;
    }
  }
  return best ? best->path : key;
}

ConfigError Locator::Error(const std::string& path, int index, const std::string& message) const {
  const std::string shown = index >= 0 ? path + "[" + std::to_string(index) + "]" : path;
  if (path.empty()) return ConfigError(file_, 0, 0, "", message);
  const std::vector<std::string> comps = path.empty() ? std::vector<std::string>{} : SplitPath(path);
  YAML::Node cur = doc_;
  YAML::Mark mark;  // line 0, column 0: the start of the file
  bool found_all = true;
  for (const std::string& c : comps) {
    bool found = false;
    if (cur.IsMap()) {
      for (auto it = cur.begin(); it != cur.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == c) {
          mark = it->first.Mark();
          YAML::Node next = it->second;
          cur.reset(next);
          found = true;
          break;
        }
      }
    }
    if (!found) {
      found_all = false;
      break;
    }
  }
  if (!found_all && !csv_.empty() && StartsWith(path, std::string(kDistributions) + ".")) {
    const int line = index >= 0 && index < static_cast<int>(csv_lines_.size()) ? csv_lines_[index]
                     : csv_lines_.empty()                                      ? 0
                                                                               : csv_lines_.front() - 1;
    return ConfigError(csv_, line, line > 0 ? 1 : 0, shown, message);
  }
  if (found_all && !comps.empty()) {
    YAML::Mark value_mark = cur.Mark();
    if (index >= 0 && cur.IsSequence() && index < static_cast<int>(cur.size())) {
      value_mark = cur[index].Mark();
    }
    if (value_mark.line >= 0 && !cur.IsNull()) mark = value_mark;
  }
  return ConfigError(file_, mark.line + 1, mark.column + 1, shown, message);
}

}  // namespace config_detail

namespace {

std::string FormatWhat(const std::filesystem::path& file, int line, int column, const std::string& key,
                       const std::string& message) {
  std::ostringstream os;
  os << file.string();
  if (line > 0) {
    os << ':' << line;
    if (column > 0) os << ':' << column;
  }
  os << ": ";
  if (!key.empty()) os << "key '" << key << "': ";
  os << message;
  return os.str();
}

}  // namespace

ConfigError::ConfigError(std::filesystem::path file, int line, int column, std::string key, std::string message)
    : std::runtime_error(FormatWhat(file, line, column, key, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      message_(std::move(message)) {}

ConfigError LocateInputError(const RunConfig& config, const InputError& error) {
  auto [raw, index] = config_detail::SplitIndex(error.key());
  const std::string path = config_detail::ToSchemaPath(raw, config.geometry_kind);
  return config_detail::Locator(config.source, config.document, config.distributions_file, config.distributions_file_lines)
      .Error(path, index, error.what());
}

}  // namespace hf

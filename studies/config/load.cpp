#include "studies/config/load.hpp"
#include "studies/config/wake_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "hf/config.hpp"
#include "parametrization/geometry/blade_variable.hpp"
#include "parametrization/geometry/radial_distribution.hpp"
#include "parametrization/geometry/section.hpp"
#include "studies/config/enum_names.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

constexpr const char* kDistributions = "geometry.propeller.distributions";
constexpr const char* kDistributionsFile = "geometry.propeller.distributions_file";
constexpr long long kMaxInt = 1000000000;

// ---------------------------------------------------------------------------------------------
// Scalar parsing (strict: the whole text must be the value).

std::optional<long long> ParseIntText(const std::string& s) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  long long out = 0;
  auto res = std::from_chars(v.data(), v.data() + v.size(), out);
  if (v.empty() || res.ec != std::errc() || res.ptr != v.data() + v.size()) return std::nullopt;
  return out;
}

/// True when `s` is a decimal integer ("+12", "-3", "99999999999999999999"), whatever its size.
bool LooksLikeInteger(const std::string& s) {
  std::size_t i = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

/// How a number's text parses: a value, or too large for a double ("1e400"), or not a number.
enum class NumberText { kValue, kOverflow, kInvalid };

NumberText ParseDoubleChecked(const std::string& s, double* value) {
  static const std::map<std::string, double> special = {
      {".inf", HUGE_VAL}, {".Inf", HUGE_VAL}, {".INF", HUGE_VAL}, {"+.inf", HUGE_VAL},
      {"+.Inf", HUGE_VAL}, {"+.INF", HUGE_VAL}, {"-.inf", -HUGE_VAL}, {"-.Inf", -HUGE_VAL},
      {"-.INF", -HUGE_VAL}, {"inf", HUGE_VAL}, {"-inf", -HUGE_VAL}};
  if (auto it = special.find(s); it != special.end()) {
    *value = it->second;
    return NumberText::kValue;
  }
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  double out = 0.0;
  auto res = std::from_chars(v.data(), v.data() + v.size(), out);
  if (v.empty() || res.ptr != v.data() + v.size()) return NumberText::kInvalid;
  if (res.ec == std::errc::result_out_of_range) {
    // Assumption: a literal outside the double range with a negative exponent ("1e-400") is below
    // the smallest double and reads as a signed zero; any other ("1e400", 400 digits) overflows.
    const auto e = v.find_first_of("eE");
    if (e != std::string_view::npos && e + 1 < v.size() && v[e + 1] == '-') {
      *value = v.front() == '-' ? -0.0 : 0.0;
      return NumberText::kValue;
    }
    return NumberText::kOverflow;
  }
  if (res.ec != std::errc() || std::isnan(out)) return NumberText::kInvalid;
  *value = out;
  return NumberText::kValue;
}

std::optional<double> ParseDoubleText(const std::string& s) {
  double v = 0.0;
  if (ParseDoubleChecked(s, &v) != NumberText::kValue) return std::nullopt;
  return v;
}

std::optional<bool> ParseBoolText(const std::string& s) {
  static const std::set<std::string> yes = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const std::set<std::string> no = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  if (yes.count(s)) return true;
  if (no.count(s)) return false;
  return std::nullopt;
}

/// How a node looks to the user, for "expected X, got Y".
std::string Describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "no value";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Undefined: return "nothing";
  }
  return "?";
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string LastComponent(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string Parent(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

/// The closest of `candidates` to `name` when it is a plausible typo of it, else "".
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = std::numeric_limits<int>::max();
  for (const std::string& c : candidates) {
    // A truncated name ("naca66" for "naca66_tmb") is the likeliest slip of all.
    const bool prefix = name.size() >= 3 && c.size() > name.size() && c.compare(0, name.size(), name) == 0;
    const int d = prefix ? 0 : EditDistance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const int limit = std::max<int>(2, static_cast<int>(name.size()) / 3);
  return best_d <= limit ? best : std::string();
}

/// Splits "a.b.c[3]" into ("a.b.c", 3); index -1 when absent.
std::pair<std::string, int> SplitIndex(const std::string& key) {
  if (!key.empty() && key.back() == ']') {
    const auto open = key.rfind('[');
    if (open != std::string::npos) {
      if (auto i = ParseIntText(key.substr(open + 1, key.size() - open - 2))) {
        return {key.substr(0, open), static_cast<int>(*i)};
      }
    }
  }
  return {key, -1};
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// Maps a key path of the parametrization (an hf::InputError key, which may name a struct field
/// such as "mesh.fe_layers" or "geometry.propeller.chord[3]") to the schema path the user writes.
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

/// Finds the YAML position of a key path in a document (see LocateInputError).
class Locator {
 public:
  Locator(std::filesystem::path file, const YAML::Node& document, std::filesystem::path csv,
          const std::vector<int>& csv_lines)
      : file_(std::move(file)), doc_(document), csv_(std::move(csv)), csv_lines_(csv_lines) {}

  /// The error for `path` (schema path) with list index `index` (-1 = none).
  ConfigError Error(const std::string& path, int index, const std::string& message) const {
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

 private:
  std::filesystem::path file_;
  YAML::Node doc_;
  std::filesystem::path csv_;
  std::vector<int> csv_lines_;
};

// ---------------------------------------------------------------------------------------------

/// A first pass over the YAML events of the text, before any node is built: the text must hold one
/// document, no tags and no nesting deeper than kMaxYamlDepth. yaml-cpp builds its nodes
/// recursively and gives up only at depth 2000 with a bare "bad file" (yaml-cpp 0.7), so deep
/// nesting is refused here, at the position where it passes the limit.
class StructureCheck : public YAML::EventHandler {
 public:
  /// Thrown from the event callbacks (yaml-cpp's parser is C++ and lets it through).
  struct Problem {
    YAML::Mark mark;
    std::string message;
  };

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    if (depth_ > 0) Node(mark, "?");  // a top-level null is an empty document ("---" at the end)
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, "?"); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t, const std::string&) override {
    Node(mark, tag);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Open(mark, tag);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Open(mark, tag);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void Node(const YAML::Mark& mark, const std::string& tag) const {
    if (documents_ > 1) {
      throw Problem{second_, "a second YAML document starts here ('---'): a case file holds one document "
                             "(remove this line and what follows, or merge it into the first document)"};
    }
    // "?" marks a plain value and "!" a quoted one; anything else was written as a tag.
    if (tag != "?" && tag != "!") {
      throw Problem{mark, "YAML tag '" + tag + "' is not supported: case files use plain values "
                          "(remove the tag; quote a value to make it a string)"};
    }
  }
  void Open(const YAML::Mark& mark, const std::string& tag) {
    Node(mark, tag);
    if (++depth_ > kMaxYamlDepth) {
      throw Problem{mark, "lists and mappings are nested more than " + std::to_string(kMaxYamlDepth) +
                              " levels deep here (a case file needs at most 5)"};
    }
  }

  int documents_ = 0;
  int depth_ = 0;
  YAML::Mark second_;
};

/// `s` for a message: bytes outside printable ASCII as \xNN, at most `max` bytes shown.
std::string Printable(const std::string& s, std::size_t max = 60) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  if (s.size() > max) out += "... (" + std::to_string(s.size()) + " bytes)";
  return out;
}

/// Decodes the UTF-8 sequence at s[i]: its code point and length, or length 0 when it is not valid
/// UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
std::pair<char32_t, std::size_t> DecodeUtf8(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  const std::size_t n = c < 0x80                 ? 1
                        : c >= 0xC2 && c <= 0xDF ? 2
                        : c >= 0xE0 && c <= 0xEF ? 3
                        : c >= 0xF0 && c <= 0xF4 ? 4
                                                 : 0;
  if (n == 0 || i + n > s.size()) return {0, 0};
  char32_t cp = n == 1 ? c : n == 2 ? c & 0x1F : n == 3 ? c & 0x0F : c & 0x07;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return {0, 0};
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  if (overlong || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return {0, 0};
  return {cp, n};
}

// ---------------------------------------------------------------------------------------------

/// Radial tables of a propeller, whether inline or from the CSV file.
struct Tables {
  std::vector<double> r, chord, pitch, skew, rake, camber, thickness;
  std::map<std::string, std::vector<std::string>> text;  // schema leaf name -> value texts
};

class Loader {
 public:
  Loader(const std::string& text, std::filesystem::path source) : file_(std::move(source)) {
    try {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StructureCheck check;
      while (parser.HandleNextDocument(check)) {
      }
      root_ = YAML::Load(text);  // the first (and only) document
    } catch (const StructureCheck::Problem& p) {
      throw ConfigError(file_, Line(p.mark), Col(p.mark), "", p.message);
    } catch (const YAML::ParserException& e) {
      throw ConfigError(file_, Line(e.mark), Col(e.mark), "", "YAML syntax error: " + e.msg);
    }
  }

  RunConfig Load() {
    if (root_.IsNull()) {
      throw ConfigError(file_, 0, 0, "", "the case file is empty (at least geometry.kind is required)");
    }
    if (!root_.IsMap()) {
      throw Fail(root_, "", "expected a mapping of keys at the top level, got " + Describe(root_));
    }
    Walk(root_, "");

    RunConfig cfg;
    cfg.source = file_;
    cfg.document = root_;
    cfg.name = Has("case.name") ? Str("case.name") : file_.stem().string();
    CheckName(cfg.name);
    cfg.analysis = Str("case.analysis");
    if (!Has("geometry.kind")) throw Missing("geometry.kind");
    const std::string kind = Str("geometry.kind");
    cfg.geometry_kind = kind == "foil" ? GeometryKind::kFoil : GeometryKind::kPropeller;
    kind_ = cfg.geometry_kind;
    const std::string other = kind == "foil" ? "geometry.propeller" : "geometry.foil";
    if (key_marks_.count(other)) {
      throw FailKey(other, "does not apply: geometry.kind is '" + kind + "' (remove '" + LastComponent(other) +
                               "' or change geometry.kind)");
    }

    try {
      if (cfg.geometry_kind == GeometryKind::kPropeller) {
        Tables t = ReadTables();
        cfg.distributions_file = csv_;
        cfg.distributions_file_lines = csv_lines_;
        cfg.propeller = BuildPropeller(t, cfg.name);
        tables_ = std::move(t);
      } else {
        cfg.foil = BuildFoil(cfg.name);
      }
      cfg.mesh = BuildMesh();
    } catch (const InputError& e) {
      throw LocateHere(e);
    }
    if (cfg.analysis == "open_water" || cfg.analysis == "hydroelastic" || cfg.analysis == "unsteady") {
      // The steady propeller BEM needs a propeller with its trailing wake (checked before any output).
      if (cfg.geometry_kind != GeometryKind::kPropeller)
        throw FailKey("case.analysis", "analysis '" + cfg.analysis + "' needs geometry.kind: propeller");
      if (!cfg.mesh.wake.enabled)
        throw FailKey("mesh.wake.enabled", "analysis '" + cfg.analysis + "' needs the trailing wake (mesh.wake.enabled: true)");
    }
    if (cfg.analysis == "hydroelastic" && !(Double("flow.rpm") > 0))
      throw FailKey("flow.rpm", "analysis 'hydroelastic' needs the shaft speed flow.rpm > 0");
    if (Bool("coupling.wet_modes") && (cfg.analysis == "modal" || cfg.analysis == "campbell") &&
        cfg.geometry_kind == GeometryKind::kPropeller && !cfg.mesh.wake.enabled)
      throw FailKey("mesh.wake.enabled", "wet modes of a propeller need the trailing wake (mesh.wake.enabled: true)");
    cfg.material.youngs_modulus = Double("material.youngs_modulus");
    cfg.material.poisson_ratio = Double("material.poisson_ratio");
    cfg.material.density = Double("material.density");
    cfg.output.vtu = Bool("output.vtu");
    cfg.flow.rpm = Double("flow.rpm");
    cfg.loads.face_pressure = Double("loads.face_pressure");
    cfg.fem.modes = Int("fem.modes");
    cfg.fem.spin_softening = Bool("fem.spin_softening");
    cfg.fem.stress_stiffening = Bool("fem.stress_stiffening");
    cfg.campbell.rpm_max = Double("campbell.rpm_max");
    cfg.campbell.points = Int("campbell.points");
    cfg.campbell.orders = Int("campbell.orders");
    cfg.campbell.margin = Double("campbell.margin");
    cfg.flow.advance_ratios = DoubleList("flow.advance_ratios");
    cfg.flow.density = Double("flow.density");
    cfg.bem.kutta = Str("bem.kutta") == "morino" ? KuttaKind::kMorino : KuttaKind::kPressure;
    cfg.bem.friction_coefficient = Double("bem.friction_coefficient");
    cfg.bem.kutta_tolerance = Double("bem.kutta_tolerance");
    cfg.bem.kutta_max_iterations = Int("bem.kutta_max_iterations");
    cfg.bem.repanel_wake = Bool("bem.repanel_wake");
    cfg.flow.advance_ratio = Double("flow.advance_ratio");
    cfg.coupling.wet_modes = Bool("coupling.wet_modes");
    cfg.coupling.consistent_basis = Int("coupling.consistent_basis");
    cfg.coupling.root_wall = Bool("coupling.root_wall");
    cfg.coupling.elastic_wake = Str("coupling.elastic_wake");
    cfg.coupling.damping = Bool("coupling.damping");
    cfg.coupling.damping_velocity = Str("coupling.damping_velocity");
    cfg.coupling.deformed_iteration = Bool("coupling.deformed_iteration");
    cfg.coupling.kt_tolerance = Double("coupling.kt_tolerance");
    cfg.coupling.relaxation = Double("coupling.relaxation");
    cfg.coupling.max_iterations = Int("coupling.max_iterations");
    cfg.coupling.load_transfer = Str("coupling.load_transfer");
    cfg.unsteady.step_deg = Double("unsteady.step_deg");
    cfg.unsteady.min_revolutions = Int("unsteady.min_revolutions");
    cfg.unsteady.max_revolutions = Int("unsteady.max_revolutions");
    cfg.unsteady.periodic_tolerance = Double("unsteady.periodic_tolerance");
    cfg.unsteady.harmonics = Int("unsteady.harmonics");
    cfg.unsteady.vtu_every = Int("unsteady.vtu_every");
    cfg.coupling.time_domain = Bool("coupling.time_domain");
    cfg.coupling.hht_alpha = Double("coupling.hht_alpha");
    cfg.coupling.time_max_revolutions = Int("coupling.time_max_revolutions");
    cfg.coupling.time_periodic_tolerance = Double("coupling.time_periodic_tolerance");
    if (cfg.analysis == "unsteady" || (cfg.analysis == "hydroelastic" && cfg.coupling.time_domain)) {
      const int z = cfg.propeller ? cfg.propeller->blades : 1;
      const double per_blade = 360.0 / (z * cfg.unsteady.step_deg);
      if (std::abs(per_blade - std::round(per_blade)) > 1e-9 * per_blade) {
        std::ostringstream os;
        os << "the step " << cfg.unsteady.step_deg << " deg does not divide the blade spacing 360/Z = " << 360.0 / z
           << " deg (the key-blade method needs an integer number of steps per blade)";
        throw FailKey("unsteady.step_deg", os.str());
      }
      if (std::abs(cfg.mesh.wake.panel_angle_deg - cfg.unsteady.step_deg) > 1e-9 * cfg.unsteady.step_deg) {
        std::ostringstream os;
        os << "the unsteady wake needs one panel per step: set mesh.wake.panel_angle_deg to " << cfg.unsteady.step_deg
           << " (now " << cfg.mesh.wake.panel_angle_deg << ")";
        throw FailKey("mesh.wake.panel_angle_deg", os.str());
      }
    }
    if (Has("flow.wake_file")) {
      const std::filesystem::path rel = Str("flow.wake_file");
      const std::filesystem::path wf = rel.is_absolute() ? rel : file_.parent_path() / rel;
      if (const std::string problem = InputFileProblem(wf, kMaxTableFileBytes); !problem.empty())
        throw FailValue("flow.wake_file", -1, "cannot open the wake file '" + wf.string() + "': it " + problem);
      cfg.flow.wake_file = std::filesystem::absolute(wf).lexically_normal();
      cfg.flow.wake = std::make_shared<const WakeField>(ReadWakeFile(cfg.flow.wake_file));
    } else {
      cfg.flow.wake = std::make_shared<const WakeField>(WakeField::Uniform());
    }
    if (cfg.analysis == "optimize") {
      if (cfg.geometry_kind != GeometryKind::kPropeller)
        throw FailKey("case.analysis", "analysis 'optimize' needs geometry.kind: propeller");
      if (!cfg.mesh.wake.enabled)
        throw FailKey("mesh.wake.enabled", "analysis 'optimize' needs the trailing wake (mesh.wake.enabled: true)");
      if (!(cfg.flow.rpm > 0)) throw FailKey("flow.rpm", "analysis 'optimize' needs the shaft speed flow.rpm > 0");
    }
    cfg.optimize = BuildOptimize(cfg);
    if (cfg.analysis == "optimize" && cfg.optimize.force_enabled) {
      const double per_blade = 360.0 / (cfg.propeller->blades * cfg.unsteady.step_deg);
      if (std::abs(per_blade - std::round(per_blade)) > 1e-9 * per_blade)
        throw FailKey("unsteady.step_deg", "the step must divide the blade spacing 360/Z (force harmonic of the unsteady BEM)");
      if (std::abs(cfg.mesh.wake.panel_angle_deg - cfg.unsteady.step_deg) > 1e-9 * cfg.unsteady.step_deg)
        throw FailKey("mesh.wake.panel_angle_deg", "the unsteady wake needs one panel per step: set mesh.wake.panel_angle_deg to " +
                                                       FormatNumber(cfg.unsteady.step_deg));
    }
    cfg.output.cp_radii = DoubleList("output.cp_radii");
    if (Has("output.reference_csv")) {
      const std::filesystem::path rel = Str("output.reference_csv");
      const std::filesystem::path ref = rel.is_absolute() ? rel : file_.parent_path() / rel;
      // Read by the plot script; checked here so a bad file is refused before anything is written.
      if (const std::string problem = InputFileProblem(ref, kMaxTableFileBytes); !problem.empty())
        throw FailValue("output.reference_csv", -1, "cannot open '" + ref.string() + "': it " + problem);
      cfg.output.reference_csv = std::filesystem::absolute(ref).lexically_normal();
    }
    cfg.resolved = Resolve(cfg);
    return cfg;
  }

 private:
  // --- errors --------------------------------------------------------------------------------
  static int Line(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 0; }
  static int Col(const YAML::Mark& m) { return m.column >= 0 ? m.column + 1 : 0; }

  ConfigError Fail(const YAML::Node& at, const std::string& key, const std::string& message) const {
    YAML::Mark m = at.Mark();
    // yaml-cpp marks a missing value ("diameter:" then a line break) at the next token, often on
    // the next line: such an error is reported at its key.
    if ((m.line < 0 || at.IsNull()) && key_marks_.count(key)) m = key_marks_.at(key);
    return ConfigError(file_, Line(m), Col(m), key, message);
  }
  ConfigError FailAt(const YAML::Mark& m, const std::string& key, const std::string& message) const {
    return ConfigError(file_, Line(m), Col(m), key, message);
  }
  /// At the key itself, or the nearest parent present in the file.
  ConfigError FailKey(const std::string& key, const std::string& message) const {
    std::string p = key;
    while (!p.empty() && !key_marks_.count(p)) p = Parent(p);
    if (p.empty()) return ConfigError(file_, 1, 1, key, message);
    return FailAt(key_marks_.at(p), key, message);
  }
  /// At the value of a present key (its list element when index >= 0).
  ConfigError FailValue(const std::string& key, int index, const std::string& message) const {
    const YAML::Node& n = values_.at(key);
    const std::string shown = index >= 0 ? key + "[" + std::to_string(index) + "]" : key;
    if (index >= 0 && n.IsSequence() && index < static_cast<int>(n.size())) return Fail(n[index], shown, message);
    return Fail(n, shown, message);
  }
  ConfigError Missing(const std::string& key) const {
    const KeySpec* spec = FindKey(key);
    std::string msg = "required key is missing";
    if (spec && spec->type == KeyType::kEnum) msg += " (one of: " + Join(spec->allowed, ", ") + ")";
    if (spec && !spec->description.empty()) msg += "; " + spec->description;
    return FailKey(key, msg);
  }
  ConfigError LocateHere(const InputError& e) const {
    auto [raw, index] = SplitIndex(e.key());
    const std::string path = ToSchemaPath(raw, kind_);
    return Locator(file_, root_, csv_, csv_lines_).Error(path, index, e.what());
  }

  // --- phase 1: keys, types, ranges ------------------------------------------------------------
  void Walk(const YAML::Node& map, const std::string& path) {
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

  static std::string UnknownKeyMessage(const std::string& name, const std::string& parent) {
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

  void CheckValue(const KeySpec& spec, const YAML::Node& value, const std::string& path) const {
    if (spec.type == KeyType::kVariableList) {
      CheckVariables(value, path);
      return;
    }
    if (spec.type == KeyType::kDoubleList) {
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
      }
      return;
    }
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

  /// optimize.variables: a list of {name, quantity, index, mode, lower, upper}.
  void CheckVariables(const YAML::Node& list, const std::string& path) const {
    if (!list.IsSequence() || list.size() == 0)
      throw Fail(list, path, "expected a list of design variables ({name, quantity, index, mode, lower, upper}), got " + Describe(list));
    const std::vector<std::string> keys = {"name", "quantity", "index", "mode", "lower", "upper"};
    const std::vector<std::string> quantities = {"chord", "pitch", "skew", "rake", "camber", "thickness", "youngs_modulus"};
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string at = path + "[" + std::to_string(i) + "]";
      if (!item.IsMap()) throw Fail(item, at, "expected a mapping {name, quantity, index, mode, lower, upper}, got " + Describe(item));
      for (auto it = item.begin(); it != item.end(); ++it) {
        const YAML::Node k = it->first;
        const std::string name = k.IsScalar() ? k.Scalar() : "";
        if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
          std::string msg = "unknown key '" + name + "' of a design variable (allowed: " + Join(keys, ", ") + ")";
          const std::string guess = ClosestName(name, keys);
          if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
          throw Fail(k, at + "." + name, msg);
        }
        const YAML::Node v = it->second;
        const std::string key = at + "." + name;
        if (!v.IsScalar()) throw Fail(v, key, "expected a single value, got " + Describe(v));
        const std::string text = v.Scalar();
        if (name == "quantity" && std::find(quantities.begin(), quantities.end(), text) == quantities.end()) {
          std::string msg = "unknown quantity '" + text + "'; allowed: " + Join(quantities, ", ");
          const std::string guess = ClosestName(text, quantities);
          if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
          throw Fail(v, key, msg);
        }
        if (name == "mode" && text != "offset" && text != "scale" && text != "linear")
          throw Fail(v, key, "mode '" + text + "' is not one of: offset, scale, linear");
        if (name == "index") {
          const auto n = ParseIntText(text);
          if (!n || *n < -1) throw Fail(v, key, "expected a station index >= 0, or -1 for all stations, got '" + text + "'");
        }
        if (name == "lower" || name == "upper") {
          const auto d = ParseDoubleText(text);
          if (!d || !std::isfinite(*d)) throw Fail(v, key, "expected a finite number, got '" + text + "'");
        }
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
  }

  /// The checks of a design variable that need the blade: the start value (1 for scale, 0 for
  /// offset and linear) inside the bounds, the station index among the distribution's stations,
  /// Young's modulus only as a scale factor with a positive lower bound.
  void CheckVariableAgainstBlade(const OptimizeVariableConfig& v, const YAML::Node& item, const std::string& at,
                                 const RunConfig& cfg) const {
    const bool e = v.quantity == "youngs_modulus";
    if (e && v.mode != "scale")
      throw Fail(item["mode"] ? item["mode"] : item, at + ".mode", "youngs_modulus is a scale factor on E: use mode: scale");
    CheckVariableLimits(v, item, at, cfg);
    // The parametrization's checks (design_vector.hpp), reported at this entry's node.
    try {
      if (e) {
        CheckVariableBounds(v.name, v.lower, v.upper, true, at);
        if (!(v.lower > 0)) throw InputError(at + ".lower", "the scale of Young's modulus must stay above 0");
      } else if (cfg.propeller) {
        BladeVariable b;
        b.name = v.name;
        b.quantity = ParseBladeQuantity(v.quantity, at + ".quantity");
        b.index = v.index;
        b.mode = v.mode == "scale" ? BladeVariable::Mode::kScale : v.mode == "linear" ? BladeVariable::Mode::kLinear : BladeVariable::Mode::kOffset;
        b.lower = v.lower;
        b.upper = v.upper;
        CheckBladeVariable(b, *cfg.propeller, at);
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
  void CheckVariableLimits(const OptimizeVariableConfig& v, const YAML::Node& item, const std::string& at,
                           const RunConfig& cfg) const {
    // Assumption: a design study scales a blade quantity by less than 10 (the shipped studies use
    // 0.7-1.6); a larger factor leaves every range the schema allows for that quantity.
    constexpr double kMaxBladeScale = 10.0;
    static const std::map<std::string, std::string> key_of = {
        {"chord", "chord_over_D"}, {"pitch", "pitch_over_D"},   {"skew", "skew_deg"},
        {"rake", "rake_over_D"},   {"camber", "camber_over_c"}, {"thickness", "thickness"}};
    const bool e = v.quantity == "youngs_modulus";
    const std::string path =
        e ? std::string("material.youngs_modulus") : std::string(kDistributions) + "." + key_of.at(v.quantity);
    const KeySpec& spec = *FindKey(path);
    HF_VERIFY(spec.min && spec.max, "no finite range for " << spec.path);
    double lo = 0.0, hi = 0.0;
    std::string why;
    if (e) {
      lo = spec.min->value / cfg.material.youngs_modulus;
      hi = spec.max->value / cfg.material.youngs_modulus;
      why = "E = " + FormatNumber(cfg.material.youngs_modulus) + " Pa times the scale must stay in " +
            spec.RangeText() + " Pa (material.youngs_modulus)";
    } else if (v.mode == "scale") {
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

  /// The optimize.* keys (analysis: optimize), after the schema checks.
  OptimizeConfig BuildOptimize(const RunConfig& cfg) const {
    OptimizeConfig o;
    o.driver = Str("optimize.driver");
    o.compare_driver = Str("optimize.compare_driver") == "none" ? "" : Str("optimize.compare_driver");
    o.objective = Str("optimize.objective");
    o.stress = Str("optimize.stress");
    o.ks_rho = Double("optimize.ks_rho");
    o.max_evaluations = Int("optimize.max_evaluations");
    o.ftol_rel = Double("optimize.ftol_rel");
    o.xtol_rel = Double("optimize.xtol_rel");
    o.ipopt_tol = Double("optimize.ipopt_tol");
    o.constraint_tolerance = Double("optimize.constraint_tolerance");
    o.gradient_scheme = Str("optimize.gradient.scheme");
    o.gradient_step = Double("optimize.gradient.step");
    o.analytic_frequencies = Bool("optimize.gradient.analytic_frequencies");
    o.threads = Int("optimize.gradient.threads");
    o.kt_mode = Str("optimize.kt.mode");
    o.kt_tolerance = Double("optimize.kt.tolerance");
    o.kt_target = Double("optimize.kt.target");
    o.ks_max_ratio = Double("optimize.ks_stress.max_ratio");
    o.mass_max_ratio = Double("optimize.mass.max_ratio");
    o.force_enabled = Bool("optimize.force_harmonic.enabled");
    o.force_order = Int("optimize.force_harmonic.order");
    o.force_component = Str("optimize.force_harmonic.component");
    o.force_bearing = Bool("optimize.force_harmonic.bearing");
    o.force_max_ratio = Double("optimize.force_harmonic.max_ratio");
    o.frequencies = Bool("optimize.frequencies.enabled");
    o.margin = Double("optimize.frequencies.margin");
    o.rpm_min = Double("optimize.frequencies.rpm_min");
    o.rpm_max = Double("optimize.frequencies.rpm_max");
    auto ints = [&](const std::string& key) {
      std::vector<int> out;
      const std::vector<double> v = DoubleList(key);
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i] != std::round(v[i])) {
          if (Has(key)) throw FailValue(key, static_cast<int>(i), "expected a whole number, got " + FormatNumber(v[i]));
        }
        out.push_back(static_cast<int>(std::lround(v[i])));
      }
      return out;
    };
    o.modes = ints("optimize.frequencies.modes");
    o.shaft_orders = ints("optimize.frequencies.shaft_orders");
    o.blade_orders = ints("optimize.frequencies.blade_orders");
    const double rpm = cfg.flow.rpm;
    const double lo = o.rpm_min > 0 ? o.rpm_min : rpm, hi = o.rpm_max > 0 ? o.rpm_max : rpm;
    if (o.frequencies && !(lo <= rpm && rpm <= hi)) {
      std::ostringstream os;
      os << "the operating range [" << lo << ", " << hi << "] rev/min must contain flow.rpm = " << rpm;
      throw FailKey(Has("optimize.frequencies.rpm_min") ? "optimize.frequencies.rpm_min" : "optimize.frequencies.rpm_max", os.str());
    }
    if (Has("optimize.variables")) {
      const YAML::Node& list = values_.at("optimize.variables");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const YAML::Node item = list[i];
        OptimizeVariableConfig v;
        v.name = item["name"].Scalar();
        v.quantity = item["quantity"].Scalar();
        v.index = item["index"] ? static_cast<int>(*ParseIntText(item["index"].Scalar())) : -1;
        v.mode = item["mode"] ? item["mode"].Scalar() : (v.quantity == "youngs_modulus" ? "scale" : "offset");
        v.lower = *ParseDoubleText(item["lower"].Scalar());
        v.upper = *ParseDoubleText(item["upper"].Scalar());
        CheckVariableAgainstBlade(v, item, "optimize.variables[" + std::to_string(i) + "]", cfg);
        o.variables.push_back(v);
      }
    }
    const bool needs_force = o.objective == "force_harmonic" || o.force_max_ratio > 0;
    if (cfg.analysis == "optimize") {
      if (o.variables.empty()) throw Missing("optimize.variables");
      if (needs_force && !o.force_enabled)
        throw FailKey("optimize.force_harmonic.enabled",
                      "the force-harmonic functional needs optimize.force_harmonic.enabled: true (and flow.wake_file)");
    }
    return o;
  }

  void CheckNumber(const KeySpec& spec, const YAML::Node& value, const std::string& path, bool integer) const {
    if (!value.IsScalar()) {
      throw Fail(value, path, std::string("expected ") + (integer ? "an integer" : "a number") + ", got " +
                                  Describe(value));
    }
    const std::string& s = value.Scalar();
    double v = 0.0;
    if (integer) {
      auto i = ParseIntText(s);
      if (!i && LooksLikeInteger(s)) throw Fail(value, path, OutOfRange(spec, s));  // beyond 64 bits
      if (!i) {
        throw Fail(value, path,
                   std::string("expected an integer, got '") + s + "'" + (ParseDoubleText(s) ? " (not a whole number)" : ""));
      }
      if (std::llabs(*i) > kMaxInt) throw Fail(value, path, OutOfRange(spec, s));
      v = static_cast<double>(*i);
    } else {
      switch (ParseDoubleChecked(s, &v)) {
        case NumberText::kOverflow: throw Fail(value, path, OutOfRange(spec, s));
        case NumberText::kInvalid: throw Fail(value, path, "expected a number, got '" + s + "'");
        case NumberText::kValue: break;
      }
      if (!std::isfinite(v)) throw Fail(value, path, "expected a finite number, got '" + s + "'");
    }
    if (!spec.InRange(v)) throw Fail(value, path, OutOfRange(spec, s));
    if (spec.even && static_cast<long long>(v) % 2 != 0) throw Fail(value, path, "value " + s + " must be even");
  }

  /// "value TEXT is outside the allowed range [a, b]" (the schema's range without "even, ").
  static std::string OutOfRange(const KeySpec& spec, const std::string& text) {
    std::string range = spec.RangeText();
    if (StartsWith(range, "even, ")) range = range.substr(6);
    if (range.empty()) return "value " + text + " is too large";
    return "value " + text + " is outside the allowed range " + range;
  }

  // --- typed access (value as given, or the schema default) -----------------------------------
  bool Has(const std::string& path) const { return values_.count(path) > 0; }
  std::string Text(const std::string& path) const {
    if (Has(path)) return values_.at(path).Scalar();
    const KeySpec* spec = FindKey(path);
    HF_VERIFY(spec, "no schema key " << path);
    return spec->default_value;
  }
  std::string Str(const std::string& path) const { return Text(path); }
  double Double(const std::string& path) const {
    auto v = ParseDoubleText(Text(path));
    HF_VERIFY(v, "bad default of " << path);
    return *v;
  }
  int Int(const std::string& path) const {
    auto v = ParseIntText(Text(path));
    HF_VERIFY(v, "bad default of " << path);
    return static_cast<int>(*v);
  }
  /// A list of numbers as given, or the schema default ("[a, b, c]").
  std::vector<double> DoubleList(const std::string& path) const {
    std::vector<double> out;
    const YAML::Node list = Has(path) ? values_.at(path) : YAML::Load(Text(path));
    for (const auto& item : list) {
      auto v = ParseDoubleText(item.Scalar());
      HF_VERIFY(v, "bad list value of " << path);
      out.push_back(*v);
    }
    return out;
  }
  bool Bool(const std::string& path) const {
    auto v = ParseBoolText(Text(path));
    HF_VERIFY(v, "bad default of " << path);
    return *v;
  }

  /// case.name, or the file stem that stands for it (CaseNameProblem).
  void CheckName(const std::string& name) const {
    const std::string problem = CaseNameProblem(name);
    if (problem.empty()) return;
    if (Has("case.name")) throw FailValue("case.name", -1, problem);
    throw ConfigError(file_, 0, 0, "case.name",
                      "the file name '" + Printable(name) + "' cannot be the default case name: " + problem +
                          "; set case.name in the file");
  }

  // --- phase 2: propeller tables --------------------------------------------------------------
  Tables ReadTables() {
    const std::string d = std::string(kDistributions) + ".";
    const std::vector<std::string> names = {"r_over_R",    "chord_over_D",  "pitch_over_D", "skew_deg",
                                            "rake_over_D", "camber_over_c", "thickness"};
    bool any_inline = false;
    for (const std::string& n : names) any_inline = any_inline || Has(d + n);
    if (Has(kDistributionsFile)) {
      if (any_inline || key_marks_.count(kDistributions)) {
        throw FailKey(kDistributionsFile,
                      "give either distributions_file or the inline lists of 'distributions', not both");
      }
      return ReadCsv();
    }
    if (!key_marks_.count(kDistributions)) {
      throw FailKey(kDistributions,
                    "required: the radial distributions (inline lists r_over_R, chord_over_D, pitch_over_D, "
                    "thickness, ...) or distributions_file");
    }
    for (const char* n : {"r_over_R", "chord_over_D", "pitch_over_D", "thickness"}) {
      if (!Has(d + n)) throw Missing(d + n);
    }
    Tables t;
    const std::size_t count = values_.at(d + "r_over_R").size();
    const int r_line = Line(values_.at(d + "r_over_R").Mark());
    for (const std::string& n : names) {
      const std::string path = d + n;
      std::vector<std::string> text;
      if (Has(path)) {
        const YAML::Node& list = values_.at(path);
        if (list.size() != count) {
          throw Fail(list, path,
                     "has " + std::to_string(list.size()) + " values but r_over_R (line " + std::to_string(r_line) +
                         ") has " + std::to_string(count) + "; all distributions need one value per station");
        }
        for (std::size_t i = 0; i < list.size(); ++i) text.push_back(list[i].Scalar());
      } else {
        text.assign(count, "0");
      }
      t.text[n] = text;
    }
    FillNumbers(t);
    return t;
  }

  static void FillNumbers(Tables& t) {
    auto num = [&](const std::string& n) {
      std::vector<double> v;
      for (const std::string& s : t.text.at(n)) v.push_back(*ParseDoubleText(s));
      return v;
    };
    t.r = num("r_over_R");
    t.chord = num("chord_over_D");
    t.pitch = num("pitch_over_D");
    t.skew = num("skew_deg");
    t.rake = num("rake_over_D");
    t.camber = num("camber_over_c");
    t.thickness = num("thickness");
  }

  Tables ReadCsv() {
    const YAML::Node& node = values_.at(kDistributionsFile);
    const std::filesystem::path rel = node.Scalar();
    const std::filesystem::path path = rel.is_absolute() ? rel : file_.parent_path() / rel;
    std::string content;
    if (const std::string problem = ReadInputFile(path, kMaxTableFileBytes, &content); !problem.empty())
      throw Fail(node, kDistributionsFile, "cannot open '" + path.string() + "': it " + problem);
    std::istringstream in(content);
    const bool over_d = Str("geometry.propeller.thickness_reference") == "diameter";
    // CSV column -> schema list name, and whether the column is required.
    const std::vector<std::tuple<std::string, std::string, bool>> columns = {
        {"r_R", "r_over_R", true},         {"c_D", "chord_over_D", true},
        {"P_D", "pitch_over_D", true},     {"skew_deg", "skew_deg", false},
        {"rake_D", "rake_over_D", false},  {over_d ? "tmax_D" : "tmax_c", "thickness", true},
        {"fmax_c", "camber_over_c", false}};
    const std::string key = kDistributionsFile;
    std::vector<std::string> header;
    std::map<std::string, int> index;
    Tables t;
    for (const auto& c : columns) t.text[std::get<1>(c)];
    std::string line;
    int line_no = 0, header_line = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const auto first = line.find_first_not_of(" \t");
      if (first == std::string::npos || line[first] == '#') continue;
      // Split on commas, remembering each field's column.
      std::vector<std::pair<std::string, int>> fields;
      std::size_t start = 0;
      while (true) {
        const std::size_t comma = line.find(',', start);
        std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const auto a = f.find_first_not_of(" \t");
        const auto b = f.find_last_not_of(" \t");
        fields.emplace_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1),
                            static_cast<int>(start + (a == std::string::npos ? 0 : a)) + 1);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (header.empty()) {
        header_line = line_no;
        for (std::size_t i = 0; i < fields.size(); ++i) {
          header.push_back(fields[i].first);
          index[fields[i].first] = static_cast<int>(i);
        }
        for (const auto& [col, name, required] : columns) {
          if (required && !index.count(col)) {
            std::string msg = "column '" + col + "' is missing from the header (" + Join(header, ",") + ")";
            if (col == "tmax_c" && index.count("tmax_D")) msg += "; the file gives tmax_D: set thickness_reference: diameter";
            if (col == "tmax_D" && index.count("tmax_c")) msg += "; the file gives tmax_c: set thickness_reference: chord";
            throw ConfigError(path, line_no, 1, key, msg);
          }
        }
        continue;
      }
      if (fields.size() != header.size()) {
        throw ConfigError(path, line_no, 1, key,
                          "row has " + std::to_string(fields.size()) + " fields but the header has " +
                              std::to_string(header.size()));
      }
      const int station = static_cast<int>(csv_lines_.size());
      for (const auto& [col, name, required] : columns) {
        auto it = index.find(col);
        if (it == index.end()) {
          t.text[name].push_back("0");
          continue;
        }
        const auto& [text, column] = fields[static_cast<std::size_t>(it->second)];
        const std::string at = "column '" + col + "', station " + std::to_string(station) + ": ";
        double v = 0.0;
        const NumberText parsed = ParseDoubleChecked(text, &v);
        const KeySpec& spec = *FindKey(std::string(kDistributions) + "." + name);
        // The same range as the inline list (schema.cpp), so a table cannot bring in what the case
        // could not.
        const bool finite = parsed == NumberText::kValue && std::isfinite(v);
        if (parsed == NumberText::kOverflow || (finite && !spec.InRange(v))) {
          throw ConfigError(path, line_no, column, key, at + OutOfRange(spec, text) + " (" + spec.path + ")");
        }
        if (!finite) {
          throw ConfigError(path, line_no, column, key, at + "expected a number, got '" + text + "'");
        }
        t.text[name].push_back(FormatNumber(v));
      }
      csv_lines_.push_back(line_no);
    }
    if (header.empty()) throw Fail(node, key, "'" + path.string() + "' holds no header line");
    if (csv_lines_.size() < 2) {
      throw ConfigError(path, header_line, 1, key, "at least 2 stations are needed, the file gives " +
                                                       std::to_string(csv_lines_.size()));
    }
    csv_ = path;
    FillNumbers(t);
    return t;
  }

  PropellerParams BuildPropeller(const Tables& t, const std::string& name) const {
    const std::string p = "geometry.propeller.";
    const std::string d = std::string(kDistributions) + ".";
    auto station_error = [&](int i, const std::string& msg) {
      if (!csv_.empty()) {
        return ConfigError(csv_, csv_lines_[static_cast<std::size_t>(i)], 1,
                           d + "r_over_R[" + std::to_string(i) + "]", msg);
      }
      return FailValue(d + "r_over_R", i, msg);
    };
    if (t.r.size() < 2) throw station_error(0, "at least 2 stations are needed");
    for (std::size_t i = 1; i < t.r.size(); ++i) {
      if (!(t.r[i] > t.r[i - 1])) {
        // Needed before the interpolants can be built (PropellerParams::Validate sees built ones).
        throw station_error(static_cast<int>(i), "r/R must increase strictly from station to station: r_over_R[" +
                                                     std::to_string(i) + "] = " + FormatNumber(t.r[i]) +
                                                     " follows r_over_R[" + std::to_string(i - 1) +
                                                     "] = " + FormatNumber(t.r[i - 1]));
      }
    }
    PropellerParams prop;
    prop.name = name;
    prop.blades = Int(p + "blades");
    prop.diameter = Double(p + "diameter");
    prop.hub_ratio = Double(p + "hub_ratio");
    prop.tip_cut = Double(p + "tip_cut");
    if (!(prop.tip_cut > prop.hub_ratio)) {
      const std::string msg = "tip_cut = " + FormatNumber(prop.tip_cut) + " must be greater than hub_ratio = " +
                              FormatNumber(prop.hub_ratio);
      if (Has(p + "tip_cut")) throw FailValue(p + "tip_cut", -1, msg);
      throw FailValue(p + "hub_ratio", -1, msg);
    }
    prop.thickness_over_diameter = Str(p + "thickness_reference") == "diameter";
    const DistributionKind kind = ParseDistributionKind(Str(p + "interpolation"), p + "interpolation");
    auto make = [&](const std::vector<double>& v, const std::string& list) {
      try {
        return RadialDistribution(kind, t.r, v);
      } catch (const Error& e) {
        throw InputError(d + list, std::string("cannot build the distribution: ") + e.what());
      }
    };
    prop.chord = make(t.chord, "chord_over_D");
    prop.pitch = make(t.pitch, "pitch_over_D");
    prop.skew_deg = make(t.skew, "skew_deg");
    prop.rake = make(t.rake, "rake_over_D");
    prop.camber = make(t.camber, "camber_over_c");
    prop.thickness = make(t.thickness, "thickness");
    prop.section = SectionShape(ParseThicknessForm(Str(p + "section.thickness"), p + "section.thickness"),
                                ParseMeanlineForm(Str(p + "section.meanline"), p + "section.meanline"),
                                Str(p + "section.trailing_edge") == "closed");
    prop.Validate();
    return prop;
  }

  FoilParams BuildFoil(const std::string& name) const {
    const std::string f = "geometry.foil.";
    FoilParams foil;
    foil.name = name;
    foil.span = Double(f + "span");
    foil.chord = Double(f + "chord");
    foil.planform = ParsePlanform(Str(f + "planform"), f + "planform");
    foil.tip_cut = Double(f + "tip_cut");
    foil.thickness_over_chord = Double(f + "thickness_over_chord");
    foil.thickness = Double(f + "thickness");
    foil.camber_over_chord = Double(f + "camber_over_chord");
    foil.twist_deg = Double(f + "twist_deg");
    foil.section = SectionShape(ParseThicknessForm(Str(f + "section.thickness"), f + "section.thickness"),
                                ParseMeanlineForm(Str(f + "section.meanline"), f + "section.meanline"),
                                Str(f + "section.trailing_edge") == "closed");
    foil.Validate();
    return foil;
  }

  MeshOptions BuildMesh() const {
    MeshOptions m;
    m.chordwise_panels = Int("mesh.chordwise_panels");
    m.spanwise_panels = Int("mesh.spanwise_panels");
    m.chordwise_spacing = ParseSpacing(Str("mesh.chordwise_spacing"), "mesh.chordwise_spacing");
    m.spanwise_spacing = ParseSpacing(Str("mesh.spanwise_spacing"), "mesh.spanwise_spacing");
    m.root_cap = Bool("mesh.root_cap");
    m.wake.enabled = Bool("mesh.wake.enabled");
    m.wake.revolutions = Double("mesh.wake.revolutions");
    m.wake.panel_angle_deg = Double("mesh.wake.panel_angle_deg");
    m.wake.pitch = Str("mesh.wake.pitch");
    m.wake.pitch_over_D = Double("mesh.wake.pitch_over_D");
    for (auto [key, dest] : {std::pair{"mesh.wake.table_r_over_R", &m.wake.table_r_over_R},
                             std::pair{"mesh.wake.table_pitch_over_D", &m.wake.table_pitch_over_D}})
      if (Has(key))
        for (const auto& item : values_.at(key)) dest->push_back(*ParseDoubleText(item.as<std::string>()));
    m.hub.enabled = Bool("mesh.hub.enabled");
    m.hub.upstream_over_D = Double("mesh.hub.upstream_over_D");
    m.hub.downstream_over_D = Double("mesh.hub.downstream_over_D");
    m.hub.nose_over_D = Double("mesh.hub.nose_over_D");
    m.hub.circumferential_panels = Int("mesh.hub.circumferential_panels");
    m.hub.upstream_panels = Int("mesh.hub.upstream_panels");
    m.hub.downstream_panels = Int("mesh.hub.downstream_panels");
    m.fe_element = ParseFeElement(Str("mesh.fe.element"), "mesh.fe.element");
    m.fe_layers = Int("mesh.fe.layers");
    m.Validate();
    return m;
  }

  // --- the resolved configuration -------------------------------------------------------------
  YAML::Node Resolve(const RunConfig& cfg) const {
    YAML::Node out(YAML::NodeType::Map);
    const bool propeller = cfg.geometry_kind == GeometryKind::kPropeller;
    for (const KeySpec& k : Schema()) {
      if (StartsWith(k.path, propeller ? "geometry.foil." : "geometry.propeller.")) continue;
      if (k.path == kDistributionsFile) continue;  // the tables are written inline instead
      if (StartsWith(k.path, "mesh.wake.table_") && !Has(k.path)) continue;  // optional, no default
      if (k.path == "output.reference_csv" && cfg.output.reference_csv.empty()) continue;  // optional
      if (k.path == "flow.wake_file" && cfg.flow.wake_file.empty()) continue;  // optional: uniform inflow
      if (k.path == "optimize.compare_driver" && cfg.optimize.compare_driver.empty()) continue;  // optional
      if (k.path == "optimize.variables" && cfg.optimize.variables.empty()) continue;
      YAML::Node value;
      if (k.path == "optimize.variables") {
        value = YAML::Node(YAML::NodeType::Sequence);
        for (const OptimizeVariableConfig& v : cfg.optimize.variables) {
          YAML::Node item(YAML::NodeType::Map);
          item["name"] = v.name;
          item["quantity"] = v.quantity;
          item["index"] = std::to_string(v.index);
          item["mode"] = v.mode;
          item["lower"] = FormatNumber(v.lower);
          item["upper"] = FormatNumber(v.upper);
          item.SetStyle(YAML::EmitterStyle::Flow);
          value.push_back(item);
        }
      } else if (k.path == "flow.wake_file") {
        value = cfg.flow.wake_file.string();  // absolute, as reference_csv
      } else if (k.path == "output.reference_csv") {
        value = cfg.output.reference_csv.string();  // absolute: the resolved file runs from anywhere
      } else if (k.path == "flow.advance_ratios" || k.path == "output.cp_radii") {
        value = YAML::Node(YAML::NodeType::Sequence);
        for (double v : k.path == "flow.advance_ratios" ? cfg.flow.advance_ratios : cfg.output.cp_radii)
          value.push_back(FormatNumber(v));
        value.SetStyle(YAML::EmitterStyle::Flow);
      } else if (k.type == KeyType::kDoubleList) {
        value = YAML::Node(YAML::NodeType::Sequence);
        if (StartsWith(k.path, "mesh.wake.")) {  // optional wake pitch table
          if (Has(k.path))
            for (const auto& item : values_.at(k.path)) value.push_back(item.as<std::string>());
        } else if (StartsWith(k.path, "optimize.")) {
          const std::vector<int>& v = k.path == "optimize.frequencies.modes"          ? cfg.optimize.modes
                                      : k.path == "optimize.frequencies.shaft_orders" ? cfg.optimize.shaft_orders
                                                                                      : cfg.optimize.blade_orders;
          for (int i : v) value.push_back(std::to_string(i));
        } else {
          for (const std::string& s : tables_.text.at(LastComponent(k.path))) value.push_back(s);
        }
        value.SetStyle(YAML::EmitterStyle::Flow);
      } else if (k.path == "case.name") {
        value = cfg.name;
      } else {
        value = Text(k.path);
      }
      YAML::Node cur = out;
      const std::vector<std::string> comps = SplitPath(k.path);
      for (std::size_t i = 0; i + 1 < comps.size(); ++i) {
        YAML::Node next = cur[comps[i]];
        cur.reset(next);
      }
      cur[comps.back()] = value;
    }
    return out;
  }

  std::filesystem::path file_;
  YAML::Node root_;
  std::map<std::string, YAML::Node> values_;     // leaf keys present in the file
  std::map<std::string, YAML::Mark> key_marks_;  // every key present (leaves and sections)
  GeometryKind kind_ = GeometryKind::kPropeller;
  std::filesystem::path csv_;
  std::vector<int> csv_lines_;
  Tables tables_;
};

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

std::string InputFileProblem(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);  // follows symbolic links
  if (st.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be read (" + ec.message() + ")";
  switch (st.type()) {
    case std::filesystem::file_type::regular: break;
    case std::filesystem::file_type::directory: return "is a directory, not a file";
    case std::filesystem::file_type::character: return "is a character device, not a regular file";
    case std::filesystem::file_type::block: return "is a block device, not a regular file";
    case std::filesystem::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case std::filesystem::file_type::socket: return "is a socket, not a regular file";
    default: return "is not a regular file";
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (size > max_bytes) {
    return "is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes >> 20) +
           " MiB for this file";
  }
  return "";
}

std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string* text) {
  if (std::string problem = InputFileProblem(path, max_bytes); !problem.empty()) return problem;
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be opened";
  text->clear();
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text->append(buf, static_cast<std::size_t>(in.gcount()));
    // A regular file may still be endless (some /proc and /sys files report size 0) or grow.
    if (text->size() > max_bytes) {
      return "holds more than the limit of " + std::to_string(max_bytes >> 20) + " MiB for this file";
    }
  }
  if (in.bad()) return "cannot be read";
  return "";
}

std::string CaseNameProblem(const std::string& name) {
  const std::string allowed =
      " (a case name becomes the output folder: ASCII letters, digits, '-', '_', '+', '.' and spaces, "
      "starting with a letter, a digit or '_', not ending with a space, at most " +
      std::to_string(kMaxCaseNameBytes) + " bytes)";
  if (name.empty()) return "the case name is empty" + allowed;
  if (name.size() > kMaxCaseNameBytes) {
    return "the case name has " + std::to_string(name.size()) + " bytes, more than " +
           std::to_string(kMaxCaseNameBytes) + allowed;
  }
  const auto is_alnum = [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    const std::string at = " at byte " + std::to_string(i + 1);
    char code[16];
    if (c < 0x20 || c == 0x7f) {
      std::snprintf(code, sizeof code, "0x%02X", c);
      return std::string("control character ") + code + at + " is not allowed" + allowed;
    }
    if (c >= 0x80) {
      const auto [cp, n] = DecodeUtf8(name, i);
      if (n == 0) {
        std::snprintf(code, sizeof code, "0x%02X", c);
        return std::string("the case name is not valid UTF-8 (byte ") + code + at + ")" + allowed;
      }
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(cp));
      return std::string("non-ASCII character ") + code + at + " is not allowed" + allowed;
    }
    if (!is_alnum(c) && c != '-' && c != '_' && c != '+' && c != '.' && c != ' ') {
      return std::string("character '") + static_cast<char>(c) + "'" + at + " is not allowed" + allowed;
    }
  }
  const auto first = static_cast<unsigned char>(name.front());
  if (!is_alnum(first) && first != '_') {
    return std::string("the case name starts with '") + name.front() + "'" + allowed;
  }
  if (name.back() == ' ') return "the case name ends with a space" + allowed;
  return "";
}

RunConfig LoadRunConfig(const std::filesystem::path& path) {
  std::string text;
  if (std::string problem = ReadInputFile(path, kMaxCaseFileBytes, &text); !problem.empty()) {
    throw ConfigError(path, 0, 0, "", "cannot open the case file: it " + problem);
  }
  return LoadRunConfigFromString(text, path);
}

RunConfig LoadRunConfigFromString(const std::string& yaml, const std::filesystem::path& source) {
  return Loader(yaml, source).Load();
}

ConfigError LocateInputError(const RunConfig& config, const InputError& error) {
  auto [raw, index] = SplitIndex(error.key());
  const std::string path = ToSchemaPath(raw, config.geometry_kind);
  return Locator(config.source, config.document, config.distributions_file, config.distributions_file_lines)
      .Error(path, index, error.what());
}

std::string ResolvedYaml(const RunConfig& config) {
  YAML::Emitter em;
  em.SetIndent(2);
  em << config.resolved;
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": resolved configuration of " << config.source.string() << "\n"
     << "# Every key of the schema that applies to this case, with its default filled in\n"
     << "# (hydroflex schema lists them). Runnable as it stands: hydroflex run config.resolved.yaml\n"
     << em.c_str() << "\n";
  return os.str();
}

}  // namespace hf

/// \file schema.hpp
/// \brief The one table of every key a hydroflex case file may hold (docs/conventions.md 9.6).
///
/// Each key has a dotted path ("mesh.fe.layers"), a type, a default, units, an allowed range and a
/// one-line description. The loader (load.hpp) walks a YAML document against this table: a key not in
/// it is an error (with the closest allowed key suggested), and every value is checked for its type
/// and range before the parametrization structs see it. `hydroflex schema [--markdown]` prints the
/// table; nothing else documents the keys, so the documentation cannot drift from the code.
///
/// Each default has one source: the in-class value of the struct field the key is stored in
/// (RunConfig's module option structs: MeshOptions, SteadyOptions, PropellerEvaluationOptions, ...;
/// the parametrization's PropellerParams and FoilParams), read when the table is built. A key bound
/// to its field (KeySpec::store, value) needs no other code: the loader stores a value given in the
/// file there, and the resolved configuration reads it back.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace YAML {
class Node;
}

namespace hf {

struct RunConfig;

/// Value type of a schema key.
enum class KeyType { kInt, kDouble, kBool, kString, kEnum, kDoubleList, kVariableList };

/// Name of a key type as printed by `hydroflex schema` ("int", "double", "bool", "string", "enum",
/// "list of doubles", "list of design variables").
std::string ToString(KeyType t);

/// One bound of an allowed interval.
struct Bound {
  double value = 0.0;
  bool inclusive = true;
};

/// Specification of one key of the case file.
struct KeySpec {
  std::string path;                  ///< dotted key path, e.g. "geometry.propeller.blades"
  KeyType type = KeyType::kDouble;
  /// Default as YAML text ("40", "cosine", "true"); empty when the key is required or its default
  /// is derived (see default_note).
  std::string default_value;
  /// Human wording of a derived default ("file stem", "zeros", "none"); printed instead of
  /// default_value when set.
  std::string default_note;
  bool required = false;             ///< required (within its geometry.kind branch)
  std::string units;                 ///< SI units or "-" for dimensionless, "" for none
  std::optional<Bound> min;          ///< lower bound (numbers; list elements for lists)
  std::optional<Bound> max;          ///< upper bound
  /// Key whose value is the lower bound instead of `min` (e.g. tip_cut > hub_ratio); "" for none.
  std::string min_key;
  bool even = false;                 ///< integers: must be even
  std::vector<std::string> allowed;  ///< enum: the allowed strings
  std::string description;           ///< one line
  bool integers = false;             ///< lists: whole numbers only
  /// The field of RunConfig the key is stored in (set by the schema's Field builder; empty for the
  /// keys the loader reads itself: case.name, geometry, files, design variables). `store` writes a
  /// value given in the file (already checked against type and range), `value` gives the field's
  /// value as YAML (the resolved configuration).
  std::function<void(RunConfig&, const YAML::Node&)> store;
  std::function<YAML::Node(const RunConfig&)> value;

  /// The allowed range as text: "[1, 12]", "(0, inf)", "even, >= 4", "(hub_ratio, 1]", or the enum
  /// values joined by '|'. Empty when unrestricted.
  std::string RangeText() const;
  /// The default as printed ("40", "cosine", "(required)", "file stem").
  std::string DefaultText() const;
  /// True when `v` lies in [min, max] (the min_key bound is not checked here).
  bool InRange(double v) const;
};

/// The schema: every key, in the order the documentation prints them.
const std::vector<KeySpec>& Schema();

/// The key with this exact dotted path, or nullptr.
const KeySpec* FindKey(std::string_view path);

/// True when `path` names a section (a mapping) of the schema, e.g. "mesh.wake"; "" is the root.
bool IsSection(std::string_view path);

/// Names (last path component) of the keys and sections directly below section `path`.
std::vector<std::string> ChildNames(std::string_view path);

/// Shortest text that reads back as exactly `v` ("0.3048", "7.5e+10", "inf").
std::string FormatNumber(double v);

/// Levenshtein edit distance between two strings (insertions, deletions, substitutions).
int EditDistance(std::string_view a, std::string_view b);

/// The schema as an aligned plain-text table (hydroflex schema).
std::string SchemaTable();
/// The schema as a GitHub Markdown table (hydroflex schema --markdown, docs/config.md).
std::string SchemaMarkdown();

}  // namespace hf

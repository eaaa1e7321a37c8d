/// \file key_binding.hpp
/// \brief How a schema key is tied to the RunConfig field it is stored in (the schema's Field
/// builder, schema.cpp): one accessor gives the key its default (the field's in-class value), its
/// allowed names (an enumeration's name table), the loader's store and the resolved file's value.
///
/// The accessor is a generic lambda returning a reference to the field, so that one expression
/// serves a RunConfig and a const RunConfig:
///
///   [](auto& c) -> auto& { return c.evaluation.bem.kutta_tolerance; }
///
/// Value types: double, int, bool, std::string, std::vector<double>, std::vector<int>, an
/// enumeration with a NameTable (parametrization/core/enum_table.hpp), or a bool or int stored
/// through an explicit name table (FieldCodec with `table`). Internal to the loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "parametrization/core/enum_table.hpp"
#include "parametrization/core/error.hpp"
#include "studies/config/scalar_text.hpp"
#include "studies/config/schema.hpp"

namespace hf::config_detail {

/// The key type a field type is read as.
template <class V>
constexpr KeyType KeyTypeOf() {
  if constexpr (std::is_same_v<V, bool>) return KeyType::kBool;
  else if constexpr (std::is_same_v<V, int>) return KeyType::kInt;
  else if constexpr (std::is_same_v<V, double>) return KeyType::kDouble;
  else if constexpr (std::is_same_v<V, std::string>) return KeyType::kString;
  else if constexpr (std::is_enum_v<V>) return KeyType::kEnum;
  else return KeyType::kDoubleList;  // std::vector<double>, std::vector<int>
}

/// Text of a field value as the schema prints its default and the resolved file writes it.
template <class V>
YAML::Node FieldNode(const V& v) {
  if constexpr (std::is_same_v<V, bool>) {
    return YAML::Node(v ? "true" : "false");
  } else if constexpr (std::is_same_v<V, int>) {
    return YAML::Node(std::to_string(v));
  } else if constexpr (std::is_same_v<V, double>) {
    return YAML::Node(FormatNumber(v));
  } else if constexpr (std::is_same_v<V, std::string>) {
    return YAML::Node(v);
  } else if constexpr (std::is_enum_v<V>) {
    return YAML::Node(ToName(v));
  } else {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const auto& x : v) list.push_back(FieldNode(x));
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  }
}

/// The default text of a field: a scalar's text, a list as "[a, b]".
template <class V>
std::string FieldText(const V& v) {
  if constexpr (KeyTypeOf<V>() != KeyType::kDoubleList) {
    return FieldNode(v).Scalar();
  } else {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FieldNode(v[i]).Scalar();
    return s + "]";
  }
}

/// A value the walk over the schema has checked (walk_schema.cpp), as the field's type.
template <class V>
V ParseField(const YAML::Node& n) {
  if constexpr (std::is_same_v<V, bool>) {
    return *ParseBoolText(n.Scalar());
  } else if constexpr (std::is_same_v<V, int>) {
    return static_cast<int>(*ParseIntText(n.Scalar()));
  } else if constexpr (std::is_same_v<V, double>) {
    return *ParseDoubleText(n.Scalar());
  } else if constexpr (std::is_same_v<V, std::string>) {
    return n.Scalar();
  } else if constexpr (std::is_enum_v<V>) {
    const auto v = FromName<V>(n.Scalar());
    HF_VERIFY(v, "unchecked name '" << n.Scalar() << "'");
    return *v;
  } else {
    V out;
    for (const auto& item : n) {
      const double x = *ParseDoubleText(item.Scalar());
      out.push_back(static_cast<typename V::value_type>(std::is_integral_v<typename V::value_type> ? std::lround(x) : x));
    }
    return out;
  }
}

/// Ties `spec` to the field `get` returns: default, allowed names, store and value.
template <class Get>
void BindField(KeySpec& spec, const RunConfig& defaults, Get get) {
  using V = std::decay_t<decltype(get(defaults))>;
  HF_VERIFY(spec.type == KeyTypeOf<V>() || (spec.type == KeyType::kEnum && std::is_same_v<V, std::string>),
            "schema key " << spec.path << ": its type does not match its field");
  spec.default_value = FieldText(get(defaults));
  if constexpr (std::is_enum_v<V>)
    if (spec.allowed.empty()) spec.allowed = EnumNames<V>();
  if constexpr (std::is_same_v<V, std::vector<int>>) spec.integers = true;
  spec.store = [get](RunConfig& c, const YAML::Node& n) { get(c) = ParseField<V>(n); };
  spec.value = [get](const RunConfig& c) { return FieldNode(get(c)); };
}

/// The same for a bool or int stored through an explicit name table (two-valued choices such as
/// coupling.load_transfer, the force component index).
template <class T, std::size_t N, class Get>
void BindField(KeySpec& spec, const RunConfig& defaults, const std::array<EnumName<T>, N>& table, Get get) {
  HF_VERIFY(spec.type == KeyType::kEnum, "schema key " << spec.path << " is not an enum");
  spec.default_value = ToName(table, get(defaults));
  if (spec.allowed.empty()) spec.allowed = EnumNames(table);
  spec.store = [get, table](RunConfig& c, const YAML::Node& n) {
    const auto v = FromName(table, n.Scalar());
    HF_VERIFY(v, "unchecked name '" << n.Scalar() << "'");
    get(c) = *v;
  };
  spec.value = [get, table](const RunConfig& c) { return YAML::Node(ToName(table, get(c))); };
}

}  // namespace hf::config_detail

/// \file enum_table.hpp
/// \brief The one mechanism that turns an enumeration into the strings a case file spells and back.
///
/// Each enumeration with YAML names has one table of {value, "name"} pairs, declared beside the
/// enumeration, and a NameTable overload that returns it (found by argument-dependent lookup):
///
///   inline constexpr std::array<EnumName<Spacing>, 2> kSpacingNames = {{{Spacing::kUniform, "uniform"}, ...}};
///   constexpr const auto& NameTable(Spacing) { return kSpacingNames; }
///
/// ToName, FromName, EnumNames and ParseName read that table, so the parser of the parametrization,
/// the loader's checks, the schema's allowed values (and with them docs/config.md) and every
/// message listing the allowed names come from the same pairs, in the order of the table. The
/// overloads that take a table explicitly serve two-valued keys stored as a bool (the tables of
/// studies/config/enum_names.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parametrization/core/error.hpp"

namespace hf {

/// One entry of a name table.
template <class T>
struct EnumName {
  T value;
  std::string_view name;
};

/// The name of `value` in `table`, or "?" when the table lacks it.
template <class T, std::size_t N>
std::string ToName(const std::array<EnumName<T>, N>& table, T value) {
  for (const EnumName<T>& e : table)
    if (e.value == value) return std::string(e.name);
  return "?";
}

/// The value named `name` in `table`, or nothing.
template <class T, std::size_t N>
std::optional<T> FromName(const std::array<EnumName<T>, N>& table, std::string_view name) {
  for (const EnumName<T>& e : table)
    if (e.name == name) return e.value;
  return std::nullopt;
}

/// Every name of `table`, in its order (the allowed values of the schema and of messages).
template <class T, std::size_t N>
std::vector<std::string> EnumNames(const std::array<EnumName<T>, N>& table) {
  std::vector<std::string> out;
  for (const EnumName<T>& e : table) out.emplace_back(e.name);
  return out;
}

/// The names of `table` joined by `separator` ("cubic, monotone, linear, bspline").
template <class T, std::size_t N>
std::string JoinedNames(const std::array<EnumName<T>, N>& table, std::string_view separator = ", ") {
  std::string out;
  for (const EnumName<T>& e : table) {
    if (!out.empty()) out += separator;
    out += e.name;
  }
  return out;
}

/// The same for an enumeration with a NameTable overload.
template <class E>
std::string ToName(E value) {
  return ToName(NameTable(E{}), value);
}
template <class E>
std::optional<E> FromName(std::string_view name) {
  return FromName(NameTable(E{}), name);
}
template <class E>
std::vector<std::string> EnumNames() {
  return EnumNames(NameTable(E{}));
}
template <class E>
std::string JoinedNames(std::string_view separator = ", ") {
  return JoinedNames(NameTable(E{}), separator);
}

/// The value named `name`, or throws InputError(key, "unknown WHAT 'NAME'; allowed: a, b, c").
template <class E>
E ParseName(const std::string& name, const std::string& key, std::string_view what) {
  if (const std::optional<E> v = FromName<E>(name)) return *v;
  throw InputError(key, "unknown " + std::string(what) + " '" + name + "'; allowed: " + JoinedNames<E>());
}

}  // namespace hf

/// \file scalar_text.hpp
/// \brief Strict parsing of the scalar texts of a case file (the whole text must be the value), and
/// the printing of untrusted bytes in messages. Internal to the loader (load.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace hf::config_detail {

/// A decimal integer that fits 64 bits ("+12", "-3"), or nothing.
std::optional<long long> ParseIntText(const std::string& s);

/// True when `s` is a decimal integer ("+12", "-3", "99999999999999999999"), whatever its size.
bool LooksLikeInteger(const std::string& s);

/// How a number's text parses: a value, or too large for a double ("1e400"), or not a number.
enum class NumberText { kValue, kOverflow, kInvalid };

/// A number, with YAML's spellings of infinity (".inf", "-.Inf", "inf"); NaN is not a number.
NumberText ParseDoubleChecked(const std::string& s, double* value);
std::optional<double> ParseDoubleText(const std::string& s);

/// YAML 1.1 booleans: true/yes/on and false/no/off, in lower, title or upper case.
std::optional<bool> ParseBoolText(const std::string& s);

/// `s` for a message: bytes outside printable ASCII as \xNN, at most `max` bytes shown.
std::string Printable(const std::string& s, std::size_t max = 60);

/// Decodes the UTF-8 sequence at s[i]: its code point and length, or length 0 when it is not valid
/// UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF).
std::pair<char32_t, std::size_t> DecodeUtf8(const std::string& s, std::size_t i);

}  // namespace hf::config_detail

#include "studies/config/scalar_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>
#include <system_error>

namespace hf::config_detail {

std::optional<long long> ParseIntText(const std::string& s) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  long long out = 0;
  auto res = std::from_chars(v.data(), v.data() + v.size(), out);
  if (v.empty() || res.ec != std::errc() || res.ptr != v.data() + v.size()) return std::nullopt;
  return out;
}

bool LooksLikeInteger(const std::string& s) {
  std::size_t i = !s.empty() && (s[0] == '+' || s[0] == '-') ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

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

std::string Printable(const std::string& s, std::size_t max) {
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

}  // namespace hf::config_detail

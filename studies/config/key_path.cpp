#include "studies/config/key_path.hpp"

#include <algorithm>
#include <limits>

#include "studies/config/scalar_text.hpp"
#include "studies/config/schema.hpp"

namespace hf::config_detail {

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

std::string OutOfRangeMessage(const KeySpec& spec, const std::string& text) {
  std::string range = spec.RangeText();
  if (StartsWith(range, "even, ")) range = range.substr(6);
  if (range.empty()) return "value " + text + " is too large";
  return "value " + text + " is outside the allowed range " + range;
}

}  // namespace hf::config_detail

/// \file key_path.hpp
/// \brief Dotted key paths of a case file ("mesh.wake.enabled", "geometry.propeller.distributions.chord_over_D[3]")
/// and the closest-name suggestion of the error messages. Internal to the loader (load.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hf {
struct KeySpec;
}

namespace hf::config_detail {

/// The section of the inline radial tables and the key of their CSV file.
inline constexpr const char* kDistributions = "geometry.propeller.distributions";
inline constexpr const char* kDistributionsFile = "geometry.propeller.distributions_file";

/// `v` joined by `sep`.
std::string Join(const std::vector<std::string>& v, const std::string& sep);

/// "c" of "a.b.c"; the whole path when it has no dot.
std::string LastComponent(const std::string& path);
/// "a.b" of "a.b.c"; "" when the path has no dot.
std::string Parent(const std::string& path);
/// {"a", "b", "c"} of "a.b.c".
std::vector<std::string> SplitPath(const std::string& path);
/// Splits "a.b.c[3]" into ("a.b.c", 3); index -1 when absent.
std::pair<std::string, int> SplitIndex(const std::string& key);

bool StartsWith(const std::string& s, const std::string& prefix);

/// "value TEXT is outside the allowed range [a, b]" (the schema's range without "even, ").
std::string OutOfRangeMessage(const KeySpec& spec, const std::string& text);

/// The closest of `candidates` to `name` when it is a plausible typo of it, else "".
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace hf::config_detail

/// \file load.hpp
/// \brief Case file (YAML) -> RunConfig, with every error located at file:line:column.
///
/// The loader checks, in this order, and stops at the first problem:
///  1. YAML syntax (yaml-cpp's ParserException carries the position);
///  2. every key against the schema (schema.hpp): unknown keys are errors and the closest allowed
///     key is suggested (edit distance), duplicate keys are errors;
///  3. each value's type ("expected a number, got 'abc'") and range ("value 20 is outside the
///     allowed range [1, 12]");
///  4. required keys, keys that exclude each other (distributions_file vs inline lists, the foil
///     section in a propeller case), lists of equal length, r/R strictly increasing;
///  5. the parametrization's own consistency rules: PropellerParams::Validate, FoilParams::Validate,
///     MeshOptions::Validate and the enum parsers throw hf::InputError with a dotted key such as
///     "geometry.propeller.distributions.r_over_R[3]"; the loader maps that key back to the YAML node
///     (the list element when indexed, the nearest existing parent when the key is absent, the CSV
///     line when the distributions come from distributions_file).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "parametrization/core/error.hpp"
#include "studies/config/run_config.hpp"

namespace hf {

/// An invalid case file. what() reads
/// "FILE:LINE:COL: key 'geometry.propeller.blades': value 20 is outside the allowed range [1, 12]"
/// (line and column are 1-based; ":LINE:COL" is left out when the position is unknown, and
/// "key '...': " when the error concerns the whole file).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::filesystem::path file, int line, int column, std::string key, std::string message);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based, 0 when unknown
  int column() const { return column_; }  ///< 1-based, 0 when unknown
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  int line_ = 0, column_ = 0;
  std::string key_, message_;
};

/// Loads and validates a case file. Throws ConfigError on any invalid input; never writes anything.
RunConfig LoadRunConfig(const std::filesystem::path& path);

/// Same from YAML text; `source` names it in messages and anchors relative paths
/// (distributions_file is resolved against source.parent_path()).
RunConfig LoadRunConfigFromString(const std::string& yaml, const std::filesystem::path& source);

/// Locates an hf::InputError raised after loading (e.g. by BuildPanelMesh) in the case file of
/// `config`, as LoadRunConfig does for the errors of the Validate functions.
ConfigError LocateInputError(const RunConfig& config, const InputError& error);

/// The resolved configuration as YAML text, with a comment header naming the source file.
std::string ResolvedYaml(const RunConfig& config);

}  // namespace hf

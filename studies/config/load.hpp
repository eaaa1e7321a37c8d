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
///
/// Before any of that, every input file (the case, distributions_file, flow.wake_file,
/// output.reference_csv) must be a regular file no larger than its limit (ReadInputFile), and the
/// YAML text must hold one document, no tags and no nesting deeper than kMaxYamlDepth.
#pragma once

#include <cstdint>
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

/// Largest case file read [bytes]: 4 MiB. The shipped cases are 2-8 KB; a case with every key and
/// a 1000-station inline table stays below 100 KB, so the limit leaves a factor of 40 and stops
/// `hydroflex check /dev/zero`-like inputs before they fill the memory.
inline constexpr std::uintmax_t kMaxCaseFileBytes = std::uintmax_t{4} << 20;
/// Largest table read (distributions_file, flow.wake_file, output.reference_csv) [bytes]: 64 MiB.
/// The largest realistic wake grid (1 deg x 100 radii x 5 columns) is about 2 MB.
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t{64} << 20;
/// Deepest nesting of YAML mappings and lists accepted (a case needs 4: section, sub-section,
/// design-variable list, its mapping). Deeper text is refused before yaml-cpp builds nodes from it.
inline constexpr int kMaxYamlDepth = 64;

/// What is wrong with `path` as an input file of at most `max_bytes`, or "" when it is a regular
/// file (after symbolic links) within the limit: "does not exist", "is a directory, not a file",
/// "is a character device, not a regular file", "is a FIFO ...", "is N bytes, more than the limit
/// of M MiB". Only the file's status is read, so a FIFO or a device is never opened.
std::string InputFileProblem(const std::filesystem::path& path, std::uintmax_t max_bytes);

/// Reads the whole of `path` into `text` after InputFileProblem passed, never more than max_bytes
/// (a file that grows while it is read is refused too). Returns "" or what is wrong, as
/// InputFileProblem, or "cannot be read".
std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string* text);

/// Why `name` cannot be a case name (docs/conventions.md 6), or "" when it can. A case name becomes
/// the output folder results/<name>/, the name of best_design.yaml's case and plot titles, so it is
/// restricted to ASCII letters, digits, '-', '_', '+', '.' and spaces; it starts with a letter, a
/// digit or '_' (no hidden folder, nothing an option parser reads as an option, not only dots or
/// spaces), does not end with a space and has at most kMaxCaseNameBytes bytes. Non-ASCII letters
/// are refused on purpose: folder names then stay portable and safe in every shell and plot.
std::string CaseNameProblem(const std::string& name);
/// Longest case name [bytes]; best_design.yaml appends "_optimised" (10 bytes).
inline constexpr std::size_t kMaxCaseNameBytes = 100;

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

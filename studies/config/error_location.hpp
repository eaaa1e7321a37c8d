/// \file error_location.hpp
/// \brief Where in the case file an error lies: the key path an hf::InputError names, mapped to the
/// schema path the user writes (ToSchemaPath), and that path found in the YAML document or the CSV
/// of the distributions (Locator). Internal to the loader; LocateInputError (load.hpp) uses it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "studies/config/load.hpp"

namespace hf::config_detail {

/// Maps a key path of the parametrization (an hf::InputError key, which may name a struct field
/// such as "mesh.fe_layers" or "geometry.propeller.chord[3]") to the schema path the user writes.
std::string ToSchemaPath(const std::string& key, GeometryKind kind);

/// Finds the YAML position of a key path in a document (see LocateInputError).
class Locator {
 public:
  Locator(std::filesystem::path file, const YAML::Node& document, std::filesystem::path csv,
          const std::vector<int>& csv_lines)
      : file_(std::move(file)), doc_(document), csv_(std::move(csv)), csv_lines_(csv_lines) {}

  /// The error for `path` (schema path) with list index `index` (-1 = none): at the list element,
  /// the value, the nearest existing parent key, or the CSV line of a station.
  ConfigError Error(const std::string& path, int index, const std::string& message) const;

 private:
  std::filesystem::path file_;
  YAML::Node doc_;
  std::filesystem::path csv_;
  std::vector<int> csv_lines_;
};

}  // namespace hf::config_detail

/// \file run_config.hpp
/// \brief RunConfig: one case file, validated and converted into the option structs of every module.
///
/// Built by LoadRunConfig (load.hpp) from a YAML case file; every value in it has passed the schema
/// (schema.hpp) and the parametrization's own Validate functions. Lengths are in metres, angles in the
/// units of the parametrization structs (they convert degrees themselves).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/mesh_options.hpp"

namespace hf {

/// Kind of blade the case describes (key geometry.kind).
enum class GeometryKind { kPropeller, kFoil };

/// Isotropic linear-elastic material (keys material.*). Defaults: aluminium.
struct MaterialConfig {
  double youngs_modulus = 75.0e9;  ///< E [Pa], > 0
  double poisson_ratio = 0.33;     ///< nu [-], (-1, 0.5)
  double density = 2800.0;         ///< rho_s [kg/m^3], > 0
};

/// What a run writes besides config.resolved.yaml and summary.json (keys output.*).
struct OutputConfig {
  bool vtu = true;  ///< write panels.vtu and solid.vtu
};

/// A validated case.
struct RunConfig {
  std::string name;                   ///< case.name (default: the file stem)
  std::string analysis = "mesh";      ///< case.analysis, one of the schema's allowed values
  std::filesystem::path source;       ///< the case file as given to LoadRunConfig
  GeometryKind geometry_kind = GeometryKind::kPropeller;
  std::optional<PropellerParams> propeller;  ///< set when geometry_kind == kPropeller
  std::optional<FoilParams> foil;            ///< set when geometry_kind == kFoil
  MeshOptions mesh;
  MaterialConfig material;
  OutputConfig output;
  /// Every key of the schema that applies to this case, with its default filled in (written as
  /// config.resolved.yaml; loading it again gives the same RunConfig).
  YAML::Node resolved;

  // Where the values came from, so that later errors (e.g. an hf::InputError thrown by a mesher)
  // can still be reported with file:line:column (see LocateInputError in load.hpp).
  YAML::Node document;                        ///< the parsed case file
  std::filesystem::path distributions_file;   ///< CSV of the radial distributions, if used
  std::vector<int> distributions_file_lines;  ///< 1-based CSV line of each station
};

}  // namespace hf

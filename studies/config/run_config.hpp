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

/// Operating condition (keys flow.*).
struct FlowConfig {
  double rpm = 0.0;  ///< shaft speed n [rev/min], >= 0: centrifugal load and rotating prestress
};

/// Structural loads besides rotation (keys loads.*).
struct LoadsConfig {
  /// Uniform pressure on the face (pressure side) [Pa], pushing the blade towards the back (for a
  /// propeller: upstream, the direction of the thrust on the blade).
  double face_pressure = 0.0;
};

/// Structural analysis options (keys fem.*).
struct FemConfig {
  int modes = 10;                  ///< number of lowest modes, [1, 200]
  bool spin_softening = true;      ///< -Omega^2 M_P in the rotating stiffness
  bool stress_stiffening = true;   ///< K_sigma from the centrifugal (+ face pressure) prestress
};

/// Campbell diagram (keys campbell.*): modes at `points` shaft speeds from 0 to rpm_max.
struct CampbellConfig {
  double rpm_max = 1200.0;  ///< [rev/min], > 0
  int points = 7;           ///< speeds, [2, 50]
  int orders = 12;          ///< highest shaft order k drawn (k n lines; multiples of Z are blade rate)
  double margin = 0.10;     ///< frequency-separation margin band drawn around each order, [0, 0.5)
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
  FlowConfig flow;
  LoadsConfig loads;
  FemConfig fem;
  CampbellConfig campbell;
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

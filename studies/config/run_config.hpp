/// \file run_config.hpp
/// \brief RunConfig: one case file, validated and converted into the option structs of every module.
///
/// Built by LoadRunConfig (load.hpp) from a YAML case file; every value in it has passed the schema
/// (schema.hpp) and the parametrization's own Validate functions. Lengths are in metres, angles in the
/// units of the parametrization structs (they convert degrees themselves).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parametrization/core/enum_table.hpp"
#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "parametrization/flow/wake_field.hpp"

namespace hf {

/// Kind of blade the case describes (key geometry.kind).
enum class GeometryKind { kPropeller, kFoil };
inline constexpr std::array<EnumName<GeometryKind>, 2> kGeometryKindNames = {{
    {GeometryKind::kPropeller, "propeller"},
    {GeometryKind::kFoil, "foil"},
}};
constexpr const auto& NameTable(GeometryKind) { return kGeometryKindNames; }

/// Isotropic linear-elastic material (keys material.*). Defaults: aluminium.
struct MaterialConfig {
  double youngs_modulus = 75.0e9;  ///< E [Pa], > 0
  double poisson_ratio = 0.33;     ///< nu [-], (-1, 0.5)
  double density = 2800.0;         ///< rho_s [kg/m^3], > 0
};

/// Operating condition (keys flow.*).
struct FlowConfig {
  double rpm = 0.0;  ///< shaft speed n [rev/min], >= 0: centrifugal load and rotating prestress
  /// Advance ratios J = V_A/(n D) of the open-water sweep, each > 0 (the BEM coefficients do not
  /// depend on n, so rpm does not enter them).
  std::vector<double> advance_ratios = {0.5, 0.6, 0.7, 0.833, 0.9, 1.0, 1.1};
  double density = 1000.0;  ///< fluid density rho [kg/m^3], > 0
  double advance_ratio = 0.833;  ///< J of the single-point analyses (hydroelastic, unsteady), > 0
  /// Effective wake (flow.wake_file, absolute; empty = uniform inflow) and its content.
  std::filesystem::path wake_file;
  std::shared_ptr<const WakeField> wake;
};

/// Unsteady BEM options (keys unsteady.*; solver/bem/unsteady_solver.hpp).
struct UnsteadyConfig {
  double step_deg = 6.0;            ///< blade-angle step; 360 / (Z step) an integer
  int min_revolutions = 2;          ///< [1, 50]
  int max_revolutions = 10;         ///< [1, 50]
  double periodic_tolerance = 1e-5; ///< max |Delta K_T| between revolutions
  int harmonics = 12;               ///< highest shaft order reported, [1, 60]
  int vtu_every = 10;               ///< panels VTU every n steps of the last revolution (0: none)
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

/// Kutta condition of the steady BEM (key bem.kutta).
enum class KuttaKind { kPressure, kMorino };
inline constexpr std::array<EnumName<KuttaKind>, 2> kKuttaKindNames = {{
    {KuttaKind::kPressure, "pressure"},
    {KuttaKind::kMorino, "morino"},
}};
constexpr const auto& NameTable(KuttaKind) { return kKuttaKindNames; }

/// Steady boundary element method options (keys bem.*; solver/bem/steady_solver.hpp).
struct BemConfig {
  KuttaKind kutta = KuttaKind::kPressure;  ///< iterative pressure Kutta or Morino's linear one
  double friction_coefficient = 0.004;     ///< constant skin-friction C_f [-], [0, 0.05]
  double kutta_tolerance = 1e-3;           ///< max |C_p(back TE) - C_p(face TE)| (C_p on n^2 D^2)
  int kutta_max_iterations = 20;           ///< Newton iterations of the pressure Kutta condition
  /// Re-panel the helical wake before solving (first panel = TE panel length, growth 1.25, at most
  /// 15 deg; RepanelWake in solver/bem/propeller_influence.hpp).
  bool repanel_wake = true;
};

/// Fluid-structure coupling (keys coupling.*; solver/coupling/).
struct CouplingConfig {
  /// Also compute wet modes (added mass of the BEM) in `modal` and `campbell`; `hydroelastic`
  /// always does.
  bool wet_modes = false;
  /// Dry modes of the reduced basis in which the consistent (non-lumped) added mass is applied to
  /// compare with the lumped one; 0 = lumped only. [0, 200]
  int consistent_basis = 30;
  /// Foils: the root plane y = 0 is a rigid wall (method of images; the root cap is removed).
  bool root_wall = true;
  /// Vibration-induced wake: "frozen" (no shed vorticity: apparent mass) or "morino_kutta".
  std::string elastic_wake = "frozen";
  bool damping = true;                  ///< lumped hydrodynamic damping D^Lh (propellers)
  std::string damping_velocity = "total";  ///< "total" steady velocity or "inflow" (paper's QC)
  bool deformed_iteration = true;       ///< re-solve the BEM on the deformed blade (hydroelastic)
  double kt_tolerance = 1e-5;           ///< |Delta K_T| between iterations, (0, 0.1]
  double relaxation = 1.0;              ///< under-relaxation of the displacement, (0, 1]
  int max_iterations = 30;              ///< [1, 200]
  /// Panel forces to nodes: "consistent" (element face shape functions) or "corner" (F/4 per
  /// corner, the paper's, Young 2007).
  std::string load_transfer = "consistent";
  /// hydroelastic: also the time-domain response in flow.wake_file (unsteady BEM + HHT-alpha).
  bool time_domain = false;
  double hht_alpha = -0.05;              ///< Hughes' alpha, [-1/3, 0]
  int time_max_revolutions = 8;          ///< [1, 50]
  double time_periodic_tolerance = 1e-3; ///< tip-displacement change between revolutions / its range
};

/// What a run writes besides config.resolved.yaml and summary.json (keys output.*).
struct OutputConfig {
  bool vtu = true;  ///< write panels.vtu and solid.vtu
  /// r/R of the chordwise C_p table of open_water (cp_chordwise.csv), each in [0, 1].
  std::vector<double> cp_radii = {0.3, 0.7, 0.9};
  /// Reference open-water CSV overlaid on open_water.png (columns J and KTP or KT_total, optional
  /// KQP or 10KQ_total, eta0); absolute, or empty for none.
  std::filesystem::path reference_csv;
};

/// One design variable of an optimisation (keys optimize.variables[i].*).
struct OptimizeVariableConfig {
  std::string name;
  std::string quantity = "thickness";  ///< chord, pitch, skew, rake, camber, thickness, youngs_modulus
  int index = -1;                      ///< control value (station) index, -1 = all stations
  std::string mode = "scale";          ///< offset (start 0), scale (start 1) or linear (start 0); youngs_modulus: scale
  double lower = 0.9, upper = 1.1;
};

/// Design optimisation (keys optimize.*; optimizer/propeller/propeller_problem.hpp).
struct OptimizeConfig {
  std::string driver = "nlopt:LD_SLSQP";
  std::string compare_driver;          ///< second driver from the same start ("" = none)
  std::string objective = "mass";      ///< mass, ks_stress, kt, force_harmonic
  std::string stress = "von_mises";    ///< von_mises or max_principal
  double ks_rho = 50.0;
  int max_evaluations = 80;
  double ftol_rel = 1e-6, xtol_rel = 1e-6, constraint_tolerance = 1e-6;
  double ipopt_tol = 1e-4;
  std::string gradient_scheme = "central";  ///< central or forward
  double gradient_step = 1e-3;
  bool analytic_frequencies = true;
  int threads = 0;
  std::string kt_mode = "band";        ///< off, band, minimum, equal
  double kt_tolerance = 0.01, kt_target = 0.0;
  double ks_max_ratio = 0.0, mass_max_ratio = 0.0;
  bool force_enabled = false;
  int force_order = 3;
  std::string force_component = "K_Fx";
  bool force_bearing = true;
  double force_max_ratio = 0.0;
  bool frequencies = false;
  std::vector<int> modes = {1};
  double margin = 0.10;
  std::vector<int> shaft_orders = {1, 2}, blade_orders = {1, 2, 3, 4};
  double rpm_min = 0.0, rpm_max = 0.0;  ///< 0 = the design rpm
  std::vector<OptimizeVariableConfig> variables;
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
  BemConfig bem;
  CouplingConfig coupling;
  UnsteadyConfig unsteady;
  OptimizeConfig optimize;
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

/// \file run_config.hpp
/// \brief RunConfig: one case file, validated and converted into the option structs of every module.
///
/// Built by LoadRunConfig (load.hpp) from a YAML case file; every value in it has passed the schema
/// (schema.hpp) and the parametrization's own Validate functions. The solvers' options are held in
/// the solvers' own structs (header-only option files: bem_options.hpp, modal_options.hpp,
/// coupling_options.hpp); the structs defined here hold what only the analyses use. Lengths are in metres, angles in the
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
#include "parametrization/geometry/section.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "parametrization/flow/wake_field.hpp"
#include "optimizer/core/driver_options.hpp"  // option structs only: hf_config links no solver
#include "optimizer/propeller/design_options.hpp"
#include "solver/bem/cavity_options.hpp"
#include "solver/coupling/coupling_options.hpp"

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

/// Operating condition (keys flow.*; the fluid density flow.density is evaluation.bem.rho).
struct FlowConfig {
  double rpm = 0.0;  ///< shaft speed n [rev/min], >= 0: centrifugal load and rotating prestress
  /// Advance ratios J = V_A/(n D) of the open-water sweep, each > 0 (the BEM coefficients do not
  /// depend on n, so rpm does not enter them).
  std::vector<double> advance_ratios = {0.5, 0.6, 0.7, 0.833, 0.9, 1.0, 1.1};
  double advance_ratio = 0.833;  ///< J of the single-point analyses (hydroelastic, unsteady, cavitation), > 0
  /// Cavitation number sigma_n = (p0 - p_v)/(rho n^2 D^2 / 2) of open_water's cavitating
  /// coefficients, >= 0; 0 = fully wetted only.
  double cavitation_number = 0.0;
  /// Effective wake (flow.wake_file, absolute; empty = uniform inflow) and its content.
  std::filesystem::path wake_file;
  std::shared_ptr<const WakeField> wake;
};

/// Structural loads besides rotation (keys loads.*).
struct LoadsConfig {
  /// Uniform pressure on the face (pressure side) [Pa], pushing the blade towards the back (for a
  /// propeller: upstream, the direction of the thrust on the blade).
  double face_pressure = 0.0;
};

/// Campbell diagram (keys campbell.*): modes at `points` shaft speeds from 0 to rpm_max.
struct CampbellConfig {
  double rpm_max = 1200.0;  ///< [rev/min], > 0
  int points = 7;           ///< speeds, [2, 50]
  int orders = 12;          ///< highest shaft order k drawn (k n lines; multiples of Z are blade rate)
  double margin = 0.10;     ///< frequency-separation margin band drawn around each order, [0, 0.5)
};

/// Which coupled stages the analyses add (keys coupling.*; the models and tolerances of the
/// coupling are in RunConfig::evaluation).
struct CouplingConfig {
  /// Also compute wet modes (added mass of the BEM) in `modal` and `campbell`; `hydroelastic`
  /// always does.
  bool wet_modes = false;
  /// Dry modes of the reduced basis in which the consistent (non-lumped) added mass is applied to
  /// compare with the lumped one; 0 = lumped only. [0, 200]
  int consistent_basis = 30;
  /// Foils: the root plane y = 0 is a rigid wall (method of images; the root cap is removed).
  bool root_wall = true;
  bool deformed_iteration = true;  ///< hydroelastic: re-solve the BEM on the deformed blade
  /// hydroelastic: also the time-domain response in flow.wake_file (unsteady BEM + HHT-alpha).
  bool time_domain = false;
};

/// Sheet cavitation (keys cavitation.*): the cavity solver's options (their sigma is set by each
/// analysis) and the sigma_n values of `analysis: cavitation`.
struct CavitationConfig {
  CavityOptions options;
  std::vector<double> sigma_values = {4.0, 3.5, 3.0, 2.5, 2.0, 1.75, 1.5};  ///< sigma_n sweep, each > 0
  /// How far behind the TE a supercavity may close, in chords of its strip (the wake cells of the
  /// host: foil2d.hpp, steady_cavity.hpp) [-].
  double wake_extent = 3.0;
};

/// The 2-D section of `analysis: foil_cavitation` (keys foil.*): a section of unit chord in a
/// uniform stream at an angle of attack, paneled by solver/bem/foil2d.hpp. No blade, no meshes.
/// The thickness form, the thickness ratio and the angle have no default (required keys).
struct FoilSectionConfig {
  ThicknessForm thickness_form = ThicknessForm::kNaca16;  ///< closed-TE forms only (the Morino Kutta condition)
  MeanlineForm meanline = MeanlineForm::kNone;
  double thickness_ratio = 0.06;      ///< t0/c [-], (0, 0.3]
  double camber_ratio = 0.0;          ///< f0/c [-], [0, 0.1]
  double angle_of_attack_deg = 4.0;   ///< alpha [deg], (-15, 15)
  int panels_per_side = 200;          ///< cosine-spaced panels on each side, [8, 2000]
};

/// What a run writes besides config.resolved.yaml and summary.json (keys output.*).
struct OutputConfig {
  bool vtu = true;  ///< write panels.vtu and solid.vtu
  /// r/R of the chordwise C_p table of open_water (cp_chordwise.csv), each in [0, 1].
  std::vector<double> cp_radii = {0.3, 0.7, 0.9};
  /// Reference open-water CSV overlaid on open_water.png (columns J and KTP or KT_total, optional
  /// KQP or 10KQ_total, eta0); absolute, or empty for none.
  std::filesystem::path reference_csv;
  int harmonics = 12;  ///< unsteady.harmonics: highest shaft order of the force harmonics reported, [1, 60]
  int vtu_every = 10;  ///< unsteady.vtu_every: panels VTU every n steps of the last revolution (0: none)
};

/// Design optimisation (keys optimize.*): the optimiser's own set-up structs. Where the case file's
/// default differs from the library's, the constructor sets it (and the schema prints it).
struct OptimizeConfig {
  std::string driver = "nlopt:LD_SLSQP";
  std::string compare_driver;  ///< second driver from the same start ("" = none)
  /// Objective, constraints (kt, *_max_ratio), frequency windows (orders, margin, tracked modes,
  /// rpm range: 0 = flow.rpm), gradient, and in `design` the variables (optimize.variables), the
  /// stress measure, ks_rho and the force harmonic. MakeProblemSetup (studies/app/optimize_setup.hpp) adds the blade, mesh, material,
  /// operating point and solver options of the case.
  PropellerProblemSetup problem;
  /// Stopping rules and tolerances (max_iterations follows max_evaluations; constraint_tolerance
  /// is also the problem's constraint_guard).
  DriverOptions driver_options;

  OptimizeConfig() {
    problem.kt.mode = ThrustConstraint::Mode::kBand;
    problem.windows.rpm_min = problem.windows.rpm_max = 0.0;
    driver_options.ftol_rel = 1e-6;
    driver_options.xtol_rel = 1e-6;
    driver_options.max_evaluations = 80;
    driver_options.ipopt_tol = 1e-4;
  }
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
  CampbellConfig campbell;
  /// The solver options of every analysis, in the solvers' own structs: bem.* and flow.density
  /// (bem: Kutta condition, friction, rho; repanel_wake), fem.* (modal.num_modes, spin_softening,
  /// stress_stiffening), the coupling's models and tolerances (hydro, iteration,
  /// consistent_load_transfer, time) and unsteady.* (unsteady; its bem is a copy of bem). Each
  /// analysis copies it and sets the stages it runs and the operating point; FEM-only analyses
  /// read its FEM part.
  PropellerEvaluationOptions evaluation;
  CouplingConfig coupling;
  CavitationConfig cavitation;
  FoilSectionConfig foil_section;  ///< foil.* (analysis foil_cavitation only)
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

/// The analysis that works on the 2-D section of foil.* and builds no blade, no meshes.
inline constexpr const char* kFoilCavitationAnalysis = "foil_cavitation";

/// True when the case builds a blade and its meshes (geometry.*): every analysis but
/// foil_cavitation.
inline bool HasBlade(const RunConfig& c) { return c.analysis != kFoilCavitationAnalysis; }

}  // namespace hf

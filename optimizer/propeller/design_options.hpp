/// \file design_options.hpp
/// \brief The set-up of the propeller design problem (propeller_design.hpp, propeller_problem.hpp,
/// frequency_windows.hpp): design variables, functionals, constraints, frequency windows and
/// finite differences, apart from the problem's code so that a configuration can hold them without
/// the optimiser's headers. The in-class values are the library's defaults; the case file's
/// defaults of optimize.* are those of RunConfig's OptimizeConfig.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "parametrization/core/enum_table.hpp"
#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/geometry/blade_variable.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "solver/coupling/coupling_options.hpp"  // SteadyOptions, UnsteadyOptions

namespace hf {

class WakeField;

/// Which stress the aggregate uses.
enum class StressMeasure { kVonMises, kMaxPrincipal };
inline constexpr std::array<EnumName<StressMeasure>, 2> kStressMeasureNames = {{
    {StressMeasure::kVonMises, "von_mises"},
    {StressMeasure::kMaxPrincipal, "max_principal"},
}};
constexpr const auto& NameTable(StressMeasure) { return kStressMeasureNames; }

/// A design variable of the propeller problem: a blade variable (offset or scale of a radial
/// distribution, design_vector.hpp) or a scale factor on Young's modulus.
struct PropellerVariable {
  std::string name;
  bool youngs_modulus = false;  ///< true: x scales E (initial 1); else `blade` applies
  BladeVariable blade;          ///< quantity, control index (-1 = all), offset or scale mode
  double lower = -1.0, upper = 1.0;
  double initial() const { return youngs_modulus ? 1.0 : blade.initial(); }
};

/// A blade variable (quantity, station index or -1, mode) with bounds.
inline PropellerVariable BladeDesignVariable(std::string name, BladeQuantity quantity, int index,
                                             BladeVariable::Mode mode, double lower, double upper) {
  PropellerVariable v;
  v.name = std::move(name);
  v.blade.name = v.name;
  v.blade.quantity = quantity;
  v.blade.index = index;
  v.blade.mode = mode;
  v.blade.lower = v.lower = lower;
  v.blade.upper = v.upper = upper;
  return v;
}

/// A scale factor on Young's modulus with bounds (start 1).
inline PropellerVariable YoungsModulusVariable(std::string name, double lower, double upper) {
  PropellerVariable v;
  v.name = std::move(name);
  v.youngs_modulus = true;
  v.lower = lower;
  v.upper = upper;
  return v;
}

/// Force harmonic of the unsteady BEM used as a functional.
struct ForceHarmonicSetup {
  bool enabled = false;
  bool bearing = true;       ///< all blades (bearing force) or the key blade
  int component = 0;         ///< 0..5: K_Fx, K_Fy, K_Fz, K_Mx, K_My, K_Mz (ship frame)
  int order = 3;             ///< shaft order k of the harmonic (Z = blade rate)
  UnsteadyOptions unsteady;  ///< step, revolutions, tolerance, BEM options
  std::shared_ptr<const WakeField> wake;
};

/// Everything the evaluation of a design needs besides x.
struct PropellerDesignSetup {
  PropellerParams baseline;
  MeshOptions mesh;
  std::vector<PropellerVariable> variables;
  double youngs_modulus = 75e9, poisson_ratio = 0.33, density = 2800.0;  ///< material [Pa, -, kg/m^3]
  double rpm = 1050.0;          ///< design shaft speed [rev/min], > 0
  double advance_ratio = 0.833; ///< J
  SteadyOptions bem;            ///< rho = fluid density; kutta_tolerance is tightened to <= 1e-8
  bool spin_softening = true, stress_stiffening = true;
  int modes = 6;                ///< wet modes computed at every evaluation
  StressMeasure stress = StressMeasure::kVonMises;
  double ks_rho = 50.0;         ///< KS aggregation parameter
  double stress_reference = 1e6;  ///< sigma_ref [Pa] of g = sigma / sigma_ref
  ForceHarmonicSetup force;
  /// Throws hf::InputError for an invalid variable (key "variables[i].name", ".lower" or ".index")
  /// or value (key "rpm", "modes", "ks_rho" or "stress_reference").
  void Validate() const;
};

/// The functionals a problem can minimise or constrain. A cavitation measure (e.g. the cavity
/// area or volume of the sheet-cavitation BEM) belongs here once that solver exists.
enum class DesignFunctional { kMass, kKsStress, kThrust, kForceHarmonic };
inline constexpr std::array<EnumName<DesignFunctional>, 4> kDesignFunctionalNames = {{
    {DesignFunctional::kMass, "mass"},
    {DesignFunctional::kKsStress, "ks_stress"},
    {DesignFunctional::kThrust, "kt"},
    {DesignFunctional::kForceHarmonic, "force_harmonic"},
}};
constexpr const auto& NameTable(DesignFunctional) { return kDesignFunctionalNames; }

/// Frequency windows between excitation orders (frequency_windows.hpp).
struct FrequencyWindowSetup {
  std::vector<int> shaft_orders = {1, 2};        ///< k of k n
  std::vector<int> blade_orders = {1, 2, 3, 4};  ///< k of k Z n
  int blades = 3;
  double margin = 0.10;                          ///< m, relative to the excitation frequency
  double rpm = 1050, rpm_min = 1050, rpm_max = 1050;
  std::vector<int> tracked_modes = {1};          ///< 1-based mode numbers at the start
  /// Sorted unique excitation orders e (multiples of n).
  std::vector<int> Orders() const;
  /// Throws hf::InputError for bad values, keyed by the field ("shaft_orders", "blade_orders",
  /// "margin", "rpm_min", "rpm_max", "tracked_modes").
  void Validate() const;
};

struct ThrustConstraint {
  enum class Mode { kOff, kBand, kMinimum, kEqual } mode = Mode::kOff;
  double target = 0;       ///< K_T*; 0 = the start's K_T
  double tolerance = 0.01; ///< band half-width, relative
};

struct GradientSetup {
  bool central = true;
  double step = 1e-3;               ///< fraction of each variable's bound range
  bool analytic_frequencies = true;
  int threads = 0;                  ///< design points evaluated at once; 0 = OpenMP default
};

struct PropellerProblemSetup {
  PropellerDesignSetup design;
  DesignFunctional objective = DesignFunctional::kMass;
  ThrustConstraint kt;
  double ks_max_ratio = 0;      ///< 0 = no stress constraint
  double mass_max_ratio = 0;    ///< 0 = none
  double force_max_ratio = 0;   ///< 0 = none
  bool frequencies = false;     ///< frequency windows
  FrequencyWindowSetup windows;
  GradientSetup gradient;
  /// Every inequality is tightened to g + guard <= 0, so that a design accepted by the drivers'
  /// feasibility tolerance (set it to that tolerance) still meets each limit itself: the K_T band,
  /// the stress ratio and the full frequency margin. >= 0.
  double constraint_guard = 0;
};

/// ThrustConstraint::Mode as a case file spells it.
inline constexpr std::array<EnumName<ThrustConstraint::Mode>, 4> kThrustModeNames = {{
    {ThrustConstraint::Mode::kOff, "off"},
    {ThrustConstraint::Mode::kBand, "band"},
    {ThrustConstraint::Mode::kMinimum, "minimum"},
    {ThrustConstraint::Mode::kEqual, "equal"},
}};
constexpr const auto& NameTable(ThrustConstraint::Mode) { return kThrustModeNames; }
/// GradientSetup::central: central (true) or forward (false) differences.
inline constexpr std::array<EnumName<bool>, 2> kGradientSchemeNames = {{{true, "central"}, {false, "forward"}}};

}  // namespace hf

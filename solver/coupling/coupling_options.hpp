/// \file coupling_options.hpp
/// \brief The options of the coupled propeller evaluation (propeller_evaluation.hpp) and of its
/// parts, the hydrodynamic matrices (hydro_matrices.hpp) and the time-domain response
/// (time_domain.hpp), apart from the solvers so that a configuration can hold them without the
/// solvers' headers. The in-class values are the defaults of the case keys coupling.*, bem.*,
/// fem.* and unsteady.* (the schema reads them from here).
#pragma once

#include <array>

#include <Eigen/Core>

#include "parametrization/core/enum_table.hpp"
#include "solver/bem/bem_options.hpp"
#include "solver/fem/modal_options.hpp"

namespace hf {

class WakeField;

/// Vibration-induced wake of the hydrodynamic matrices (hydro_matrices.hpp): frozen (no shed
/// vorticity: the apparent mass) or Morino's Kutta condition on the elastic potential.
enum class ElasticWake { kFrozen, kMorinoKutta };
inline constexpr std::array<EnumName<ElasticWake>, 2> kElasticWakeNames = {{
    {ElasticWake::kFrozen, "frozen"},
    {ElasticWake::kMorinoKutta, "morino_kutta"},
}};
constexpr const auto& NameTable(ElasticWake) { return kElasticWakeNames; }

/// Convecting velocity of the damping term q . grad phi_e: the total steady velocity or the inflow
/// alone (the paper's QC).
enum class DampingVelocity { kTotal, kInflow };
inline constexpr std::array<EnumName<DampingVelocity>, 2> kDampingVelocityNames = {{
    {DampingVelocity::kTotal, "total"},
    {DampingVelocity::kInflow, "inflow"},
}};
constexpr const auto& NameTable(DampingVelocity) { return kDampingVelocityNames; }

/// Options of the lifting-body hydrodynamic matrices (MakeLiftingMatrices).
struct LiftingHydroOptions {
  ElasticWake wake = ElasticWake::kFrozen;
  bool damping = true;  ///< also QC and the lumped damping D^Lh
  DampingVelocity velocity = DampingVelocity::kTotal;
};

/// PropellerEvaluationOptions::consistent_load_transfer: element face shape functions (true) or the
/// paper's corner average F_i / 4 (false).
inline constexpr std::array<EnumName<bool>, 2> kLoadTransferNames = {{{true, "consistent"}, {false, "corner"}}};

/// Options of the time-domain response (SolveTimeDomain, time_domain.hpp).
struct TimeDomainOptions {
  double alpha = -0.05;            ///< HHT alpha (Hughes), [-1/3, 0]
  int substeps = 1;                ///< HHT steps per BEM step, >= 1
  int min_revolutions = 2;
  int max_revolutions = 8;
  double periodic_tolerance = 1e-3;  ///< max |u_tip(rev) - u_tip(rev-1)| / max(range(u_tip), 1e-6 max|u_tip|)
  double rayleigh_mass = 0.0;      ///< C_s = a M + b K: a [1/s]
  double rayleigh_stiffness = 0.0; ///< b [s]
  bool harmonic_start = true;      ///< start from the frequency-domain periodic solution
  int start_modes = 20;            ///< wet modes of the dynamic correction of the start
  bool stresses = true;            ///< max principal stress at every step of the last revolution
};

/// Which stages to run (each brings in those it needs: a static response needs the steady BEM
/// unless the time-domain stage gives the load; modes need the static prestress; the time-domain
/// response needs the unsteady BEM and the matrices).
struct EvaluationStages {
  bool steady_bem = true;
  bool hydro_matrices = true;
  bool static_response = true;
  bool deformed_iteration = false;
  bool stresses = false;
  bool dry_modes = false;
  bool wet_modes = false;
  int consistent_basis = 0;       ///< dry modes of the consistent wet problem; 0 = none
  bool unsteady_bem = false;
  bool time_domain = false;
};

/// Settings of the deformed-blade iteration (stage 4).
struct DeformedIterationOptions {
  double kt_tolerance = 1e-5;     ///< |Delta K_T| between iterations [-]
  double relaxation = 1.0;        ///< w in (0, 1]
  int max_iterations = 30;
};

struct PropellerEvaluationOptions {
  EvaluationStages stages;
  double advance_ratio = 0.833;   ///< J = V_A / (n D) [-]
  double rpm = 0.0;               ///< n [rev/min] > 0: loads are dimensional (rho n^2 D^4 K_T)
  double diameter = 0.0;          ///< D [m]
  double hub_ratio = 0.2;         ///< r_h / R, for the disc-mean wake (steady_in_mean_wake)
  SteadyOptions bem;              ///< Kutta condition, friction, fluid density (bem.rho)
  bool repanel_wake = true;       ///< RepanelWake before the steady solves
  /// The steady flow (loads and damping) at the disc-mean inflow J w_mean of the wake instead of J
  /// (the time-domain response, whose loads come from the unsteady BEM).
  bool steady_in_mean_wake = false;
  /// Keep a steady or unsteady BEM solution whose Kutta or periodicity iteration did not converge
  /// (status kNotConverged) and go on; otherwise it ends the evaluation.
  bool accept_unconverged_bem = false;
  LiftingHydroOptions hydro;      ///< elastic wake model, damping
  bool spin_softening = true;
  bool stress_stiffening = true;
  /// Panel forces to nodes: element face shape functions (load_transfer.hpp) or the paper's corner
  /// average (F_i / 4 per corner). Both conserve force and moment.
  bool consistent_load_transfer = true;
  DeformedIterationOptions iteration;
  bool measure_pitch = false;     ///< measure the nose-tail pitch of one section, rigid and deformed
  double pitch_r_over_R = 0.7;    ///< r/R of that section
  ModalOptions modal;             ///< number of modes etc. (dry and wet)
  UnsteadyOptions unsteady;       ///< step, revolutions, tolerance and BEM options of stage 7
  const WakeField* wake = nullptr;  ///< the effective wake of stages 7-8 (and steady_in_mean_wake)
  TimeDomainOptions time;         ///< HHT and periodicity of stage 8
  /// Quadratic forms a_j = p_j^T K_eff p_j, b_j = p_j^T (M + M^Lh) p_j of these shapes (free DOFs x
  /// k), for semi-analytic eigenvalue derivatives; null = none.
  const Eigen::MatrixXd* shapes = nullptr;
};

}  // namespace hf

/// \file bem_options.hpp
/// \brief The options of the steady and unsteady panel methods (steady_solver.hpp,
/// unsteady_solver.hpp), apart from the solvers so that a configuration can hold them without the
/// solvers' headers. The in-class values are the defaults of the case keys bem.* and unsteady.*
/// (the schema reads them from here).
#pragma once

#include <array>

#include "parametrization/core/enum_table.hpp"

namespace hf {

/// Kutta condition at the trailing edge: Morino's linear Delta phi = phi(back TE) - phi(face TE)
/// (paper eq. 15) or the iterative pressure Kutta condition (equal TE pressure, pressure_kutta.hpp).
enum class KuttaCondition { kMorino, kPressure };
inline constexpr std::array<EnumName<KuttaCondition>, 2> kKuttaConditionNames = {{
    {KuttaCondition::kPressure, "pressure"},
    {KuttaCondition::kMorino, "morino"},
}};
constexpr const auto& NameTable(KuttaCondition) { return kKuttaConditionNames; }

/// Options of one steady solve.
struct SteadyOptions {
  KuttaCondition kutta = KuttaCondition::kPressure;
  double kutta_tolerance = 1e-3;       ///< max |Delta C_p| at the TE (C_p on V_ref^2) [-]
  int kutta_max_iterations = 20;       ///< Newton iterations of the pressure Kutta condition
  double friction_coefficient = 0.004; ///< constant C_f of the friction correction [-]
  double rho = 1000.0;                 ///< fluid density [kg/m^3]
};

/// Options of one unsteady run (UnsteadyPropellerSolver).
struct UnsteadyOptions {
  double step_deg = 6.0;             ///< dtheta [deg]; 360 / (Z dtheta) must be an integer
  double start_angle_deg = 0.0;      ///< psi_0 [deg]
  int min_revolutions = 2;
  int max_revolutions = 10;
  double periodic_tolerance = 1e-5;  ///< max_n |K_T^rev(n) - K_T^(rev-1)(n)| of the key blade [-]
  SteadyOptions bem;                 ///< Kutta condition, tolerance, friction, fluid density
  bool keep_fields = false;          ///< keep phi, C_p and the panel forces of every step of the last revolution
};

}  // namespace hf

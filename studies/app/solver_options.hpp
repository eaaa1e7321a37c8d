/// \file solver_options.hpp
/// \brief The case's options of the BEM solvers (keys bem.*, flow.density, unsteady.*) and of the
/// hydrodynamic matrices (coupling.*), in one place for every analysis that runs them.
#pragma once

#include "solver/bem/steady_solver.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "studies/config/run_config.hpp"

namespace hf {

/// Kutta condition, its tolerance and iterations, skin friction, fluid density.
SteadyOptions SteadyBemOptions(const RunConfig& c);

/// Step, revolutions, periodicity tolerance and the steady options above (keep_fields off).
UnsteadyOptions UnsteadyBemOptions(const RunConfig& c);

/// Elastic wake model, damping and its convecting velocity (coupling.elastic_wake, damping,
/// damping_velocity).
LiftingHydroOptions HydroOptions(const RunConfig& c);

}  // namespace hf

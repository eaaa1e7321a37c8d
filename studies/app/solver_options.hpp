/// \file solver_options.hpp
/// \brief The case's options of the BEM solvers (keys bem.*, flow.density, unsteady.*), in one
/// place for every analysis that runs them.
#pragma once

#include "solver/bem/steady_solver.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "studies/config/run_config.hpp"

namespace hf {

/// Kutta condition, its tolerance and iterations, skin friction, fluid density.
SteadyOptions SteadyBemOptions(const RunConfig& c);

/// Step, revolutions, periodicity tolerance and the steady options above (keep_fields off).
UnsteadyOptions UnsteadyBemOptions(const RunConfig& c);

}  // namespace hf

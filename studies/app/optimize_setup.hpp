/// \file optimize_setup.hpp
/// \brief The optimisation problem and driver options of `analysis: optimize`, from the case's
/// optimize.* keys (optimize_analysis.hpp).
#pragma once

#include <atomic>

#include "optimizer/core/optimize.hpp"
#include "optimizer/propeller/propeller_problem.hpp"
#include "studies/config/run_config.hpp"

namespace hf {

/// The design variables, functionals, constraints and gradient options of the case (its names,
/// modes and bounds were checked by the loader).
PropellerProblemSetup MakeProblemSetup(const RunConfig& c);

/// The stopping rules and tolerances of every driver run; `interrupt` is the Ctrl-C flag.
DriverOptions MakeDriverOptions(const OptimizeConfig& o, const std::atomic<bool>* interrupt);

}  // namespace hf

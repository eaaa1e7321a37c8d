/// \file optimize_setup.hpp
/// \brief The optimisation problem and driver options of `analysis: optimize`, from the case's
/// optimize.* keys (optimize_analysis.hpp).
#pragma once

#include <atomic>

#include "optimizer/core/optimize.hpp"
#include "optimizer/propeller/propeller_problem.hpp"
#include "studies/config/case_keys.hpp"
#include "studies/config/run_config.hpp"

namespace hf {

/// The design variables, functionals, constraints and gradient options of the case (its names,
/// modes and bounds were checked by the loader).
PropellerProblemSetup MakeProblemSetup(const RunConfig& c);

/// The stopping rules and tolerances of every driver run; `interrupt` is the Ctrl-C flag.
DriverOptions MakeDriverOptions(const OptimizeConfig& o, const std::atomic<bool>* interrupt);

/// Where the fields of the PropellerProblemSetup of MakeProblemSetup come from in the case file
/// (the PropellerProblem constructor's hf::InputError names them): design.rpm is flow.rpm,
/// design.modes fem.modes, constraint_guard optimize.constraint_tolerance, windows.* the keys of
/// optimize.frequencies, ...; any other field lies in the section optimize.
const CaseKeys& ProblemCaseKeys();

/// Where the hf::InputError of a driver run (Optimize, ValidateProblem of optimizer/core) points in
/// the case file: the driver's name (optimizer/core's "optimizer.driver") is optimize.driver, or
/// optimize.compare_driver when `driver` is that one; the driver options and the problem
/// definition ("optimizer", "design_variables.<name>", "constraints.<name>") come from optimize.
CaseKeys DriverCaseKeys(const OptimizeConfig& o, const std::string& driver);

}  // namespace hf

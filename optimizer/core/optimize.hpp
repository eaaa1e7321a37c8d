/// \file optimize.hpp
/// \brief Drivers by name: "nlopt:LD_SLSQP", "nlopt:LD_MMA", "nlopt:LD_CCSAQ", "nlopt:LN_COBYLA",
/// "nlopt:LN_BOBYQA", "ipopt" (matched without regard to case).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optimizer/core/driver.hpp"

namespace hf {

/// The driver names MakeDriver accepts, in the order above.
std::vector<std::string> DriverNames();

/// The driver called `name`. Throws hf::InputError (key "optimizer.driver") for an unknown name,
/// listing the valid ones.
std::unique_ptr<Driver> MakeDriver(const std::string& name);

/// MakeDriver(driver)->Minimize(problem, options) (see Driver::Minimize for what is thrown and what
/// is a status).
DriverResult Optimize(Problem& problem, const std::string& driver, const DriverOptions& options = {});

}  // namespace hf

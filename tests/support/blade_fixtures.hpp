/// \file blade_fixtures.hpp
/// \brief Blades used by several tests, built from the shipped geometry data (studies/data).
#pragma once

#include "parametrization/geometry/blade_geometry.hpp"

namespace hf::test {

/// DTMB 4119 (studies/data/dtmb4119/geometry_10stations.csv; particulars.yaml: Z = 3, D = 0.3048 m,
/// hub ratio 0.2), NACA 66 (TMB modified) thickness + NACA a = 0.8 mean line, sharp TE, tip cut at
/// r/R = tip_cut.
PropellerParams Dtmb4119(double tip_cut = 0.995, DistributionKind kind = DistributionKind::kCubicSpline);

}  // namespace hf::test

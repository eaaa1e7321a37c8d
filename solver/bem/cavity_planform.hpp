/// \file cavity_planform.hpp
/// \brief One mixed solve of the cavity unit (cavity_solver.hpp) for given cavity lengths: the
/// dynamic condition on the cavitating panels and wake cells, the k x k cavity system on the
/// host's factored operator, the host's Kutta condition, and the kinematic condition marched for
/// the thickness (docs/theory.md 4.2, 4.6). Internal to solver/bem.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "solver/bem/cavity_host.hpp"
#include "solver/bem/cavity_options.hpp"
#include "solver/bem/cavity_sides.hpp"

namespace hf {

/// Result of one mixed solve for given lengths. Per-cell vectors (extra, fraction) cover the host's
/// unknowns, then its wake cells.
struct Planform {
  Status status;
  CavityKuttaSolution kutta;
  Eigen::VectorXd extra;              ///< extra source delta per unknown, then cell source q (0 where wetted) [m/s]
  Eigen::VectorXd fraction;           ///< cavitating fraction per unknown, then per cell
  std::vector<std::vector<double>> h; ///< per side: edge thicknesses up to the end (last = h_end)
  std::vector<std::vector<double>> xi;///< per side: the matching arclengths
  std::vector<double> closure;        ///< per side: h_end / total
  std::vector<std::vector<double>> vt;///< per side and cavity panel: the speed along t the dynamic condition imposes
  int limited = 0;
};

/// The lagged state of one side that the next mixed solve uses.
struct SideLag {
  bool active = false;
  std::vector<double> h, hxi;  ///< lagged edge thicknesses and their arclengths (for dh/dw)
};

/// What a mixed solve needs besides the lengths.
struct PlanformInput {
  const CavityHost* host = nullptr;
  const std::vector<SideGeometry>* sides = nullptr;
  const CavityOptions* options = nullptr;
  const std::vector<Vec3>* v_in = nullptr;  ///< inflow per unknown, then per wake cell [m/s]
  double v_ref = 1.0;
  const Eigen::VectorXd* phi_explicit = nullptr;
  const Eigen::VectorXd* sigma_wet = nullptr;
  const CavityWakeMatrices* wake = nullptr;  ///< the cells' influences (nullptr: no supercavity)
  /// G columns (A^-1 S e_u for an unknown, the cell response for cell_base + c) and their indices.
  std::function<const Eigen::MatrixXd&(const std::vector<int>&, std::vector<int>*)> columns;
};

/// The mixed solve with side s ending at length[s] (on a panel edge); q_lag the lagged surface
/// velocity per unknown (the cells take their side's TE panel's).
void SolvePlanform(const PlanformInput& in, const std::vector<SideLag>& lag, const std::vector<Vec3>& q_lag,
                   const std::vector<double>& length, Planform* p);

}  // namespace hf

/// \file propeller_time_domain.hpp
/// \brief The propeller's time-domain hydroelastic response in a wake (paper (Young 2007) sect. 5,
/// Figs. 19-22; eqs. 45-47): the unsteady rigid-blade BEM (solver/bem/unsteady_solver.hpp) gives
/// F(t) over one periodic revolution; the lumped added mass and damping of the undeformed blade
/// (hydro_matrices.hpp, damping convected by the steady flow at the mean advance ratio) and
/// K_eff = K + K_sigma - Omega^2 M_P with the prestress of the mean load enter
/// RunTimeDomain (time_domain.hpp). Reported: rigid and elastic (F + f, eq. 47) force coefficients of
/// the key blade per blade angle (ship-fixed frame, as UnsteadyResult) and their harmonics, the tip
/// trailing-edge displacement (blade frame) and the stress history.
/// Assumptions: every blade responds like the key blade with its lag (identical blades); the BEM
/// loads are those of the rigid blade (the elastic motion enters the fluid only through M^Lh and
/// D^Lh, as in the paper); linear structure about the undeformed geometry; Coriolis neglected.
#pragma once

#include <Eigen/Core>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/time_domain.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/modal.hpp"

namespace hf {

struct PropellerTimeDomainOptions {
  double advance_ratio = 0.833;
  double rpm = 0.0;
  double diameter = 0.0;
  double hub_ratio = 0.2;          ///< r_h / R: disc mean of the wake for the steady flow of the damping
  UnsteadyOptions unsteady;        ///< step, revolutions, Kutta, friction, rho (keep_fields forced on)
  LiftingHydroOptions hydro;       ///< elastic wake model and damping of the coupling matrices
  TimeDomainOptions time;          ///< HHT and periodicity
  bool spin_softening = true;
  bool stress_stiffening = true;
  int wet_modes = 3;               ///< wet modes reported (lumped)
};

struct PropellerTimeDomainResult {
  Status status;
  UnsteadyResult bem;              ///< the rigid-blade unsteady solution
  TimeDomainResult response;       ///< the structural response
  Eigen::MatrixXd rigid;           ///< steps x 6: key blade coefficients, rigid (= bem.blade)
  Eigen::MatrixXd elastic;         ///< steps x 6: with the hydroelastic force f added (eq. 47)
  ModalResult wet;                 ///< wet modes at the rpm (lumped added mass, mean-load prestress)
  LumpedHydro lumped;
  int tip_node = 0;
  double seconds_bem = 0, seconds_structure = 0;
};

/// `panels`: the mesher's propeller mesh whose wake panels span the unsteady step (no
/// re-panelling); `solid` its solid mesh.
PropellerTimeDomainResult RunPropellerTimeDomain(const PanelMesh& panels, const SolidMesh& solid,
                                                 const Material& material, const WakeField& wake,
                                                 const PropellerTimeDomainOptions& options);

}  // namespace hf

/// \file added_mass.hpp
/// \brief The still-water added mass of a blade for wet modes at any shaft speed (modal, campbell):
/// no flow is needed (frozen wake, no damping; paper eqs. 35-40).
#pragma once

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/coupling/hydro_matrices.hpp"

namespace hf {

/// Added-mass matrices of the undeformed propeller: C of the key-blade problem with all blades in
/// phase, frozen wake (the hydrodynamic-matrix stage of EvaluatePropeller alone).
/// \param rho fluid density [kg/m^3]; \param repanel_wake RepanelWake first.
Status PropellerAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool repanel_wake,
                          HydroelasticMatrices* out);

/// Still-water added mass of a foil or closed body: all panels but the root cap are wetted; with
/// `root_wall`, the root plane y = 0 is a rigid wall (method of images) and the root cap panels
/// are removed (they lie on the wall); without it the root cap is part of the body.
Status FoilAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool root_wall,
                     HydroelasticMatrices* out);

}  // namespace hf

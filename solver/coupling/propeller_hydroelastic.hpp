/// \file propeller_hydroelastic.hpp
/// \brief Steady hydroelastic analysis of a propeller blade (paper sect. 2.6-2.9; its stated
/// future work for the deformed-blade iteration), and the still-water added mass of a foil.
///
/// Propeller, at one operating point (advance ratio J, shaft speed n):
/// 1. rigid blade: steady key-blade BEM (steady_solver.hpp) -> K_T, K_Q and per-panel forces (the
///    load F of paper eq. 11);
/// 2. coupling matrices on the undeformed blade: C = A^-1 B (and QC), lumped M^Lh, D^Lh
///    (hydro_matrices.hpp);
/// 3. static response (K - Omega^2 M_P) u = f_c(Omega) + f_h (paper eq. 10 without the inertia and
///    damping terms), f_h = the panel pressure and friction forces moved to the nodes by the
///    element face shape functions (load_transfer.hpp) or to the corners (wetted_surface.hpp);
///    force and moment conserved exactly either way;
///    linear elasticity, small displacements, the load of the deformed blade applied to the
///    undeformed structural model;
/// 4. deformed-blade iteration (beyond the paper): the BEM re-solved on the blade displaced by u
///    (DeformPanelMesh: all Z blades deform alike, wake translated with the trailing edge), new
///    loads, new u, with under-relaxation u <- u + w (u_new - u), until |K_T^k - K_T^(k-1)| <
///    kt_tolerance; the added mass stays that of the undeformed blade;
/// 5. modes at the final state: K_eff = K + K_sigma(sigma0) - Omega^2 M_P with the prestress of the
///    final centrifugal + hydrodynamic load (rotation.hpp; Coriolis neglected); dry modes (M), wet
///    modes with the lumped M^Lh (paper eq. 48) and, in a basis of dry modes, with the consistent
///    M^h (lumping error).
#pragma once

#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/deformed_mesh.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/bem/propeller_influence.hpp"
#include "solver/bem/steady_solver.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/load_transfer.hpp"
#include "solver/coupling/wet_modes.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"

namespace hf {

struct PropellerHydroelasticOptions {
  double advance_ratio = 0.833;   ///< J = V_A / (n D) [-]
  double rpm = 0.0;               ///< n [rev/min] > 0: loads are dimensional (rho n^2 D^4 K_T)
  double diameter = 0.0;          ///< D [m]
  SteadyOptions bem;              ///< Kutta condition, friction, fluid density (bem.rho)
  bool repanel_wake = true;       ///< RepanelWake before every BEM solve
  LiftingHydroOptions hydro;      ///< elastic wake model, damping
  bool spin_softening = true;
  bool stress_stiffening = true;
  ModalOptions modal;             ///< number of modes etc. (dry and lumped wet)
  int consistent_basis = 30;      ///< dry modes of the consistent wet problem; 0 = lumped only
  bool deformed_iteration = true;
  double kt_tolerance = 1e-5;     ///< |Delta K_T| between iterations [-]
  double relaxation = 1.0;        ///< w in (0, 1]
  int max_iterations = 30;
  double pitch_r_over_R = 0.7;    ///< section whose nose-tail pitch is reported
  /// Panel forces to nodes: element face shape functions (load_transfer.hpp, default) or the
  /// paper's corner average (F_i / 4 per corner, wetted_surface.hpp). Both conserve force and moment.
  bool consistent_load_transfer = true;
};

/// One BEM solve of the iteration.
struct HydroelasticIterate {
  double kt = 0, kq = 0;          ///< friction-corrected, all blades
  double max_displacement = 0;    ///< max nodal |u| after the FE solve [m]
  double delta_kt = 0;            ///< |K_T - previous K_T| (0 for the rigid solve)
};

struct PropellerHydroelasticResult {
  Status status;                  ///< first failure, or kNotConverged when the iteration did not settle
  OpenWaterPoint rigid;           ///< BEM on the undeformed blade
  OpenWaterPoint deformed;        ///< BEM on the final deformed blade (= rigid without iteration)
  std::vector<HydroelasticIterate> iterations;
  SectionPitch pitch_rigid, pitch_deformed;
  HydroelasticMatrices hydro;     ///< on the undeformed blade
  LumpedHydro lumped;
  Eigen::VectorXd u_full;         ///< final static displacement, full DOFs [m]
  Eigen::VectorXd hydro_load;     ///< final nodal hydrodynamic load, free DOFs [N]
  Eigen::Vector3d hydro_force = Eigen::Vector3d::Zero();  ///< its resultant (key blade) [N]
  ModalResult dry, wet;           ///< at the final prestressed state
  ReducedWetModes wet_consistent; ///< empty when consistent_basis = 0
  PanelMesh deformed_panels;      ///< the final deformed BEM mesh (re-panelled wake)
  double seconds_bem = 0, seconds_coupling = 0, seconds_static = 0, seconds_modal = 0;
};

/// Runs steps 1-5. `panels`: the mesher's propeller mesh with its wake (and hub, optional);
/// `solid`: its solid mesh (outer corner nodes = key-blade panel nodes). Failures come back in
/// status (the parts computed before are kept).
PropellerHydroelasticResult RunPropellerHydroelastic(const PanelMesh& panels, const SolidMesh& solid,
                                                     const Material& material,
                                                     const PropellerHydroelasticOptions& options);

/// Added-mass matrices of the undeformed propeller (no flow needed: frozen wake, no damping) for
/// wet modes at any rpm (modal, campbell): C of the key-blade problem with all blades in phase.
Status PropellerAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool repanel_wake,
                          HydroelasticMatrices* out);

/// Still-water added mass of a foil or closed body: all panels but the root cap are wetted; with
/// `root_wall`, the root plane y = 0 is a rigid wall (method of images) and the root cap panels
/// are removed (they lie on the wall); without it the root cap is part of the body.
Status FoilAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool root_wall,
                     HydroelasticMatrices* out);

}  // namespace hf

/// \file propeller_evaluation.hpp
/// \brief One design-point evaluation of a propeller blade: the coupled chain of Young (2007)
/// sect. 2.6-2.9 run stage by stage, shared by every propeller analysis and by the optimiser.
///
/// At one operating point (advance ratio J, shaft speed n) on given meshes and material, in order:
/// 1. **steady BEM** on the rigid blade (steady_solver.hpp): K_T, K_Q and the per-panel forces, the
///    load F of paper eq. 11 at the caller's n (shaft_speed.hpp);
/// 2. **hydrodynamic matrices** on the undeformed blade: C = A^-1 B, M^h (and QC, D^h when
///    `hydro.damping`; the damping convects with the steady flow), lumped per direction
///    (hydro_matrices.hpp, paper eqs. 35-44); without the steady stage, the frozen-wake added mass
///    of the factored key-blade system alone (no flow needed);
/// 3. **static response** (K - Omega^2 M_P) u = f_c(Omega) + f_h (paper eq. 10 without inertia and
///    damping), f_h the panel forces moved to the structural nodes by the element face shape
///    functions (load_transfer.hpp) or to the corners (wetted_surface.hpp); linear elasticity, small
///    displacements; the prestress of this load stiffens the modes (K_eff = K + K_sigma - Omega^2
///    M_P, rotation.hpp; Coriolis neglected). With the time-domain stage the load is the revolution
///    mean of the unsteady loads instead;
/// 4. **deformed-blade iteration** (beyond the paper): the BEM re-solved on the blade displaced by u
///    (all Z blades alike, wake translated with the trailing edge), u <- u + w (u_new - u) until
///    |K_T^k - K_T^(k-1)| < kt_tolerance; the added mass stays that of the undeformed blade;
/// 5. **stresses** at the solid nodes (extrapolated from the Barlow points, averaged at shared
///    nodes) and the blade volume;
/// 6. **modes** at the prestressed state: dry (M), wet with the lumped M^Lh (paper eq. 48), and in
///    a basis of dry modes with the consistent M^h;
/// 7. **unsteady BEM** in the wake (unsteady_solver.hpp): per-step blade and bearing coefficients;
/// 8. **time-domain response** (HHT-alpha, time_domain.hpp) to the unsteady loads with the
///    hydroelastic force f = -M^Lh u'' - D^Lh u' (paper eqs. 45-47) and the rigid and elastic
///    key-blade coefficients.
/// A stage runs when it is asked for or a later asked-for stage needs it. Failures come back in
/// `status` with the stage named; the parts computed before are kept.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "parametrization/core/status.hpp"
#include "parametrization/meshing/deformed_mesh.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/bem/steady_solver.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "parametrization/flow/wake_field.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/coupling_options.hpp"
#include "solver/coupling/time_domain.hpp"
#include "solver/coupling/wet_modes.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"  // RotationOptions; TrackModes for callers that follow modes

namespace hf {

/// One BEM solve of the deformed-blade iteration.
struct HydroelasticIterate {
  double kt = 0, kq = 0;          ///< friction-corrected, all blades
  double max_displacement = 0;    ///< max nodal |u| after the FE solve [m]
  double delta_kt = 0;            ///< |K_T - previous K_T| (0 for the rigid solve)
};

/// Wall time of each stage [s].
struct EvaluationTimings {
  double bem = 0, hydro_matrices = 0, structure = 0, modes = 0, unsteady = 0, time_domain = 0;
};

struct PropellerEvaluation {
  Status status;                  ///< first failure (stage named), or a kept kNotConverged
  // 1, 4: steady BEM.
  OpenWaterPoint rigid;           ///< on the undeformed blade
  OpenWaterPoint deformed;        ///< on the final deformed blade (= rigid without iteration)
  std::vector<HydroelasticIterate> iterations;
  SectionPitch pitch_rigid, pitch_deformed;  ///< with measure_pitch
  PanelMesh deformed_panels;      ///< the final deformed BEM mesh (iteration only)
  // 2.
  HydroelasticMatrices hydro;
  LumpedHydro lumped;
  // 3, 5.
  Eigen::VectorXd u_full;         ///< static displacement, full DOFs [m]
  Eigen::VectorXd hydro_load;     ///< final nodal hydrodynamic load, free DOFs [N]
  Eigen::Vector3d hydro_force = Eigen::Vector3d::Zero();  ///< resultant of the panel forces (key blade) [N]
  std::vector<double> von_mises, max_principal;  ///< per solid node [Pa]
  double volume = 0;              ///< key blade solid volume [m^3]
  // 6.
  ModalResult dry, wet;
  ReducedWetModes wet_consistent;
  Eigen::VectorXd shape_stiffness, shape_mass;  ///< quadratic forms of options.shapes
  // 7, 8.
  UnsteadyResult unsteady;
  TimeDomainResult response;
  Eigen::MatrixXd rigid_coefficients;    ///< steps x 6: key blade, ship frame (= unsteady.blade)
  Eigen::MatrixXd elastic_coefficients;  ///< steps x 6: with the hydroelastic force f added (eq. 47)
  int tip_node = 0;               ///< solid node of the tip displacement history
  EvaluationTimings timings;
};

/// Runs the asked-for stages. `panels`: the mesher's propeller mesh with its wake (and hub,
/// optional); `solid`: its solid mesh (outer corner nodes = key-blade panel nodes).
PropellerEvaluation EvaluatePropeller(const PanelMesh& panels, const SolidMesh& solid, const Material& material,
                                      const PropellerEvaluationOptions& options);

}  // namespace hf

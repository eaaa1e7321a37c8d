/// \file propeller_design.hpp
/// \brief One design evaluation of a propeller blade for the optimiser: design vector ->
/// blade -> BEM panels and solid mesh -> the propeller evaluation of solver/coupling
/// (propeller_evaluation.hpp: steady BEM on the rigid blade, lumped added mass, static centrifugal +
/// hydrodynamic response and prestress, nodal stresses, wet modes, optionally the unsteady BEM in a
/// wake) -> stress aggregate, mass and the force harmonic.
///
/// Model choices (named so that a user can judge the numbers):
/// - loads of the rigid (undeformed) blade: the deformed-blade iteration (EvaluatePropeller stage 4)
///   is left out, because its tolerance (|dK_T| < 1e-5) would be noise in the finite differences of
///   every functional; for the shipped studies it changes K_T by < 0.1 % (docs/validation.md C3);
/// - the helical wake keeps the mesher's panels (no RepanelWake): re-panelling picks an integer
///   number of wake panels from the trailing-edge panel length, a jump in every functional when a
///   design change crosses a count;
/// - the pressure Kutta condition is solved to a tight tolerance (PropellerDesignSetup::bem) for the
///   same reason;
/// - wet modes with the lumped added mass (paper eq. 48) of the key-blade problem, all blades
///   in phase, frozen elastic wake; Coriolis neglected; prestress of the centrifugal + mean
///   hydrodynamic load (K_eff = K + K_sigma - Omega^2 M_P).
///
/// Stress aggregate: the von Mises (or largest principal) stress at every solid node (the stress
/// tensor extrapolated from the Barlow points and averaged at shared nodes; docs/theory.md 5.4),
/// g = sigma / sigma_ref, and the
/// Kreisselmeier-Steinhauser function KS = g_max + ln(sum exp(rho (g - g_max))) / rho
/// (docs/theory.md 9; g_max <= KS <= g_max + ln N / rho).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "parametrization/core/status.hpp"
#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/geometry/blade_variable.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "optimizer/propeller/design_options.hpp"

namespace hf {





/// Wall time of each stage of one evaluation [s].
struct DesignTimings {
  double geometry = 0, bem = 0, added_mass = 0, structure = 0, modes = 0, unsteady = 0;
  double Total() const { return geometry + bem + added_mass + structure + modes + unsteady; }
};

/// What one evaluation gives.
struct DesignPoint {
  Status status;
  PropellerParams params;          ///< the blade of x
  double youngs_modulus = 0;       ///< E of x [Pa]
  double kt = 0, kq = 0, eta = 0;  ///< friction-corrected, all blades
  double mass = 0;                 ///< key blade [kg]
  double ks = 0;                   ///< KS of sigma / stress_reference
  double max_stress = 0;           ///< max over the nodes [Pa]
  double force_harmonic = 0;       ///< |F_k| of the chosen coefficient (0 when disabled)
  Eigen::VectorXd frequencies_hz;  ///< wet, rotating (empty when modes were not asked for)
  Eigen::VectorXd eigenvalues;     ///< omega^2 of the wet modes
  Eigen::MatrixXd modes;           ///< free DOFs x modes, psi^T (M + M^Lh) psi = 1
  /// Quadratic forms with given shapes (EvaluateDesign's `shapes`): a_j = psi_j^T K_eff psi_j,
  /// b_j = psi_j^T (M + M^Lh) psi_j at this design (semi-analytic eigenvalue derivatives).
  Eigen::VectorXd shape_stiffness, shape_mass;
  Eigen::VectorXd u_full;          ///< static displacement, full DOFs [m]
  /// Per solid node: von Mises (or max principal) of the nodal stress tensor, extrapolated from the
  /// Barlow points and averaged over the elements sharing the node (NodalStresses) [Pa]; the surface
  /// values a designer reads (the Barlow points lie inside, at +-1/sqrt 3 of the thickness).
  std::vector<double> nodal_stress;
  PanelMesh panels;                ///< kept when asked for (plots, VTU)
  SolidMesh solid;
  DesignTimings timings;
};

/// What to compute besides the steady functionals.
struct DesignRequest {
  bool modes = true;                          ///< wet eigen-solve
  const Eigen::MatrixXd* shapes = nullptr;    ///< quadratic forms with these (free DOFs x k)
  bool keep_meshes = false;
};

/// KS = g_max + ln(sum exp(rho (g - g_max))) / rho of g = stress / reference.
double KsAggregate(const std::vector<double>& stress, double reference, double rho);

/// Evaluates design x (size = setup.variables.size()). Never throws on a numerical failure or an
/// invalid blade: the status says what failed (kInvalidInput for a blade the generator refuses,
/// naming the quantity and station).
DesignPoint EvaluateDesign(const PropellerDesignSetup& setup, const Eigen::VectorXd& x, const DesignRequest& request);

/// Evaluates designs (setups[i], xs[i]) at once: OpenMP over the list, `threads` at a time (0 = the
/// OpenMP default); nested solver loops then run on one thread each. Exceptions become statuses.
std::vector<DesignPoint> EvaluateDesigns(const std::vector<const PropellerDesignSetup*>& setups,
                                         const std::vector<Eigen::VectorXd>& xs, const DesignRequest& request, int threads);

/// The blade and Young's modulus of x (throws hf::InputError for an invalid blade).
PropellerParams DesignParams(const PropellerDesignSetup& setup, const Eigen::VectorXd& x, double* youngs_modulus);

}  // namespace hf

/// \file wet_modes.hpp
/// \brief Natural frequencies of the blade in water (paper eq. 48; docs/theory.md 7.3):
/// \f[ [K_{eff} - \omega^2 (M + M^h)]\,\psi = 0, \f]
/// damping neglected in the eigenproblem (as the paper does: no complex eigen-extraction), with
/// K_eff = K + K_sigma - Omega^2 M_P of the rotating blade (rotation.hpp) or K at rest.
///
/// Two forms of M^h:
/// - lumped (the paper's): M + M^Lh is sparse SPD (the lumped entries are >= 0, hydro_matrices.hpp)
///   and is solved by SolveModal (CHOLMOD shift-invert Lanczos) exactly like the dry problem;
/// - consistent, in a reduced basis (to measure the lumping error): with m structural shapes Phi
///   (the dry modes by default, mass-normalised), K_r = Phi^T K_eff Phi, M_r = Phi^T M Phi +
///   Phi^T M^h_s Phi (M^h_s the symmetric part, ReducedAddedMass), and the dense generalised
///   symmetric eigenproblem K_r y = lambda M_r y; psi = Phi y. Converges from above as m grows
///   (Rayleigh-Ritz); M_r must be positive definite, otherwise the status says so.
#pragma once

#include <Eigen/Core>

#include "parametrization/core/status.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/modal.hpp"

namespace hf {

/// M + diag(lumped) on the free DOFs (lumped: full-DOF vector, 3 N_nodes; constrained DOFs dropped).
/// \throws hf::Error on a size mismatch.
SparseMatrix WetMass(const SparseMatrix& M, const DofMap& dofs, const Eigen::VectorXd& lumped);

/// Wet modes with the lumped added mass. kNotPositiveDefinite (message naming the DOF) when a
/// lumped entry is negative or not finite; otherwise SolveModal's outcome.
ModalResult SolveWetModesLumped(const SparseMatrix& K, const SparseMatrix& M, const DofMap& dofs,
                                const Eigen::VectorXd& lumped, const ModalOptions& options);

struct ReducedWetModes {
  Status status;
  Eigen::VectorXd eigenvalues;     ///< omega^2 [rad^2/s^2], ascending
  Eigen::VectorXd frequencies_hz;  ///< [Hz]
  Eigen::MatrixXd modes;           ///< free DOFs x num_modes, psi^T (M + M^h_s) psi = 1
  int basis = 0;                   ///< m
  /// Smallest eigenvalue of M_r relative to its largest (> 0 for a positive definite wet mass).
  double mass_conditioning = 0.0;
};

/// Consistent wet modes in the basis `basis` (free DOFs x m, e.g. ModalResult::modes of the dry
/// problem); the lowest num_modes <= m are returned.
ReducedWetModes SolveWetModesConsistent(const SparseMatrix& K, const SparseMatrix& M, const DofMap& dofs,
                                        const HydroelasticMatrices& h, const Eigen::MatrixXd& basis,
                                        int num_modes);

/// T Phi for free-DOF shapes Phi (expanded with zeros on the constrained DOFs): the panel normal
/// velocities of each shape (N_panels x m).
Eigen::MatrixXd PanelNormalShapes(const WettedSurface& surface, const DofMap& dofs, const Eigen::MatrixXd& free_shapes);

}  // namespace hf

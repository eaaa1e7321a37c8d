/// \file modal_options.hpp
/// \brief The options of SolveModal (modal.hpp), apart from the solver so that a configuration can
/// hold them without the solver's headers. num_modes is the default of the case key fem.modes.
#pragma once

namespace hf {

/// How SolveModal runs the shift-and-invert Lanczos iteration. Both search the same Krylov space
/// of (K - sigma M)^{-1} M with one CHOLMOD LL^T factor of K - sigma M:
/// - kStandardForm (default): Spectra's SymEigsSolver on C = L^{-1} P M P^T L^{-T} (eigenvalues
///   mu = 1 / (lambda - sigma)); one back solve, one M product and one forward solve per step and
///   no M-inner products (measured 2-3x faster).
/// - kGeneralizedShiftInvert: Spectra's SymGEigsShiftSolver in ShiftInvert mode with the
///   CHOLMOD-backed CholmodShiftInvertOp and an M product operator (docs/theory.md 7.3); kept as
///   the reference implementation and checked against the default in the tests.
enum class ModalMethod { kStandardForm, kGeneralizedShiftInvert };

struct ModalOptions {
  ModalMethod method = ModalMethod::kStandardForm;
  int num_modes = 10;         ///< nev, 1 <= nev < n
  int ncv = 0;                ///< Lanczos basis size, nev < ncv <= n; 0 = min(n, max(2 nev + 1, nev + 20))
  double shift = 0.0;         ///< sigma [rad^2/s^2]; must be below omega_1^2 (0 for a clamped model)
  double tolerance = 1e-10;   ///< Spectra's relative tolerance on the Ritz values
  int max_iterations = 1000;  ///< restarts
};

}  // namespace hf

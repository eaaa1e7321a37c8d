/// \file rotation.hpp
/// \brief Blade rotating about the shaft axis, in the blade-fixed frame (docs/theory.md 6; the
/// centrifugal force of paper sect. 2.4): centrifugal prestress, spin softening and stress
/// stiffening, and Campbell sweeps over rpm.
///
/// With \f$\Omega = \Omega e\f$ (e the unit shaft axis, origin X_0 on the axis) and
/// \f$P = I - e e^T\f$:
/// - centrifugal body force \f$b = \rho\Omega^2 P (X - X_0)\f$ from the undeformed coordinates,
///   consistent load \f$f_c = \int \rho\Omega^2 N^T P (X - X_0)\, dV\f$ [N] (with the spin
///   softening below, the paper's \f$F_c = -m\Omega\times[\Omega\times(x + u)]\f$, sect. 2.4);
/// - spin softening \f$K_\Omega = -\Omega^2 M_P\f$, \f$M_P = \int \rho N^T P N\, dV\f$ [N/m] (the
///   displacement-dependent part \f$\rho\Omega^2 P u\f$ of the body force moved to the left side);
/// - static prestress: \f$(K - \Omega^2 M_P) u_0 = f_c + f_{extra}\f$, \f$\sigma^0 = D B u_0\f$ at
///   the points of the stiffness rule, recomputed at every rpm (\f$\sigma^0 \propto \Omega^2\f$ for
///   a pure centrifugal load);
/// - stress (geometric) stiffness \f$(K_\sigma)_{ab} = [\int \nabla N_a^T \sigma^0 \nabla N_b\, dV] I_3\f$
///   (tension stiffens);
/// - modal problem at rpm n: \f$[K + K_\sigma(\sigma^0) - \Omega^2 M_P]\psi = \omega^2 M \psi\f$.
///
/// **Coriolis (gyroscopic) terms \f$G = 2\int\rho N^T[\Omega\times]N\, dV\f$ are neglected**, as in
/// the paper (Young 2007, sect. 2.4) and docs/theory.md 6: the problem stays real symmetric. This
/// is the usual approximation for slowly rotating blades; the frequencies are those of the
/// rotating frame.
///
/// Check (docs/validation.md S6): a uniform slender cantilever rotating about an axis through its
/// root, perpendicular to it, follows Southwell's \f$\omega^2 = \omega_0^2 + a\Omega^2\f$ with
/// a = 1.192 for the first flapwise mode (motion along e: no spin softening) and a = 0.192 for the
/// first lead-lag mode (motion in the plane of rotation: stiffening 1.192 minus spin softening 1).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "parametrization/core/status.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/modal.hpp"

namespace hf {

/// Shaft rotation of one analysis.
struct RotationOptions {
  double rpm = 0;                                        ///< shaft speed n [rev/min], finite; Omega = 2 pi n / 60 (sign irrelevant: only Omega^2 enters)
  Eigen::Vector3d axis{1, 0, 0};                         ///< shaft axis e (normalised here), non-zero; hydroflex's shaft is +x
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      ///< a point X_0 on the shaft axis [m]
  bool spin_softening = true;     ///< include -Omega^2 M_P (in the static solve and in K_eff)
  bool stress_stiffening = true;  ///< include K_sigma of the centrifugal (+ extra) prestress
  /// Throws hf::InputError (key: the field, "rpm", "axis" or "origin") on a non-finite rpm, a
  /// zero/non-finite axis or a non-finite origin.
  void Validate() const;
  /// Omega = 2 pi rpm / 60 [rad/s].
  double Omega() const;
};

/// Rotating-frame stiffness at one rpm.
struct RotatingState {
  Status status;        ///< not ok when K - Omega^2 M_P is not positive definite (or singular)
  Eigen::VectorXd u0;   ///< free DOFs: static centrifugal (+ extra) deflection [m]; zeros at rpm 0
  SparseMatrix K_eff;   ///< K + K_sigma(sigma0) - Omega^2 M_P (free DOFs) [N/m]; = K at rpm 0
  double omega = 0.0;   ///< Omega [rad/s]
  /// Prestress sigma0 [Pa] at each element's StiffnessRule points (empty without stress stiffening
  /// or at rpm 0).
  std::vector<std::vector<Vector6d>> prestress;
  double static_rcond = 0.0;  ///< CHOLMOD rcond of K - Omega^2 M_P (0 at rpm 0: no solve)
};

/// Stiffness of the rotating blade: solves \f$(K - \Omega^2 M_P) u_0 = f_c(\Omega) + f_{extra}\f$,
/// samples \f$\sigma^0 = D B u_0\f$ at the stiffness-rule points, assembles \f$K_\sigma(\sigma^0)\f$
/// and returns \f$K_{eff} = K + K_\sigma - \Omega^2 M_P\f$ (Coriolis neglected). At rpm = 0 returns
/// K unchanged (and u0 = 0, even with an extra load: the prestress of a non-rotating blade under a
/// mean load is not included at rpm 0).
/// \param as assembler of the mesh (not owned).
/// \param K stiffness as.Stiffness() (free DOFs).
/// \param extra_load optional extra static load on the free DOFs [N] (e.g. the mean hydrodynamic
///        load), added to f_c; its prestress enters K_sigma too. Not owned, may be null.
/// Never throws on a numerical failure: a non-SPD K - Omega^2 M_P (Omega above the lowest
/// spin-softened frequency, or an unclamped model) gives a non-ok status; K_eff is then K.
/// \throws hf::InputError for bad options, hf::Error for wrong sizes.
RotatingState RotatingStiffness(const Assembler& as, const SparseMatrix& K, const RotationOptions& o,
                                const Eigen::VectorXd* extra_load = nullptr);

/// Frequencies over a list of shaft speeds (Campbell diagram).
struct CampbellResult {
  Status status;                   ///< ok if every rpm succeeded; else the first failure (rpm named)
  std::vector<double> rpm;         ///< the requested rpm, in the given order
  /// rows = rpm, cols = modes [Hz]. Column j is one physical mode tracked by MAC (shapes on the free
  /// DOFs) against the previous successful rpm, not the j-th lowest frequency: modes that cross keep
  /// their column. Columns are ordered by frequency at the first successful rpm. NaN for a failed rpm.
  Eigen::MatrixXd frequencies_hz;
  /// The modal solutions as returned by SolveModal (ascending eigenvalues, index order).
  std::vector<ModalResult> modal;
  /// mode_index(i, j) = column of modal[i].modes that tracked mode j is at rpm[i] (-1 if failed).
  Eigen::MatrixXi mode_index;
  /// MAC of each assignment against the previous rpm (1 at the first rpm; low values, say < 0.8,
  /// mean doubtful tracking, e.g. a mode leaving the computed window).
  Eigen::MatrixXd tracking_mac;
};

/// Campbell sweep: for each rpm, RotatingStiffness (base options with that rpm) and
/// SolveModal(K_eff, M, mo); modes tracked by MAC (greedy: the largest remaining MAC is assigned
/// first) against the previous successful rpm. Tracking is only as good as the rpm steps are fine:
/// modes that change shape a lot between two steps, or that leave the lowest mo.num_modes, can be
/// mis-tracked (see tracking_mac). Coriolis neglected (see RotatingStiffness).
/// \param M consistent mass as.Mass() (free DOFs).
/// \param base rotation options; base.rpm is ignored.
CampbellResult CampbellSweep(const Assembler& as, const SparseMatrix& K, const SparseMatrix& M,
                             const std::vector<double>& rpm, const ModalOptions& mo, const RotationOptions& base);

/// Greedy MAC assignment used by CampbellSweep: returns perm with perm[j] = column of `current`
/// matched to column j of `previous` (each column used once), and the matched MAC values.
/// Requires current.cols() >= previous.cols().
std::vector<int> TrackModes(const Eigen::MatrixXd& previous, const Eigen::MatrixXd& current,
                            std::vector<double>* matched_mac = nullptr);

}  // namespace hf

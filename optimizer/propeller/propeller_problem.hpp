/// \file propeller_problem.hpp
/// \brief The propeller design problem: objective and constraints of EvaluateDesign
/// (propeller_design.hpp), scaled to O(1) by their values at the start, with finite-difference
/// gradients over design points evaluated in parallel (OpenMP) and semi-analytic wet-frequency
/// sensitivities.
///
/// Functionals (each normalised by its start value F0, so the start has f = 1):
///   mass (key blade), ks_stress (KS of von Mises or max principal, sigma_ref = the start's maximum),
///   kt (K_T), force_harmonic (|F_k| of a chosen unsteady coefficient in the wake).
/// Constraints (g <= 0, h = 0):
///   kt band     |K_T / K_T* - 1| <= tol  ->  K_T/K_T* - 1 - tol <= 0 and 1 - tol - K_T/K_T* <= 0;
///   kt minimum  1 - K_T/K_T* <= 0;  kt equal  K_T/K_T* - 1 = 0  (K_T* = target, default the start);
///   ks_stress   KS/(r KS0) - 1 <= 0;  mass  m/(r m0) - 1 <= 0;  force_harmonic  F/(r F0) - 1 <= 0;
///   frequency windows (frequency_windows.hpp) of MAC-tracked modes.
///
/// Gradients. Every functional by finite differences of EvaluateDesign at x +- h e_k (central) or
/// x + h e_k (forward), h = step x (upper - lower) (a fixed fraction of each variable's range;
/// central points may lie up to h outside the bounds), the points evaluated in parallel. The wet
/// eigenvalues by the eigenvalue sensitivity (docs/theory.md 9), simple lambda with
/// psi^T M_w psi = 1:
///   d lambda / dp = psi^T (dK_eff/dp - lambda dM_w/dp) psi,   df/dp = (d lambda/dp) / (8 pi^2 f),
/// with M_w = M + M^Lh and K_eff = K + K_sigma(sigma0) - Omega^2 M_P, whose derivatives are the
/// same differences of the assembled matrices (semi-analytic: no eigen-solve at the perturbed
/// points). They contain every dependence on p: element geometry (K, M, M_P), the prestress through
/// the static solution u0(p) (the static problem is re-solved at the perturbed geometry), and the
/// added mass M^Lh(p) of the BEM on the perturbed blade. `analytic_frequencies: false`, and the
/// forward scheme, instead re-solve the eigenproblem at each perturbed point and track the mode by
/// MAC: the fixed-shape forms psi^T K_eff(p) psi are strongly curved where the eigenvalue is not
/// (thickness of the DTMB 4119: a''/a' = 72, against 0.6 for lambda), so a one-sided difference of
/// them is O(36 h) wrong (measured 3 % at h = 8e-4), while the central one is O(h^2).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "optimizer/propeller/frequency_windows.hpp"
#include "optimizer/core/problem.hpp"
#include "optimizer/propeller/propeller_design.hpp"
#include "optimizer/propeller/design_options.hpp"

namespace hf {

/// The functional named `name` (kDesignFunctionalNames); hf::InputError(key) listing the names.
DesignFunctional ParseDesignFunctional(const std::string& name, const std::string& key);
std::string ToString(DesignFunctional f);  ///< its name in kDesignFunctionalNames


/// One evaluation as the problem saw it (for history.csv and the progress line).
struct PropellerEvaluationRecord {
  Eigen::VectorXd x;
  Evaluation values;
  Status status;
  DesignPoint point;           ///< the base point of the evaluation (no meshes, shapes or fields)
  std::vector<int> tracked;    ///< current mode index of each tracked mode
  std::vector<double> mac;     ///< its MAC with the start shape
  double seconds = 0;
};

class PropellerProblem final : public Problem {
 public:
  /// Evaluates the start (x = initial values), records F0, sigma_ref, the reference mode shapes and
  /// the frequency windows. Throws hf::InputError for a bad setup, keyed by the field of the
  /// PropellerProblemSetup ("gradient.step", "constraint_guard", "design.variables[0].lower",
  /// "design.rpm", "windows.margin", ...), or hf::Error with the status message when the start
  /// itself cannot be evaluated.
  explicit PropellerProblem(PropellerProblemSetup setup);

  std::vector<DesignVariable> Variables() const override;
  std::vector<std::string> InequalityNames() const override { return ineq_names_; }
  std::vector<std::string> EqualityNames() const override { return eq_names_; }
  Status Evaluate(const Eigen::VectorXd& x, bool with_gradients, Evaluation* out) override;

  /// Called after every Evaluate (from the calling thread).
  void SetObserver(std::function<void(const PropellerEvaluationRecord&)> f) { observer_ = std::move(f); }

  const PropellerProblemSetup& setup() const { return setup_; }
  const DesignPoint& start() const { return start_; }
  Eigen::VectorXd StartX() const;
  const std::vector<FrequencyWindow>& windows() const { return windows_; }
  /// Shapes (free DOFs) of the tracked modes at the start.
  const Eigen::MatrixXd& reference_shapes() const { return reference_; }
  double objective_reference() const { return f0_; }

  /// Functional values of a point: F (unscaled) of `which`.
  double Functional(const DesignPoint& p, DesignFunctional which) const;
  /// Frequencies of the tracked modes of p (matched by MAC), with the match and its MAC.
  Eigen::VectorXd TrackedFrequencies(const DesignPoint& p, std::vector<int>* match, std::vector<double>* mac) const;

  /// Values (f, g, h) of a point with tracked frequencies f_tracked.
  void Values(const DesignPoint& p, const Eigen::VectorXd& f_tracked, Evaluation* out) const;

 private:
  PropellerProblemSetup setup_;
  DesignPoint start_;
  Eigen::MatrixXd reference_;
  std::vector<FrequencyWindow> windows_;
  std::vector<std::string> ineq_names_, eq_names_;
  double f0_ = 1, kt_target_ = 1, ks0_ = 1, mass0_ = 1, force0_ = 1;
  std::function<void(const PropellerEvaluationRecord&)> observer_;
};

/// d f_i / d p_k of the tracked modes by the semi-analytic eigenvalue sensitivity (documented in
/// the file comment), central differences of step h_k = step (upper_k - lower_k). Used by
/// PropellerProblem and by the gradient check. Returns tracked x variables.
struct FrequencyGradient {
  Status status;
  Eigen::VectorXd frequencies_hz;  ///< tracked modes at x
  Eigen::MatrixXd analytic;        ///< tracked x n
  Eigen::MatrixXd finite_difference;  ///< same by eigen-solves at x +- h e_k (when asked)
};
FrequencyGradient WetFrequencyGradient(const PropellerProblem& problem, const Eigen::VectorXd& x, double step,
                                       bool with_finite_difference);

}  // namespace hf

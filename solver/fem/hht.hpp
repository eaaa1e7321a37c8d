/// \file hht.hpp
/// \brief Hilber-Hughes-Taylor alpha integrator for \f$M\ddot u + C\dot u + K u = F(t)\f$, the
/// implicit scheme the paper applies to its eq. 45 (Young 2007, sect. 2.8; docs/theory.md 8;
/// Hilber, Hughes & Taylor 1977, doi:10.1002/eqe.4290050306; Hughes 2000 ch. 9).
///
/// Convention (Hughes): alpha in [-1/3, 0], gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4; other
/// codes use alpha_f = -alpha. Equilibrium at t_{n+1+alpha} = t_n + (1 + alpha) dt:
/// \f$M a_{n+1} + (1+\alpha) C v_{n+1} - \alpha C v_n + (1+\alpha) K d_{n+1} - \alpha K d_n = F(t_{n+1+\alpha})\f$.
/// alpha = 0 is the trapezoidal rule (energy conserving, no numerical damping); the spectral radius
/// at omega dt -> infinity is (1 + alpha) / (1 - alpha). Constant step: the effective matrix
/// \f$K_{eff} = M/(\beta\Delta t^2) + (1+\alpha)\gamma/(\beta\Delta t) C + (1+\alpha)K\f$ is factored once.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "parametrization/core/status.hpp"
#include "solver/fem/cholmod_llt.hpp"

namespace hf {

struct HhtOptions {
  double alpha = -0.05;  ///< Hughes' alpha, -1/3 <= alpha <= 0
  double dt = 1e-4;      ///< constant time step [s], > 0
  /// False with the field, its value and the violated range in `why`.
  bool Validate(std::string* why) const;
};

/// HHT-alpha integrator over the free DOFs. M and C may carry extra diagonal terms (added mass,
/// hydrodynamic damping): M_total = M + diag(m_extra), C_total = C + diag(c_extra), i.e. the
/// M + M^Lh and D + D^Lh of paper eq. 45.
class HhtIntegrator {
 public:
  /// \param M mass [kg] (SPD with the extra terms), C damping [N s/m] (may be 0 x 0 = none),
  /// K stiffness [N/m]; all full-storage symmetric, n x n. Copied.
  /// \param m_extra, c_extra optional extra diagonals (size n, or empty).
  HhtIntegrator(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K, const HhtOptions& options,
                const Eigen::VectorXd& m_extra = {}, const Eigen::VectorXd& c_extra = {});

  /// Sets d0, v0, computes a0 = M^-1 (F0 - C v0 - K d0) and factors K_eff once. Non-ok status for
  /// invalid options or a K_eff / M that is not positive definite.
  Status Init(const Eigen::VectorXd& d0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0, double t0 = 0.0);
  /// Sets the state directly (amplification-matrix studies); requires a successful Init before.
  void SetState(const Eigen::VectorXd& d, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  /// One step with the load F(t_{n+1+alpha}) [N].
  void Step(const Eigen::VectorXd& f_alpha);
  /// Steps until t >= t_final - dt/2 with F from `force(t)`; `observer(t, d, v, a)` after each step.
  void Run(const std::function<Eigen::VectorXd(double)>& force, double t_final,
           const std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&)>&
               observer = {});

  const Eigen::VectorXd& d() const { return d_; }  ///< displacement [m]
  const Eigen::VectorXd& v() const { return v_; }  ///< velocity [m/s]
  const Eigen::VectorXd& a() const { return a_; }  ///< acceleration [m/s^2]
  double time() const { return t_; }
  double gamma() const { return gamma_; }
  double beta() const { return beta_; }
  /// Mechanical energy 1/2 v^T M v + 1/2 d^T K d [J].
  double Energy() const;

 private:
  SparseMatrix M_, C_, K_;
  HhtOptions options_;
  double gamma_ = 0.5, beta_ = 0.25, t_ = 0.0;
  bool initialised_ = false;
  CholmodLlt keff_;
  Eigen::VectorXd d_, v_, a_;
};

}  // namespace hf

/// \file nlopt_driver.hpp
/// \brief NLopt 2.7 algorithms through its C++ API (nlopt.hpp), docs/theory.md 9 "Optimisers":
/// - LD_SLSQP: Kraft's sequential least squares QP; inequalities and equalities; dense BFGS.
/// - LD_MMA, LD_CCSAQ: Svanberg's CCSA (MMA; CCSA with quadratic approximations); inequality
///   constraints only.
/// - LN_COBYLA: Powell's derivative-free linear approximations; inequalities and equalities.
/// - LN_BOBYQA: Powell's derivative-free quadratic model; bound constraints only.
///
/// The callbacks are noexcept: every evaluation goes through an EvaluationSession that catches all
/// exceptions; when it asks for a stop, the callback calls nlopt::opt::force_stop() and returns, and
/// the reason is reported after optimize() returns (nlopt::opt::optimize throws for a non-success
/// code: that exception is caught and the code read from last_optimize_result()). Failed
/// evaluations are rejected points (driver.hpp). NLopt does not report iterations.
///
/// Behaviours of NLopt 2.7.1 measured in tests/unit/optimizer (reported, not worked around):
/// - MMA from HS71's start (1, 5, 5, 1) stops with NLOPT_XTOL_REACHED at a feasible, non-stationary
///   point (f = 24.61 instead of 17.014): a wrong "success" that no feasibility check can see.
/// - CCSA (MMA, CCSAQ) ends about 1e-6 (relative to the constraint's scale) outside active
///   constraints, with x converged only to ~1e-4 where f is flat.
/// - SLSQP with a tight tol (1e-10) ends NLOPT_ROUNDOFF_LIMITED at an accurate point.
/// - COBYLA's f test can stop it early (it compares the best values of successive trust-region
///   radii); ftol_rel = 0 leaves the x test alone.
#pragma once

#include <string>

#include "optimizer/core/driver.hpp"

namespace hf {

class NloptDriver final : public Driver {
 public:
  enum class Algorithm { kSlsqp, kMma, kCcsaq, kCobyla, kBobyqa };
  explicit NloptDriver(Algorithm algorithm) : algorithm_(algorithm) {}

  std::string name() const override;  ///< "nlopt:LD_SLSQP", ...
  bool uses_gradients() const override;
  Algorithm algorithm() const { return algorithm_; }

 protected:
  /// MMA / CCSAQ: no equality constraints; BOBYQA: no constraints at all (hf::InputError naming
  /// the algorithms that do handle them).
  void CheckSupported(const ProblemDefinition& definition) const override;
  DriverOutcome Run(EvaluationSession& session, const DriverOptions& options) override;

 private:
  Algorithm algorithm_;
};

/// NLopt's name of an nlopt_result code ("NLOPT_XTOL_REACHED", ...; "NLOPT_UNKNOWN_<code>").
std::string NloptResultName(int code);
/// Maps an nlopt_result code to a status with a message (every code of NLopt 2.7):
/// SUCCESS, STOPVAL_REACHED, FTOL_REACHED, XTOL_REACHED -> kOk; MAXEVAL_REACHED, MAXTIME_REACHED ->
/// kNotConverged; ROUNDOFF_LIMITED -> kNumericalError; INVALID_ARGS -> kInvalidInput; FAILURE,
/// OUT_OF_MEMORY, FORCED_STOP and unknown codes -> kFailure. `errmsg` (NLopt's own, may be empty)
/// is appended.
Status NloptResultToStatus(int code, const std::string& errmsg = "");

}  // namespace hf

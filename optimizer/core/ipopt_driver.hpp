/// \file ipopt_driver.hpp
/// \brief Ipopt 3.11 (Debian coinor-libipopt-dev, headers in coin/) through its TNLP interface:
/// interior point, inequalities and equalities, limited-memory (L-BFGS) Hessian of the Lagrangian
/// (`hessian_approximation limited-memory`, docs/theory.md 9), dense Jacobian.
///
/// Options set: hessian_approximation limited-memory, tol = ipopt_tol, constr_viol_tol =
/// acceptable_constr_viol_tol = ipopt_constr_viol_tol (acceptable_tol keeps Ipopt's 1e-6),
/// max_iter = max_iterations, print_level 0 (5 when verbose, with the console journal created only
/// then), no options file (Initialize("")). g_i <= 0 becomes -1e20 <= g_i <= 0 (Ipopt's "no bound"
/// is |bound| >= 1e19), h_j = 0 becomes 0 <= h_j <= 0.
///
/// Exception safety: Ipopt's callbacks go through an EvaluationSession (all exceptions caught);
/// a failed evaluation returns false from the callback, which Ipopt answers by cutting the step
/// back; a stop request (exception, repeated failures, max_evaluations) makes every later callback
/// return false and intermediate_callback return false (User_Requested_Stop), and the session's
/// reason is reported. Non-Ipopt exceptions are not rethrown by Ipopt (RethrowNonIpoptException
/// false), so none escapes OptimizeTNLP either.
#pragma once

#include <string>

#include "optimizer/core/driver.hpp"

namespace hf {

class IpoptDriver final : public Driver {
 public:
  std::string name() const override { return "ipopt"; }
  bool uses_gradients() const override { return true; }

 protected:
  void CheckSupported(const ProblemDefinition&) const override {}
  DriverOutcome Run(EvaluationSession& session, const DriverOptions& options) override;
};

/// Ipopt's name of an ApplicationReturnStatus ("Solve_Succeeded", ...; "Unknown_<code>").
std::string IpoptStatusName(int code);
/// Maps an Ipopt ApplicationReturnStatus (3.11: all 19 codes) to a status with a message:
/// Solve_Succeeded, Solved_To_Acceptable_Level, Feasible_Point_Found -> kOk;
/// Maximum_Iterations_Exceeded, Maximum_CpuTime_Exceeded, User_Requested_Stop -> kNotConverged;
/// Search_Direction_Becomes_Too_Small, Diverging_Iterates, Restoration_Failed,
/// Error_In_Step_Computation, Invalid_Number_Detected -> kNumericalError;
/// Not_Enough_Degrees_Of_Freedom, Invalid_Problem_Definition, Invalid_Option -> kInvalidInput;
/// Infeasible_Problem_Detected, the exception / memory / internal errors and unknown codes -> kFailure.
Status IpoptStatusToStatus(int code);

}  // namespace hf

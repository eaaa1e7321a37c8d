#include "optimizer/core/ipopt_driver.hpp"

// Ipopt 3.11: the include directory is coin/ (pkg-config --cflags ipopt), hence no prefix.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <exception>
#include <sstream>

#include "optimizer/core/evaluation_session.hpp"

namespace hf {

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 1e20;  ///< beyond nlp_lower/upper_bound_inf (+-1e19)

double ToIpoptBound(double b) {
  if (b == std::numeric_limits<double>::infinity()) return kIpoptInfinity;
  if (b == -std::numeric_limits<double>::infinity()) return -kIpoptInfinity;
  return b;
}

/// The reduced problem as an Ipopt TNLP. Constraint vector c = [g (m); h (p)], dense Jacobian
/// stored row by row. Every method is noexcept in effect: the session catches the problem's
/// exceptions, and the rest only copies numbers.
class HfTnlp final : public Ipopt::TNLP {
 public:
  HfTnlp(EvaluationSession& session, int max_evaluations) : s_(session), max_evaluations_(max_evaluations) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = s_.num_free();
    m = s_.num_inequalities() + s_.num_equalities();
    nnz_jac_g = n * m;
    nnz_h_lag = 0;  // limited-memory Hessian: eval_h is never called
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index k = 0; k < n; ++k) {
      x_l[k] = ToIpoptBound(s_.lower()[k]);
      x_u[k] = ToIpoptBound(s_.upper()[k]);
    }
    const int mi = s_.num_inequalities();
    for (Index i = 0; i < m; ++i) {
      g_l[i] = i < mi ? -kIpoptInfinity : 0.0;
      g_u[i] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (init_z || init_lambda) return false;  // no multipliers to warm start from (not asked by default)
    if (init_x) {
      for (Index k = 0; k < n; ++k) x[k] = s_.start()[k];
    }
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    const Evaluation* e = s_.Evaluate(x, false);
    if (e == nullptr) return false;
    obj_value = e->f;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const Evaluation* e = s_.Evaluate(x, true);
    if (e == nullptr) return false;
    for (Index k = 0; k < n; ++k) grad_f[k] = e->grad_f[k];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    const Evaluation* e = s_.Evaluate(x, false);
    if (e == nullptr) return false;
    const int mi = s_.num_inequalities();
    for (Index i = 0; i < m; ++i) g[i] = i < mi ? e->g[i] : e->h[i - mi];
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {  // structure: dense, row by row
      for (Index i = 0; i < m; ++i) {
        for (Index k = 0; k < n; ++k) {
          iRow[i * n + k] = i;
          jCol[i * n + k] = k;
        }
      }
      return true;
    }
    if (m == 0) return true;
    const Evaluation* e = s_.Evaluate(x, true);
    if (e == nullptr) return false;
    const int mi = s_.num_inequalities();
    for (Index i = 0; i < m; ++i) {
      for (Index k = 0; k < n; ++k) values[i * n + k] = i < mi ? e->jac_g(i, k) : e->jac_h(i - mi, k);
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (!s_.stop_requested() && s_.cache().evaluations() >= max_evaluations_) {
      std::ostringstream os;
      os << "maximum number of evaluations (" << max_evaluations_ << ") reached before the tolerances";
      s_.RequestStop(Status::Make(StatusCode::kNotConverged, os.str()));
    }
    return !s_.stop_requested();
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    z_final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    finalized_ = true;
  }

  bool finalized() const { return finalized_; }
  const Eigen::VectorXd& z_final() const { return z_final_; }
  int iterations() const { return iterations_; }

 private:
  EvaluationSession& s_;
  int max_evaluations_;
  Eigen::VectorXd z_final_;
  bool finalized_ = false;
  int iterations_ = -1;
};

}  // namespace

DriverOutcome IpoptDriver::Run(EvaluationSession& session, const DriverOptions& options) {
  DriverOutcome out;
  // The console journal only when verbose: with print_level 0 Ipopt 3.11 still prints its banner
  // unless told otherwise ("sb"), and nothing at all without a console journal.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(options.verbose);
  app->RethrowNonIpoptException(false);
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  bool set = true;
  set = set && o->SetStringValue("hessian_approximation", "limited-memory");
  set = set && o->SetIntegerValue("print_level", options.verbose ? 5 : 0);
  set = set && o->SetStringValue("sb", "yes");
  set = set && o->SetNumericValue("tol", options.ipopt_tol);
  set = set && o->SetNumericValue("constr_viol_tol", options.ipopt_constr_viol_tol);
  set = set && o->SetNumericValue("acceptable_constr_viol_tol", options.ipopt_constr_viol_tol);
  set = set && o->SetIntegerValue("max_iter", options.max_iterations);
  if (!set) {
    out.status = Status::Make(StatusCode::kFailure, "Ipopt: an option was refused (Ipopt version mismatch?)");
    out.code = "Invalid_Option";
    return out;
  }
  Ipopt::ApplicationReturnStatus st = app->Initialize("");  // "" = no ipopt.opt file from the working directory
  if (st != Ipopt::Solve_Succeeded) {
    out.status = IpoptStatusToStatus(static_cast<int>(st));
    out.code = IpoptStatusName(static_cast<int>(st));
    return out;
  }
  auto* nlp = new HfTnlp(session, options.max_evaluations);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = nlp;  // owns nlp
  st = app->OptimizeTNLP(tnlp);
  out.status = IpoptStatusToStatus(static_cast<int>(st));
  out.code = IpoptStatusName(static_cast<int>(st));
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  out.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : nlp->iterations();
  if (nlp->finalized()) out.z = nlp->z_final();
  return out;
}

std::string IpoptStatusName(int code) {
  switch (code) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
    default: return "Unknown_" + std::to_string(code);
  }
}

Status IpoptStatusToStatus(int code) {
  StatusCode c = StatusCode::kFailure;
  std::string what;
  switch (code) {
    case Ipopt::Solve_Succeeded: c = StatusCode::kOk; what = "converged to the requested tolerance (tol)"; break;
    case Ipopt::Solved_To_Acceptable_Level:
      c = StatusCode::kOk;
      what = "converged to the acceptable level only (acceptable_tol, after acceptable_iter iterations)";
      break;
    case Ipopt::Feasible_Point_Found: c = StatusCode::kOk; what = "feasible point found (square problem)"; break;
    case Ipopt::Infeasible_Problem_Detected:
      c = StatusCode::kFailure;
      what = "converged to a point of local infeasibility: the constraints may be inconsistent";
      break;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      c = StatusCode::kNumericalError;
      what = "search direction became too small (no progress possible; the point may be near optimal)";
      break;
    case Ipopt::Diverging_Iterates:
      c = StatusCode::kNumericalError;
      what = "iterates diverging (unbounded problem?)";
      break;
    case Ipopt::User_Requested_Stop: c = StatusCode::kNotConverged; what = "stopped on request"; break;
    case Ipopt::Maximum_Iterations_Exceeded:
      c = StatusCode::kNotConverged;
      what = "maximum number of iterations (max_iter) exceeded";
      break;
    case Ipopt::Maximum_CpuTime_Exceeded: c = StatusCode::kNotConverged; what = "maximum CPU time exceeded"; break;
    case Ipopt::Restoration_Failed:
      c = StatusCode::kNumericalError;
      what = "restoration phase failed (no feasible, acceptable step found)";
      break;
    case Ipopt::Error_In_Step_Computation:
      c = StatusCode::kNumericalError;
      what = "error in the step computation (singular KKT matrix?)";
      break;
    case Ipopt::Invalid_Number_Detected:
      c = StatusCode::kNumericalError;
      what = "invalid number (NaN or Inf) in the problem functions";
      break;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      c = StatusCode::kInvalidInput;
      what = "not enough degrees of freedom (more equality constraints than free variables?)";
      break;
    case Ipopt::Invalid_Problem_Definition: c = StatusCode::kInvalidInput; what = "invalid problem definition"; break;
    case Ipopt::Invalid_Option: c = StatusCode::kInvalidInput; what = "invalid option"; break;
    case Ipopt::Unrecoverable_Exception: c = StatusCode::kFailure; what = "unrecoverable Ipopt exception"; break;
    case Ipopt::NonIpopt_Exception_Thrown:
      c = StatusCode::kFailure;
      what = "a non-Ipopt exception was thrown inside Ipopt";
      break;
    case Ipopt::Insufficient_Memory: c = StatusCode::kFailure; what = "insufficient memory"; break;
    case Ipopt::Internal_Error: c = StatusCode::kFailure; what = "Ipopt internal error"; break;
    default: c = StatusCode::kFailure; what = "unknown Ipopt return status " + std::to_string(code); break;
  }
  return Status::Make(c, "Ipopt: " + what + " (" + IpoptStatusName(code) + ")");
}

}  // namespace hf

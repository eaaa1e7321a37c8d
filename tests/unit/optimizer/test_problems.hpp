/// \file test_problems.hpp
/// \brief Analytic optimisation test problems with known optima, for the driver tests.
///
/// References:
/// - HS71, HS76: Hock & Schittkowski, "Test Examples for Nonlinear Programming Codes", Lecture
///   Notes in Economics and Mathematical Systems 187, Springer 1981, problems 71 and 76.
///   HS71 x* and f* below were recomputed by solving its KKT system (x1 = 1 at its bound, both
///   constraints active) with mpmath at 40 digits: x* = (1, 4.742999637264417, 3.821149984184874,
///   1.379408293172672), f* = 17.01401728915630, multipliers 0.5522936601 (product >= 25),
///   0.1614685668 (sum of squares = 40; >= 0 in L = f + lambda (sum - 40), so the equality can be
///   replaced by the inequality sum of squares <= 40 with the same optimum, for MMA / CCSAQ).
///   HS76: exact rational optimum x* = (3/11, 23/11, 0, 6/11), f* = -103/22 (constraint 1 active
///   with multiplier 5/11, x3 = 0 at its bound with multiplier 19/11; checked by hand).
/// - Rosenbrock on the disc x^2 + y^2 <= 1 (active constraint): KKT system solved with mpmath at
///   40 digits: x* = (0.7864151541684278, 0.6176983125233935), f* = 0.04567480871950023,
///   multiplier 0.1214965569992884.
/// - Rosenbrock on the disc x^2 + y^2 <= 2: unconstrained optimum (1, 1), f* = 0, on the boundary
///   (constraint active with a zero multiplier).
/// - Rosenbrock in the box [-1.5, 0.5] x [-1.5, 2]: x* = (0.5, 0.25), f* = 0.25 (for x <= 0.5 the
///   best y is x^2 and (1 - x)^2 decreases up to the bound).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "optimizer/core/problem.hpp"
#include "parametrization/core/error.hpp"

namespace hf::test {

/// Message of the hf::InputError thrown by f ("" if none); its key in *key.
template <class F>
std::string InputErrorOf(F&& f, std::string* key = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (key) *key = e.key();
    return e.what();
  }
  return "";
}

/// A Problem from a function. Counts calls.
class FunctionProblem : public Problem {
 public:
  using Fn = std::function<Status(const Eigen::VectorXd& x, bool grad, Evaluation* e)>;
  FunctionProblem(std::vector<DesignVariable> vars, std::vector<std::string> ineq, std::vector<std::string> eq, Fn fn)
      : vars_(std::move(vars)), ineq_(std::move(ineq)), eq_(std::move(eq)), fn_(std::move(fn)) {}
  std::vector<DesignVariable> Variables() const override { return vars_; }
  std::vector<std::string> InequalityNames() const override { return ineq_; }
  std::vector<std::string> EqualityNames() const override { return eq_; }
  Status Evaluate(const Eigen::VectorXd& x, bool grad, Evaluation* e) override {
    ++calls;
    if (grad) ++gradient_calls;
    return fn_(x, grad, e);
  }
  std::vector<DesignVariable>& vars() { return vars_; }
  Fn& fn() { return fn_; }
  int calls = 0, gradient_calls = 0;

 private:
  std::vector<DesignVariable> vars_;
  std::vector<std::string> ineq_, eq_;
  Fn fn_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// HS71: min x1 x4 (x1 + x2 + x3) + x3, s.t. x1 x2 x3 x4 >= 25, sum x_i^2 = 40, 1 <= x_i <= 5,
// x0 = (1, 5, 5, 1).
inline const Eigen::Vector4d kHs71X(1.0, 4.742999637264417, 3.821149984184874, 1.379408293172672);
constexpr double kHs71F = 17.01401728915630;

/// \param equality_as_inequality sum x^2 <= 40 instead of = 40 (same optimum, see above).
inline FunctionProblem Hs71(bool equality_as_inequality = false) {
  std::vector<DesignVariable> v;
  const double x0[4] = {1, 5, 5, 1};
  for (int i = 0; i < 4; ++i) v.push_back({"x" + std::to_string(i + 1), 1.0, 5.0, x0[i], 0.0});
  std::vector<std::string> ineq = {"product"};
  std::vector<std::string> eq;
  if (equality_as_inequality) {
    ineq.push_back("sum_of_squares");
  } else {
    eq.push_back("sum_of_squares");
  }
  return FunctionProblem(v, ineq, eq, [equality_as_inequality](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e->f = x1 * x4 * (x1 + x2 + x3) + x3;
    const double prod = x1 * x2 * x3 * x4;
    e->g[0] = 25.0 - prod;  // >= 25 as g <= 0, in HS's own units (CCSA's accuracy depends on them)
    const double sq = x.squaredNorm() - 40.0;
    if (equality_as_inequality) {
      e->g[1] = sq;
    } else {
      e->h[0] = sq;
    }
    if (grad) {
      e->grad_f << x4 * (2 * x1 + x2 + x3), x1 * x4, x1 * x4 + 1.0, x1 * (x1 + x2 + x3);
      e->jac_g.row(0) << -x2 * x3 * x4, -x1 * x3 * x4, -x1 * x2 * x4, -x1 * x2 * x3;
      if (equality_as_inequality) {
        e->jac_g.row(1) = 2.0 * x.transpose();
      } else {
        e->jac_h.row(0) = 2.0 * x.transpose();
      }
    }
    return Status::Ok();
  });
}

// ---------------------------------------------------------------------------------------------
// HS76: min x1^2 + x2^2/2 + x3^2 + x4^2/2 - x1 x3 + x3 x4 - x1 - 3 x2 + x3 - x4, s.t.
// x1 + 2 x2 + x3 + x4 <= 5, 3 x1 + x2 + 2 x3 - x4 <= 4, x2 + 4 x3 >= 1.5, x >= 0, x0 = 0.5.
inline const Eigen::Vector4d kHs76X(3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0);
constexpr double kHs76F = -103.0 / 22.0;

inline FunctionProblem Hs76(double start = 0.5) {
  std::vector<DesignVariable> v;
  for (int i = 0; i < 4; ++i) v.push_back({"x" + std::to_string(i + 1), 0.0, kInf, start, 0.0});
  return FunctionProblem(v, {"c1", "c2", "c3"}, {}, [](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    const double x1 = x[0], x2 = x[1], x3 = x[2], x4 = x[3];
    e->f = x1 * x1 + 0.5 * x2 * x2 + x3 * x3 + 0.5 * x4 * x4 - x1 * x3 + x3 * x4 - x1 - 3 * x2 + x3 - x4;
    e->g << x1 + 2 * x2 + x3 + x4 - 5.0, 3 * x1 + x2 + 2 * x3 - x4 - 4.0, 1.5 - x2 - 4 * x3;
    if (grad) {
      e->grad_f << 2 * x1 - x3 - 1.0, x2 - 3.0, 2 * x3 - x1 + x4 + 1.0, x4 + x3 - 1.0;
      e->jac_g << 1, 2, 1, 1, 3, 1, 2, -1, 0, -1, -4, 0;
    }
    return Status::Ok();
  });
}

// ---------------------------------------------------------------------------------------------
// Rosenbrock f = (1 - x)^2 + 100 (y - x^2)^2 on the disc x^2 + y^2 <= r2, box [-1.5, 1.5]^2.
inline const Eigen::Vector2d kRosenDisc1X(0.7864151541684278, 0.6176983125233935);
constexpr double kRosenDisc1F = 0.04567480871950023;

inline void RosenbrockValue(const Eigen::VectorXd& x, bool grad, Evaluation* e) {
  const double a = 1.0 - x[0], b = x[1] - x[0] * x[0];
  e->f = a * a + 100.0 * b * b;
  if (grad) e->grad_f << -2.0 * a - 400.0 * x[0] * b, 200.0 * b;
}

inline FunctionProblem RosenbrockDisc(double r2, Eigen::Vector2d start = Eigen::Vector2d(-1.0, 0.5)) {
  std::vector<DesignVariable> v = {{"x", -1.5, 1.5, start[0], 0.0}, {"y", -1.5, 1.5, start[1], 0.0}};
  return FunctionProblem(v, {"disc"}, {}, [r2](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    RosenbrockValue(x, grad, e);
    e->g[0] = x.squaredNorm() - r2;
    if (grad) e->jac_g.row(0) = 2.0 * x.transpose();
    return Status::Ok();
  });
}

/// Rosenbrock in a box [-1.5, 0.5] x [-1.5, 2] (bounds only): x* = (0.5, 0.25), f* = 0.25.
inline FunctionProblem RosenbrockBox() {
  std::vector<DesignVariable> v = {{"x", -1.5, 0.5, -1.2, 0.0}, {"y", -1.5, 2.0, 1.0, 0.0}};
  return FunctionProblem(v, {}, {}, [](const Eigen::VectorXd& x, bool grad, Evaluation* e) {
    RosenbrockValue(x, grad, e);
    return Status::Ok();
  });
}

}  // namespace hf::test

#include "solver/fem/static_solver.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

StaticResult SolveStatic(const SparseMatrix& K, const Eigen::VectorXd& f, const StaticOptions& options) {
  HF_VERIFY(K.rows() == K.cols() && K.rows() == f.size(),
            "SolveStatic: K is " << K.rows() << " x " << K.cols() << ", f has " << f.size() << " entries");
  StaticResult r;
  if (K.rows() == 0) {
    r.status = Status::Make(StatusCode::kInvalidInput, "static solve: no free degrees of freedom");
    return r;
  }
  CholmodLlt llt;
  Status s = llt.Compute(K, options.min_rcond);
  r.rcond = llt.rcond();
  if (!s.ok()) {
    const char* cause =
        " -- the stiffness matrix is not positive definite: the model is probably unclamped or "
        "under-constrained (rigid-body motion left free), or has zero-energy modes (C3D20R strips "
        "one element wide in two directions), or an element is inverted";
    r.status = Status::Make(s.code == StatusCode::kFailure || s.code == StatusCode::kInvalidInput
                                ? s.code
                                : StatusCode::kNotPositiveDefinite,
                            s.message + cause);
    return r;
  }
  r.u = llt.Solve(f);
  const double fn = f.norm();
  r.relative_residual = fn > 0 ? (K.selfadjointView<Eigen::Lower>() * r.u - f).norm() / fn : 0.0;
  if (!r.u.allFinite()) {
    r.status = Status::Make(StatusCode::kNumericalError, "static solve produced NaN/Inf displacements");
  }
  return r;
}

}  // namespace hf

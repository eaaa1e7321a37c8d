#include "solver/bem/dense_lu.hpp"

namespace hf {

bool LuIsRegular(const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) {
  const Eigen::VectorXd u = lu.matrixLU().diagonal().cwiseAbs();
  return u.size() == 0 || (u.allFinite() && u.minCoeff() > 1e-12 * u.maxCoeff());
}

bool DenseLu::Compute(const Eigen::MatrixXd& a) {
  if (pivoting_ == Pivoting::kFull) {
    full_.compute(a);
    return full_.isInvertible();
  }
  partial_.compute(a);
  return LuIsRegular(partial_);
}

}  // namespace hf

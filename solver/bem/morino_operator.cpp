#include "solver/bem/morino_operator.hpp"

#include "solver/bem/eigen_threads.hpp"

namespace hf {

Status FactorMorinoOperator(const Eigen::MatrixXd& dipole, Eigen::PartialPivLU<Eigen::MatrixXd>* lu) {
  ScopedEigenSingleThread one;
  {
    Eigen::MatrixXd a = -dipole;
    a.diagonal().array() += 2 * kPi;
    lu->compute(a);
  }
  if (!LuIsRegular(*lu)) return Status::Make(StatusCode::kSingular, "key-blade matrix 2 pi I - D is singular");
  return Status::Ok();
}

Status MorinoKutta::Factor(const KeyBladeLayout& layout, const Eigen::MatrixXd& c) {
  layout_ = &layout;
  const int ns = layout.strips();
  Eigen::MatrixXd kc(ns, ns);
  for (int m = 0; m < ns; ++m) kc.row(m) = c.row(layout.te_back[m]) - c.row(layout.te_face[m]);
  if (!lu_.Compute(Eigen::MatrixXd::Identity(ns, ns) - kc)) return Status::Make(StatusCode::kSingular, "Morino Kutta system I - K C is singular");
  return Status::Ok();
}

Eigen::VectorXd MorinoKutta::TeDifference(const Eigen::VectorXd& phi) const {
  const int ns = layout_->strips();
  Eigen::VectorXd k(ns);
  for (int m = 0; m < ns; ++m) k[m] = phi[layout_->te_back[m]] - phi[layout_->te_face[m]];
  return k;
}

}  // namespace hf

#include "solver/fem/hht.hpp"

#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

bool HhtOptions::Validate(std::string* why) const {
  std::ostringstream os;
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0)) {
    os << "HhtOptions::alpha = " << alpha << ". Violated: -1/3 <= alpha <= 0 (Hughes' convention)";
  } else if (!(dt > 0.0 && std::isfinite(dt))) {
    os << "HhtOptions::dt = " << dt << ". Violated: dt > 0";
  } else {
    return true;
  }
  if (why) *why = os.str();
  return false;
}

namespace {
SparseMatrix WithDiagonal(const SparseMatrix& A, int n, const Eigen::VectorXd& extra) {
  SparseMatrix out = A.rows() == 0 ? SparseMatrix(n, n) : A;
  HF_VERIFY(out.rows() == n && out.cols() == n, "HHT: matrix is " << out.rows() << " x " << out.cols() << ", expected " << n);
  if (extra.size() > 0) {
    HF_VERIFY(extra.size() == n, "HHT: extra diagonal has " << extra.size() << " entries, expected " << n);
    SparseMatrix D(n, n);
    std::vector<Eigen::Triplet<double, int>> t;
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, extra[i]);
    D.setFromTriplets(t.begin(), t.end());
    out = out + D;
  }
  out.makeCompressed();
  return out;
}
}  // namespace

HhtIntegrator::HhtIntegrator(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                             const HhtOptions& options, const Eigen::VectorXd& m_extra, const Eigen::VectorXd& c_extra)
    : options_(options) {
  const int n = static_cast<int>(K.rows());
  K_ = K;
  K_.makeCompressed();
  M_ = WithDiagonal(M, n, m_extra);
  C_ = WithDiagonal(C, n, c_extra);
  gamma_ = 0.5 - options.alpha;
  beta_ = 0.25 * (1.0 - options.alpha) * (1.0 - options.alpha);
}

Status HhtIntegrator::Init(const Eigen::VectorXd& d0, const Eigen::VectorXd& v0, const Eigen::VectorXd& f0, double t0) {
  initialised_ = false;
  std::string why;
  if (!options_.Validate(&why)) return Status::Make(StatusCode::kInvalidInput, why);
  const int n = static_cast<int>(K_.rows());
  HF_VERIFY(d0.size() == n && v0.size() == n && f0.size() == n, "HHT Init: vectors must have " << n << " entries");
  CholmodLlt mass;
  Status s = mass.Compute(M_, 1e-15);
  if (!s.ok()) return Status::Make(s.code, "HHT: mass matrix (with added mass) not positive definite: " + s.message);
  d_ = d0;
  v_ = v0;
  a_ = mass.Solve(Eigen::VectorXd(f0 - C_ * v0 - K_ * d0));
  t_ = t0;
  const double dt = options_.dt, al = options_.alpha;
  const SparseMatrix keff = SparseMatrix((1.0 / (beta_ * dt * dt)) * M_ + ((1.0 + al) * gamma_ / (beta_ * dt)) * C_ +
                                         (1.0 + al) * K_);
  s = keff_.Compute(keff, 1e-15);
  if (!s.ok()) return Status::Make(s.code, "HHT: effective matrix not positive definite: " + s.message);
  initialised_ = true;
  return Status::Ok();
}

void HhtIntegrator::SetState(const Eigen::VectorXd& d, const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  HF_VERIFY(initialised_, "HHT SetState before a successful Init");
  d_ = d;
  v_ = v;
  a_ = a;
}

void HhtIntegrator::Step(const Eigen::VectorXd& f_alpha) {
  HF_VERIFY(initialised_, "HHT Step before a successful Init");
  const double dt = options_.dt, al = options_.alpha;
  const Eigen::VectorXd d_pred = d_ + dt * v_ + dt * dt * (0.5 - beta_) * a_;
  const Eigen::VectorXd v_pred = v_ + dt * (1.0 - gamma_) * a_;
  const Eigen::VectorXd rhs = f_alpha + al * (C_ * v_) + al * (K_ * d_) -
                              (1.0 + al) * (C_ * (v_pred - (gamma_ / (beta_ * dt)) * d_pred)) +
                              (1.0 / (beta_ * dt * dt)) * (M_ * d_pred);
  const Eigen::VectorXd d_new = keff_.Solve(rhs);
  a_ = (d_new - d_pred) / (beta_ * dt * dt);
  v_ = v_pred + gamma_ * dt * a_;
  d_ = d_new;
  t_ += dt;
}

void HhtIntegrator::Run(const std::function<Eigen::VectorXd(double)>& force, double t_final,
                        const std::function<void(double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                                 const Eigen::VectorXd&)>& observer) {
  const double dt = options_.dt;
  while (t_ < t_final - 0.5 * dt) {
    Step(force(t_ + (1.0 + options_.alpha) * dt));
    if (observer) observer(t_, d_, v_, a_);
  }
}

double HhtIntegrator::Energy() const { return 0.5 * v_.dot(M_ * v_) + 0.5 * d_.dot(K_ * d_); }

}  // namespace hf

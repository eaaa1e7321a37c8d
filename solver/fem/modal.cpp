#include "solver/fem/modal.hpp"

#include <Eigen/Geometry>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <vector>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

// Symmetric matrix held as its lower triangle (CSC) without explicit zeros: the mat-vec reads each
// stored entry once (the Assembler's consistent mass stores the zero off-diagonal entries of its
// 3 x 3 node blocks, two thirds of its pattern).
class SymLower {
 public:
  explicit SymLower(const SparseMatrix& A) : n_(static_cast<int>(A.cols())) {
    outer_.resize(static_cast<std::size_t>(n_) + 1);
    outer_[0] = 0;
    for (int j = 0; j < n_; ++j) {
      for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
        if (it.row() < j || it.value() == 0.0) continue;
        if (it.row() == j) {
          diag_.resize(static_cast<std::size_t>(n_), 0.0);
          diag_[j] += it.value();
        } else {
          inner_.push_back(static_cast<int>(it.row()));
          value_.push_back(it.value());
        }
      }
      outer_[j + 1] = static_cast<int>(inner_.size());
    }
    diag_.resize(static_cast<std::size_t>(n_), 0.0);
  }
  // y = A x.
  void Apply(const double* x, double* y) const {
    for (int j = 0; j < n_; ++j) y[j] = diag_[j] * x[j];
    for (int j = 0; j < n_; ++j) {
      const double xj = x[j];
      double acc = 0.0;
      for (int p = outer_[j]; p < outer_[j + 1]; ++p) {
        const int i = inner_[p];
        y[i] += value_[p] * xj;
        acc += value_[p] * x[i];
      }
      y[j] += acc;
    }
  }
  // Y^T = A X^T for k vectors held as the columns of Xt (k x n).
  Eigen::MatrixXd ApplyTransposed(const Eigen::MatrixXd& Xt) const {
    Eigen::MatrixXd Yt(Xt.rows(), n_);
    for (int j = 0; j < n_; ++j) Yt.col(j) = diag_[j] * Xt.col(j);
    for (int j = 0; j < n_; ++j) {
      for (int p = outer_[j]; p < outer_[j + 1]; ++p) {
        const int i = inner_[p];
        Yt.col(i) += value_[p] * Xt.col(j);
        Yt.col(j) += value_[p] * Xt.col(i);
      }
    }
    return Yt;
  }

 private:
  int n_;
  std::vector<int> outer_, inner_;
  std::vector<double> value_, diag_;
};

// Y^T = A X^T for a symmetric A in full storage (column j of A is row j): one pass over A.
Eigen::MatrixXd FullSymApplyTransposed(const SparseMatrix& A, const Eigen::MatrixXd& Xt) {
  Eigen::MatrixXd Yt = Eigen::MatrixXd::Zero(Xt.rows(), A.cols());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    auto yj = Yt.col(j);
    for (int p = outer[j]; p < outer[j + 1]; ++p) yj += value[p] * Xt.col(inner[p]);
  }
  return Yt;
}

// Lower triangle of K - sigma M (both compressed, same size), merging the two patterns.
SparseMatrix LowerShifted(const SparseMatrix& K, const SparseMatrix& M, double sigma) {
  if (!K.isCompressed() || !M.isCompressed()) {
    SparseMatrix A = SparseMatrix(K - sigma * M).triangularView<Eigen::Lower>();
    A.makeCompressed();
    return A;
  }
  const int n = static_cast<int>(K.cols());
  SparseMatrix A(n, n);
  const bool same = K.nonZeros() == M.nonZeros() &&
                    std::equal(K.outerIndexPtr(), K.outerIndexPtr() + n + 1, M.outerIndexPtr()) &&
                    std::equal(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros(), M.innerIndexPtr());
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner;
  std::vector<double> value;
  inner.reserve(static_cast<std::size_t>(K.nonZeros() / 2 + n));
  value.reserve(inner.capacity());
  const int *kp = K.outerIndexPtr(), *ki = K.innerIndexPtr(), *mp = M.outerIndexPtr(), *mi = M.innerIndexPtr();
  const double *kv = K.valuePtr(), *mv = M.valuePtr();
  for (int j = 0; j < n; ++j) {
    int a = kp[j], b = mp[j];
    const int ae = kp[j + 1], be = mp[j + 1];
    while (a < ae && ki[a] < j) ++a;
    while (b < be && mi[b] < j) ++b;
    if (same) {
      for (; a < ae; ++a, ++b) {
        inner.push_back(ki[a]);
        value.push_back(kv[a] - sigma * mv[b]);
      }
    } else {
      while (a < ae || b < be) {
        const int ra = a < ae ? ki[a] : n, rb = b < be ? mi[b] : n;
        const int r = std::min(ra, rb);
        double v = 0.0;
        if (ra == r) v += kv[a++];
        if (rb == r) v -= sigma * mv[b++];
        inner.push_back(r);
        value.push_back(v);
      }
    }
    outer[j + 1] = static_cast<int>(inner.size());
  }
  A.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), A.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), A.innerIndexPtr());
  std::copy(value.begin(), value.end(), A.valuePtr());
  return A;
}

// Spectra operator of the standard-form problem: with P (K - sigma M) P^T = L L^T and
// phi = L^T P psi, K psi = lambda M psi becomes C phi = mu phi, C = L^{-1} P M P^T L^{-T},
// mu = 1 / (lambda - sigma). Same Krylov space as Spectra's shift-invert (K - sigma M)^{-1} M, but the
// Lanczos vectors are orthonormal in the Euclidean product, so Spectra's B-inner products (several M
// mat-vecs per Lanczos step) disappear: one back solve, one M mat-vec and one forward solve per step.
class StandardFormOp {
 public:
  using Scalar = double;
  StandardFormOp(const CholmodLlt& llt, const SymLower& M, Eigen::Index n) : llt_(llt), M_(M), t_(n), u_(n) {}
  Eigen::Index rows() const { return t_.size(); }
  Eigen::Index cols() const { return t_.size(); }
  void perform_op(const Scalar* x_in, Scalar* y_out) const {
    llt_.BackSolve(x_in, t_.data());
    M_.Apply(t_.data(), u_.data());
    llt_.ForwardSolve(u_.data(), y_out);
  }

 private:
  const CholmodLlt& llt_;
  const SymLower& M_;
  mutable Eigen::VectorXd t_, u_;
};

int DefaultNcv(int nev, int n) { return std::min(n, std::max(2 * nev + 1, nev + 20)); }

}  // namespace

CholmodShiftInvertOp::CholmodShiftInvertOp(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {
  HF_VERIFY(K.rows() == K.cols() && M.rows() == M.cols() && K.rows() == M.rows(),
            "shift-invert operator: K is " << K.rows() << " x " << K.cols() << ", M is " << M.rows() << " x " << M.cols());
}

Status CholmodShiftInvertOp::Factor(double sigma) {
  if (have_shift_ && sigma == sigma_ && status_.ok()) return status_;
  // Lower triangle of K - sigma M on the union pattern also for sigma = 0 (explicit zeros are
  // stored), so one symbolic analysis serves every shift.
  A_ = LowerShifted(K_, M_, sigma);
  if (!analysed_) {
    status_ = llt_.Analyze(A_);
    if (!status_.ok()) return status_;
    analysed_ = true;
  }
  status_ = llt_.Factorize(A_, 1e-15);
  sigma_ = sigma;
  have_shift_ = true;
  if (!status_.ok()) {
    std::ostringstream os;
    os << "K - sigma M (sigma = " << sigma << ") is not positive definite: " << status_.message
       << " -- the model is probably unclamped or under-constrained, or the shift is not below the "
          "lowest eigenvalue";
    status_ = Status::Make(StatusCode::kNotPositiveDefinite, os.str());
  }
  return status_;
}

void CholmodShiftInvertOp::set_shift(const Scalar& sigma) { Factor(sigma); }

void CholmodShiftInvertOp::perform_op(const Scalar* x_in, Scalar* y_out) const {
  if (!status_.ok() || !llt_.factorized()) {
    std::fill(y_out, y_out + K_.rows(), std::numeric_limits<double>::quiet_NaN());
    return;
  }
  llt_.Solve(x_in, y_out);
}

namespace {
/// The reference path: Spectra's generalised shift-and-invert solver with CholmodShiftInvertOp.
ModalResult SolveModalGeneralized(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& options,
                                  int nev, int ncv) {
  ModalResult r;
  const int n = static_cast<int>(K.rows());
  CholmodShiftInvertOp op(K, M);
  const Status fs = op.Factor(options.shift);
  if (!fs.ok()) {
    r.status = fs;
    return r;
  }
  Spectra::SparseSymMatProd<double> bop(M);
  Spectra::SymGEigsShiftSolver<CholmodShiftInvertOp, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      geigs(op, bop, nev, ncv, options.shift);
  geigs.init();
  const Eigen::Index nconv = geigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                                           Spectra::SortRule::SmallestAlge);
  r.iterations = static_cast<int>(geigs.num_iterations());
  r.operations = static_cast<int>(geigs.num_operations());
  if (geigs.info() != Spectra::CompInfo::Successful || nconv < nev) {
    std::ostringstream os;
    os << "modal: Spectra did not converge (" << nconv << " of " << nev << " modes after " << r.iterations
       << " restarts); increase ncv or max_iterations";
    r.status = Status::Make(StatusCode::kNotConverged, os.str());
    return r;
  }
  const Eigen::VectorXd lambda = geigs.eigenvalues();
  const Eigen::MatrixXd vecs = geigs.eigenvectors();
  std::vector<int> order(static_cast<std::size_t>(lambda.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
  r.eigenvalues.resize(nev);
  r.modes.resize(n, nev);
  r.residuals.resize(nev);
  r.frequencies_hz.resize(nev);
  for (int k = 0; k < nev; ++k) {
    Eigen::VectorXd psi = vecs.col(order[k]);
    psi /= std::sqrt(psi.dot(M * psi));  // explicit mass normalisation psi^T M psi = 1
    r.modes.col(k) = psi;
    r.eigenvalues[k] = lambda[order[k]];
    const Eigen::VectorXd kx = K * psi;
    r.residuals[k] = (kx - r.eigenvalues[k] * (M * psi)).norm() / kx.norm();
    r.frequencies_hz[k] = std::sqrt(std::max(0.0, r.eigenvalues[k])) / (2.0 * std::numbers::pi);
  }
  if (!r.modes.allFinite()) r.status = Status::Make(StatusCode::kNumericalError, "modal: NaN/Inf in the modes");
  return r;
}
}  // namespace

ModalResult SolveModal(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& options) {
  ModalResult r;
  HF_VERIFY(K.rows() == K.cols() && M.rows() == M.cols() && K.rows() == M.rows(),
            "modal: K is " << K.rows() << " x " << K.cols() << ", M is " << M.rows() << " x " << M.cols());
  if (!K.isCompressed() || !M.isCompressed()) {
    SparseMatrix kc = K, mc = M;
    kc.makeCompressed();
    mc.makeCompressed();
    return SolveModal(kc, mc, options);
  }
  const int n = static_cast<int>(K.rows());
  const int nev = options.num_modes;
  if (nev < 1 || nev >= n) {
    r.status = Status::Make(StatusCode::kInvalidInput, "modal: num_modes = " + std::to_string(nev) +
                                                           " must satisfy 1 <= num_modes < n = " + std::to_string(n));
    return r;
  }
  const int ncv = options.ncv > 0 ? std::min(options.ncv, n) : DefaultNcv(nev, n);
  if (ncv <= nev) {
    r.status = Status::Make(StatusCode::kInvalidInput, "modal: ncv must satisfy num_modes < ncv <= n");
    return r;
  }
  if (options.method == ModalMethod::kGeneralizedShiftInvert) return SolveModalGeneralized(K, M, options, nev, ncv);
  const double sigma = options.shift;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const Clock::time_point t0 = Clock::now();
  // Factor K - sigma M (only its lower triangle is read; sigma = 0 factors K in place).
  CholmodLlt llt;
  {
    const SparseMatrix shifted = sigma == 0.0 ? SparseMatrix() : LowerShifted(K, M, sigma);
    const SparseMatrix& A = sigma == 0.0 ? K : shifted;
    Status fs = llt.Analyze(A);
    r.timings.analyse_s = seconds(t0, Clock::now());
    if (fs.ok()) fs = llt.Factorize(A, 1e-15);
    r.timings.factor_nonzeros = llt.factor_nonzeros();
    r.timings.factor_flops = llt.factor_flops();
    r.timings.factor_s = seconds(t0, Clock::now());
    if (!fs.ok()) {
      std::ostringstream os;
      os << "K - sigma M (sigma = " << sigma << ") is not positive definite: " << fs.message
         << " -- the model is probably unclamped or under-constrained, or the shift is not below the "
            "lowest eigenvalue";
      r.status = Status::Make(StatusCode::kNotPositiveDefinite, os.str());
      return r;
    }
  }
  const Clock::time_point t1 = Clock::now();
  const SymLower Ms(M);
  StandardFormOp op(llt, Ms, n);
  Spectra::SymEigsSolver<StandardFormOp> eigs(op, nev, ncv);
  eigs.init();
  const Eigen::Index nconv = eigs.compute(Spectra::SortRule::LargestAlge, options.max_iterations, options.tolerance,
                                          Spectra::SortRule::LargestAlge);
  r.iterations = static_cast<int>(eigs.num_iterations());
  r.operations = static_cast<int>(eigs.num_operations());
  const Clock::time_point t2 = Clock::now();
  r.timings.eigen_s = seconds(t1, t2);
  if (eigs.info() != Spectra::CompInfo::Successful || nconv < nev) {
    std::ostringstream os;
    os << "modal: Spectra did not converge (" << nconv << " of " << nev << " modes after " << r.iterations
       << " restarts, info " << static_cast<int>(eigs.info()) << "); increase ncv or max_iterations";
    r.status = Status::Make(StatusCode::kNotConverged, os.str());
    return r;
  }
  const Eigen::VectorXd mu = eigs.eigenvalues();
  // psi = P^T L^-T phi (one multi-column back solve); then explicit mass normalisation.
  const Eigen::MatrixXd psi_all = llt.BackSolve(eigs.eigenvectors());
  std::vector<int> order(static_cast<std::size_t>(mu.size()));
  std::iota(order.begin(), order.end(), 0);
  // lambda = sigma + 1 / mu ascending <=> mu descending (mu > 0: K - sigma M and M are SPD).
  std::sort(order.begin(), order.end(), [&](int a, int b) { return mu[a] > mu[b]; });
  r.eigenvalues.resize(nev);
  r.modes.resize(n, nev);
  r.residuals.resize(nev);
  r.frequencies_hz.resize(nev);
  for (int k = 0; k < nev; ++k) {
    r.modes.col(k) = psi_all.col(order[k]);
    r.eigenvalues[k] = sigma + 1.0 / mu[order[k]];
  }
  // Block products K Psi and M Psi (one pass over each matrix) for normalisation and residuals.
  Eigen::MatrixXd pt = r.modes.transpose();
  Eigen::MatrixXd mpt = Ms.ApplyTransposed(pt);
  for (int k = 0; k < nev; ++k) {
    const double s = 1.0 / std::sqrt(pt.row(k).dot(mpt.row(k)));  // psi^T M psi = 1
    pt.row(k) *= s;
    mpt.row(k) *= s;
  }
  r.modes = pt.transpose();
  const Eigen::MatrixXd kpt = FullSymApplyTransposed(K, pt);  // K in full storage (Assembler)
  for (int k = 0; k < nev; ++k) {
    r.residuals[k] = (kpt.row(k) - r.eigenvalues[k] * mpt.row(k)).norm() / kpt.row(k).norm();
    r.frequencies_hz[k] = std::sqrt(std::max(0.0, r.eigenvalues[k])) / (2.0 * std::numbers::pi);
  }
  r.timings.postprocess_s = seconds(t2, Clock::now());
  if (!r.modes.allFinite()) {
    r.status = Status::Make(StatusCode::kNumericalError, "modal: NaN/Inf in the modes");
  }
  return r;
}

Eigen::MatrixXd Mac(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  HF_VERIFY(A.rows() == B.rows(), "MAC: mode sets have " << A.rows() << " and " << B.rows() << " DOFs");
  Eigen::MatrixXd mac(A.cols(), B.cols());
  for (int i = 0; i < A.cols(); ++i)
    for (int j = 0; j < B.cols(); ++j) {
      const double ab = A.col(i).dot(B.col(j));
      mac(i, j) = ab * ab / (A.col(i).squaredNorm() * B.col(j).squaredNorm());
    }
  return mac;
}

std::string ToString(ModeType t) {
  switch (t) {
    case ModeType::kBending: return "bending";
    case ModeType::kTorsion: return "torsion";
    case ModeType::kEdgewise: return "edgewise";
    case ModeType::kAxial: return "axial";
  }
  return "?";
}

ModeType ClassifyMode(const SolidMesh& mesh, const Eigen::VectorXd& u_full, const Eigen::Vector3d& span_axis,
                      const Eigen::Vector3d& thickness_axis, ModeShapeShares* shares) {
  const int nn = static_cast<int>(mesh.nodes.size());
  HF_VERIFY(u_full.size() == 3 * nn, "ClassifyMode: displacement must have 3 n_nodes entries");
  const Eigen::Vector3d es = span_axis.normalized();
  const Eigen::Vector3d et = (thickness_axis - thickness_axis.dot(es) * es).normalized();
  const Eigen::Vector3d ec = es.cross(et);
  constexpr int kBins = 20;
  double smin = 1e300, smax = -1e300;
  for (const Vec3& x : mesh.nodes) {
    smin = std::min(smin, x.dot(es));
    smax = std::max(smax, x.dot(es));
  }
  const double ds = std::max(smax - smin, 1e-300) / kBins;
  std::vector<std::vector<int>> bins(kBins);
  for (int a = 0; a < nn; ++a)
    bins[std::min(kBins - 1, static_cast<int>((mesh.nodes[a].dot(es) - smin) / ds))].push_back(a);
  ModeShapeShares s;
  for (const auto& bin : bins) {
    if (bin.empty()) continue;
    double cm = 0, wm = 0;
    for (int a : bin) {
      cm += mesh.nodes[a].dot(ec);
      wm += u_full.segment<3>(3 * a).dot(et);
    }
    cm /= bin.size();
    wm /= bin.size();
    double scc = 0, scw = 0;
    for (int a : bin) {
      const double c = mesh.nodes[a].dot(ec) - cm;
      scc += c * c;
      scw += c * (u_full.segment<3>(3 * a).dot(et) - wm);
    }
    const double theta = scc > 0 ? scw / scc : 0.0;
    for (int a : bin) {
      const Eigen::Vector3d u = u_full.segment<3>(3 * a);
      const double c = mesh.nodes[a].dot(ec) - cm;
      s.bending += wm * wm;
      s.torsion += theta * theta * c * c;
      s.edgewise += u.dot(ec) * u.dot(ec);
      s.axial += u.dot(es) * u.dot(es);
    }
  }
  if (shares) *shares = s;
  const double best = std::max({s.bending, s.torsion, s.edgewise, s.axial});
  if (best == s.bending) return ModeType::kBending;
  if (best == s.torsion) return ModeType::kTorsion;
  if (best == s.edgewise) return ModeType::kEdgewise;
  return ModeType::kAxial;
}

}  // namespace hf

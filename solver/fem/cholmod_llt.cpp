#include "solver/fem/cholmod_llt.hpp"

#include <cholmod.h>

#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

struct CholmodLlt::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  // Reusable solve workspace (cholmod_solve2); mutable because Solve() is logically const.
  mutable cholmod_dense* x = nullptr;
  mutable cholmod_dense* y = nullptr;
  mutable cholmod_dense* e = nullptr;
  mutable cholmod_dense b_view{};
  bool numeric = false;

  Impl() {
    cholmod_start(&common);
    common.print = 0;  // silent: statuses are translated below
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    if (x) cholmod_free_dense(&x, &common);
    if (y) cholmod_free_dense(&y, &common);
    if (e) cholmod_free_dense(&e, &common);
    cholmod_finish(&common);
  }
};

namespace {

// Non-owning CHOLMOD view of the lower triangle of a compressed Eigen matrix.
cholmod_sparse View(const SparseMatrix& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.nz = nullptr;
  s.z = nullptr;
  s.stype = -1;  // symmetric, lower triangle used
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

Status Translate(int status, const char* what) {
  std::ostringstream os;
  os << "CHOLMOD " << what << ": ";
  switch (status) {
    case CHOLMOD_OK: return Status::Ok();
    case CHOLMOD_NOT_POSDEF:
      os << "matrix not positive definite";
      return Status::Make(StatusCode::kNotPositiveDefinite, os.str());
    case CHOLMOD_DSMALL:
      os << "diagonal of the factor tiny (numerically singular)";
      return Status::Make(StatusCode::kSingular, os.str());
    case CHOLMOD_OUT_OF_MEMORY:
      os << "out of memory";
      return Status::Make(StatusCode::kFailure, os.str());
    case CHOLMOD_TOO_LARGE:
      os << "integer overflow (problem too large)";
      return Status::Make(StatusCode::kFailure, os.str());
    case CHOLMOD_INVALID:
      os << "invalid input";
      return Status::Make(StatusCode::kInvalidInput, os.str());
    case CHOLMOD_NOT_INSTALLED:
      os << "method not installed";
      return Status::Make(StatusCode::kFailure, os.str());
    default:
      os << "unknown status code " << status;
      return Status::Make(StatusCode::kFailure, os.str());
  }
}

}  // namespace

CholmodLlt::CholmodLlt() : impl_(std::make_unique<Impl>()) {}
CholmodLlt::~CholmodLlt() = default;
CholmodLlt::CholmodLlt(CholmodLlt&&) noexcept = default;
CholmodLlt& CholmodLlt::operator=(CholmodLlt&&) noexcept = default;

Status CholmodLlt::Analyze(const SparseMatrix& A) {
  HF_VERIFY(A.rows() == A.cols(), "CholmodLlt: matrix must be square, got " << A.rows() << " x " << A.cols());
  HF_VERIFY(A.isCompressed(), "CholmodLlt: matrix must be compressed");
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  impl_->numeric = false;
  n_ = static_cast<int>(A.rows());
  cholmod_sparse s = View(A);
  impl_->common.status = CHOLMOD_OK;
  impl_->factor = cholmod_analyze(&s, &impl_->common);
  if (!impl_->factor) {
    Status st = Translate(impl_->common.status, "analyze");
    return st.ok() ? Status::Make(StatusCode::kFailure, "CHOLMOD analyze failed") : st;
  }
  return Status::Ok();
}

Status CholmodLlt::Factorize(const SparseMatrix& A, double min_rcond) {
  if (!impl_->factor || A.rows() != n_) {
    Status s = Analyze(A);
    if (!s.ok()) return s;
  }
  HF_VERIFY(A.isCompressed(), "CholmodLlt: matrix must be compressed");
  cholmod_sparse s = View(A);
  impl_->common.status = CHOLMOD_OK;
  impl_->numeric = false;
  cholmod_factorize(&s, impl_->factor, &impl_->common);
  const int status = impl_->common.status;
  if (status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < impl_->factor->n) {
    std::ostringstream os;
    os << "CHOLMOD factorize: matrix not positive definite (non-positive pivot at column "
       << impl_->factor->minor << " of " << impl_->factor->n << ")";
    return Status::Make(StatusCode::kNotPositiveDefinite, os.str());
  }
  if (status != CHOLMOD_OK && status != CHOLMOD_DSMALL) return Translate(status, "factorize");
  rcond_ = cholmod_rcond(impl_->factor, &impl_->common);
  if (!(rcond_ >= min_rcond)) {
    std::ostringstream os;
    os << "CHOLMOD factorize: numerically singular matrix (min/max diag(L) = " << rcond_ << " < "
       << min_rcond << ")";
    return Status::Make(StatusCode::kSingular, os.str());
  }
  impl_->numeric = true;
  return Status::Ok();
}

bool CholmodLlt::factorized() const { return impl_->numeric; }

void CholmodLlt::Solve(const double* b, double* x) const {
  HF_VERIFY(impl_->numeric, "CholmodLlt::Solve called without a successful factorisation");
  cholmod_dense& bv = impl_->b_view;
  bv.nrow = static_cast<size_t>(n_);
  bv.ncol = 1;
  bv.nzmax = static_cast<size_t>(n_);
  bv.d = static_cast<size_t>(n_);
  bv.x = const_cast<double*>(b);
  bv.z = nullptr;
  bv.xtype = CHOLMOD_REAL;
  bv.dtype = CHOLMOD_DOUBLE;
  cholmod_common* c = &impl_->common;
  const int ok = cholmod_solve2(CHOLMOD_A, impl_->factor, &bv, nullptr, &impl_->x, nullptr, &impl_->y,
                                &impl_->e, c);
  HF_VERIFY(ok, "CHOLMOD solve failed (status " << c->status << ")");
  const double* xs = static_cast<const double*>(impl_->x->x);
  std::copy(xs, xs + n_, x);
}

Eigen::VectorXd CholmodLlt::Solve(const Eigen::VectorXd& b) const {
  HF_VERIFY(b.size() == n_, "CholmodLlt::Solve: rhs size " << b.size() << " != " << n_);
  Eigen::VectorXd x(n_);
  Solve(b.data(), x.data());
  return x;
}

}  // namespace hf

#include "solver/fem/cholmod_llt.hpp"

#include <dlfcn.h>
#include <malloc.h>
#include <sys/mman.h>

#include <cstring>

#include <algorithm>
#include <cstdlib>

#include <cholmod.h>
#include <omp.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {
/// Pins the BLAS used by CHOLMOD's supernodal factorisation to HF_BLAS_THREADS threads (default 1).
/// Measured on this project's 2-core machines: a multithreaded OpenBLAS inside CHOLMOD made the
/// 15k-DOF factorisation 10-20x slower than one thread. The setter is looked up at run time, so a
/// reference BLAS (which has none) works unchanged. Runs once per process.
/// CHOLMOD's allocations of 4 MiB and more (the factor and its supernodal workspace) are placed
/// on transparent huge pages where the kernel offers them (madvise mode): measured on a 15k-DOF
/// blade, minor page faults fell from 27,800 to 5,000 and the modal solve by about 15 %.
constexpr std::size_t kHugeThreshold = std::size_t(4) << 20;
constexpr std::size_t kHugeAlign = std::size_t(2) << 20;
void* HugeMalloc(std::size_t n) {
  if (n < kHugeThreshold) return std::malloc(n);
  void* p = nullptr;
  if (::posix_memalign(&p, kHugeAlign, n) != 0) return nullptr;
  ::madvise(p, n, MADV_HUGEPAGE);  // advice only: ignored where THP is off
  return p;
}
void* HugeCalloc(std::size_t count, std::size_t size) {
  if (size != 0 && count > std::size_t(-1) / size) return nullptr;
  const std::size_t n = count * size;
  if (n < kHugeThreshold) return std::calloc(count, size);
  void* p = HugeMalloc(n);
  if (p) std::memset(p, 0, n);
  return p;
}
void* HugeRealloc(void* old, std::size_t n) {
  if (!old) return HugeMalloc(n);
  const std::size_t had = ::malloc_usable_size(old);
  if (n < kHugeThreshold && had < kHugeThreshold) return std::realloc(old, n);
  void* p = HugeMalloc(n);
  if (!p) return nullptr;  // old block stays valid, as realloc promises
  std::memcpy(p, old, std::min(had, n));
  std::free(old);
  return p;
}

int BlasThreads() {
  static const int n = [] {
    const char* env = std::getenv("HF_BLAS_THREADS");
    return env ? std::max(1, std::atoi(env)) : 1;
  }();
  return n;
}

void PinBlasThreads() {
  static const bool done = [] {
    using SetThreads = void (*)(int);
    // OpenBLAS built on OpenMP (Debian's libopenblas0-openmp) implements the setter with
    // omp_set_num_threads: it would leave the whole process on one OpenMP thread (measured: every
    // parallel loop after the first factorisation ran serially). Keep the process's setting.
    const int omp = omp_get_max_threads();
    if (auto* f = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(BlasThreads());
    omp_set_num_threads(omp);
    return true;
  }();
  (void)done;
}

/// The OpenMP build of OpenBLAS takes its thread count from the calling thread's OpenMP setting at
/// every call: within a CHOLMOD call that setting is HF_BLAS_THREADS, restored afterwards (the
/// setting belongs to the calling thread only, other threads are not affected).
class BlasThreadScope {
 public:
  BlasThreadScope() : saved_(omp_get_max_threads()) {
    if (saved_ != BlasThreads()) omp_set_num_threads(BlasThreads());
  }
  ~BlasThreadScope() {
    if (saved_ != BlasThreads()) omp_set_num_threads(saved_);
  }
  BlasThreadScope(const BlasThreadScope&) = delete;
  BlasThreadScope& operator=(const BlasThreadScope&) = delete;

 private:
  int saved_;
};
}  // namespace

struct CholmodLlt::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  // Reusable solve workspace (cholmod_solve2), reached through the const CholmodLlt's pointer.
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  cholmod_dense b_view{};
  std::vector<double> work;  // permuted right-hand side of ForwardSolve
  bool numeric = false;
  double lnz = 0.0, flops = 0.0;

  explicit Impl(CholmodOrdering ordering) {
    PinBlasThreads();
    SuiteSparse_config.malloc_func = HugeMalloc;  // process-wide; set before any CHOLMOD allocation
    SuiteSparse_config.calloc_func = HugeCalloc;
    SuiteSparse_config.realloc_func = HugeRealloc;
    SuiteSparse_config.free_func = std::free;
    cholmod_start(&common);
    common.print = 0;  // silent: statuses are translated below
    common.error_handler = nullptr;
    // Always L L^T (a simplicial factor would otherwise be L D L^T): the half solves need it.
    common.final_ll = 1;
    switch (ordering) {
      case CholmodOrdering::kCholmodDefault: break;  // AMD, then METIS/NESDIS if AMD fills badly
      case CholmodOrdering::kAmd: Single(CHOLMOD_AMD); break;
      case CholmodOrdering::kMetis: Single(CHOLMOD_METIS); break;
      case CholmodOrdering::kNesdis: Single(CHOLMOD_NESDIS); break;
      case CholmodOrdering::kNatural: Single(CHOLMOD_NATURAL); break;
    }
  }
  void Single(int method) {
    common.nmethods = 1;
    common.method[0].ordering = method;
    common.postorder = 1;
  }
  // Dense n x k view of caller memory.
  static cholmod_dense DenseView(const double* data, size_t n, size_t k) {
    cholmod_dense v{};
    v.nrow = n;
    v.ncol = k;
    v.nzmax = n * k;
    v.d = n;
    v.x = const_cast<double*>(data);
    v.z = nullptr;
    v.xtype = CHOLMOD_REAL;
    v.dtype = CHOLMOD_DOUBLE;
    return v;
  }
  // x = A^-1 b, L^-1 b or L^-T b (sys) into the reusable workspace; returns the solution.
  const double* Solve2(int sys, const double* b) {
    b_view = DenseView(b, factor->n, 1);
    cholmod_common* c = &common;
    const BlasThreadScope blas;
    const int ok = cholmod_solve2(sys, factor, &b_view, nullptr, &x, nullptr, &y, &e, c);
    HF_VERIFY(ok, "CHOLMOD solve failed (status " << c->status << ")");
    return static_cast<const double*>(x->x);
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

CholmodLlt::CholmodLlt() : CholmodLlt(CholmodOrdering::kAmd) {}
CholmodLlt::CholmodLlt(CholmodOrdering ordering) : impl_(std::make_unique<Impl>(ordering)) {}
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
  impl_->lnz = impl_->common.lnz;
  impl_->flops = impl_->common.fl;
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
  const BlasThreadScope blas;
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
    os << "CHOLMOD factorize: numerically singular matrix ((min/max diag(L))^2 = " << rcond_ << " < "
       << min_rcond << ")";
    return Status::Make(StatusCode::kSingular, os.str());
  }
  impl_->numeric = true;
  return Status::Ok();
}

bool CholmodLlt::factorized() const { return impl_->numeric; }

void CholmodLlt::Solve(const double* b, double* x) const {
  HF_VERIFY(impl_->numeric, "CholmodLlt::Solve called without a successful factorisation");
  const double* xs = impl_->Solve2(CHOLMOD_A, b);
  std::copy(xs, xs + n_, x);
}

void CholmodLlt::ForwardSolve(const double* x, double* y) const {
  HF_VERIFY(impl_->numeric, "CholmodLlt::ForwardSolve called without a successful factorisation");
  const int* perm = static_cast<const int*>(impl_->factor->Perm);
  std::vector<double>& w = impl_->work;
  w.resize(static_cast<std::size_t>(n_));
  for (int k = 0; k < n_; ++k) w[k] = x[perm[k]];  // w = P x
  const double* s = impl_->Solve2(CHOLMOD_L, w.data());
  std::copy(s, s + n_, y);
}

void CholmodLlt::BackSolve(const double* x, double* y) const {
  HF_VERIFY(impl_->numeric, "CholmodLlt::BackSolve called without a successful factorisation");
  const int* perm = static_cast<const int*>(impl_->factor->Perm);
  const double* s = impl_->Solve2(CHOLMOD_Lt, x);
  for (int k = 0; k < n_; ++k) y[perm[k]] = s[k];  // y = P^T s
}

Eigen::MatrixXd CholmodLlt::BackSolve(const Eigen::MatrixXd& X) const {
  HF_VERIFY(impl_->numeric, "CholmodLlt::BackSolve called without a successful factorisation");
  HF_VERIFY(X.rows() == n_, "CholmodLlt::BackSolve: " << X.rows() << " rows != " << n_);
  const std::size_t k = static_cast<std::size_t>(X.cols());
  Eigen::MatrixXd out(n_, X.cols());
  if (k == 0) return out;
  cholmod_dense b = Impl::DenseView(X.data(), static_cast<std::size_t>(n_), k);
  cholmod_dense *xs = nullptr, *ys = nullptr, *es = nullptr;
  cholmod_common* c = &impl_->common;
  int ok = 0;
  {
    const BlasThreadScope blas;
    ok = cholmod_solve2(CHOLMOD_Lt, impl_->factor, &b, nullptr, &xs, nullptr, &ys, &es, c);
  }
  if (ok) {
    const int* perm = static_cast<const int*>(impl_->factor->Perm);
    const double* s = static_cast<const double*>(xs->x);
    for (std::size_t j = 0; j < k; ++j)
      for (int i = 0; i < n_; ++i) out(perm[i], static_cast<Eigen::Index>(j)) = s[j * n_ + i];
  }
  cholmod_free_dense(&xs, c);
  cholmod_free_dense(&ys, c);
  cholmod_free_dense(&es, c);
  HF_VERIFY(ok, "CHOLMOD solve failed (status " << c->status << ")");
  return out;
}

double CholmodLlt::factor_nonzeros() const { return impl_->lnz; }
double CholmodLlt::factor_flops() const { return impl_->flops; }

Eigen::VectorXd CholmodLlt::Solve(const Eigen::VectorXd& b) const {
  HF_VERIFY(b.size() == n_, "CholmodLlt::Solve: rhs size " << b.size() << " != " << n_);
  Eigen::VectorXd x(n_);
  Solve(b.data(), x.data());
  return x;
}

}  // namespace hf

#include "solver/fem/modal.hpp"

#include <Eigen/Geometry>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

CholmodShiftInvertOp::CholmodShiftInvertOp(const SparseMatrix& K, const SparseMatrix& M) : K_(K), M_(M) {
  HF_VERIFY(K.rows() == K.cols() && M.rows() == M.cols() && K.rows() == M.rows(),
            "shift-invert operator: K is " << K.rows() << " x " << K.cols() << ", M is " << M.rows() << " x " << M.cols());
}

Status CholmodShiftInvertOp::Factor(double sigma) {
  if (have_shift_ && sigma == sigma_ && status_.ok()) return status_;
  // K - sigma M keeps the union pattern also for sigma = 0 (explicit zeros are stored), so one
  // symbolic analysis serves every shift.
  A_ = K_ - sigma * M_;
  A_.makeCompressed();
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

ModalResult SolveModal(const SparseMatrix& K, const SparseMatrix& M, const ModalOptions& options) {
  ModalResult r;
  const int n = static_cast<int>(K.rows());
  const int nev = options.num_modes;
  if (nev < 1 || nev >= n) {
    r.status = Status::Make(StatusCode::kInvalidInput, "modal: num_modes = " + std::to_string(nev) +
                                                           " must satisfy 1 <= num_modes < n = " + std::to_string(n));
    return r;
  }
  const int ncv = options.ncv > 0 ? std::min(options.ncv, n) : std::min(n, std::max(2 * nev + 1, nev + 20));
  if (ncv <= nev) {
    r.status = Status::Make(StatusCode::kInvalidInput, "modal: ncv must satisfy num_modes < ncv <= n");
    return r;
  }
  CholmodShiftInvertOp op(K, M);
  const Status fs = op.Factor(options.shift);
  if (!fs.ok()) {
    r.status = fs;
    return r;
  }
  using BOp = Spectra::SparseSymMatProd<double>;
  BOp bop(M);
  Spectra::SymGEigsShiftSolver<CholmodShiftInvertOp, BOp, Spectra::GEigsMode::ShiftInvert> geigs(op, bop, nev, ncv,
                                                                                                  options.shift);
  geigs.init();
  const Eigen::Index nconv = geigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
                                           Spectra::SortRule::SmallestAlge);
  r.iterations = static_cast<int>(geigs.num_iterations());
  r.operations = static_cast<int>(geigs.num_operations());
  if (geigs.info() != Spectra::CompInfo::Successful || nconv < nev) {
    std::ostringstream os;
    os << "modal: Spectra did not converge (" << nconv << " of " << nev << " modes after " << r.iterations
       << " restarts, info " << static_cast<int>(geigs.info()) << "); increase ncv or max_iterations";
    r.status = Status::Make(StatusCode::kNotConverged, os.str());
    return r;
  }
  Eigen::VectorXd lambda = geigs.eigenvalues();
  Eigen::MatrixXd vecs = geigs.eigenvectors();
  std::vector<int> order(lambda.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
  r.eigenvalues.resize(nev);
  r.modes.resize(n, nev);
  r.residuals.resize(nev);
  r.frequencies_hz.resize(nev);
  // K and M are stored in full (both triangles), as produced by the Assembler.
  for (int k = 0; k < nev; ++k) {
    Eigen::VectorXd psi = vecs.col(order[k]);
    const double mn = psi.dot(M * psi);
    psi /= std::sqrt(mn);  // explicit mass normalisation psi^T M psi = 1
    r.modes.col(k) = psi;
    r.eigenvalues[k] = lambda[order[k]];
    const Eigen::VectorXd kx = K * psi;
    r.residuals[k] = (kx - r.eigenvalues[k] * (M * psi)).norm() / kx.norm();
    r.frequencies_hz[k] = std::sqrt(std::max(0.0, r.eigenvalues[k])) / (2.0 * std::numbers::pi);
  }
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

#include "solver/coupling/hydro_matrices.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "parametrization/core/timing.hpp"
#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/surface_velocity.hpp"
#include "solver/bem/velocity_influence.hpp"

namespace hf {

namespace {

/// Per structural node: the elastic panels it carries and the weight of the node in the panel's
/// corner average (1/4 per corner slot; a repeated corner 1/2).
using Incidence = std::vector<std::vector<std::pair<int, double>>>;

Incidence NodeIncidence(const WettedSurface& s) {
  Incidence inc(s.structure_nodes);
  for (int i = 0; i < s.size(); ++i) {
    if (!s.elastic[i]) continue;
    std::map<int, double> w;
    for (int a : s.corners[i]) w[a] += 0.25;
    for (const auto& [a, wa] : w) inc[a].emplace_back(i, wa);
  }
  return inc;
}

/// Normal component d of the elastic panels (T r_d: rigid translation along d), zero elsewhere.
Eigen::VectorXd TranslationNormal(const WettedSurface& s, int d) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(s.size());
  for (int i = 0; i < s.size(); ++i)
    if (s.elastic[i]) v[i] = s.normal[i][d];
  return v;
}

Eigen::VectorXd Areas(const WettedSurface& s) {
  return Eigen::Map<const Eigen::VectorXd>(s.area.data(), s.size());
}

/// HRZ scaling of one direction (paper eq. 43) with negative entries removed (file comment).
void LumpDirection(const Eigen::VectorXd& diag, int d, double total, LumpedVector* out) {
  const int nodes = static_cast<int>(diag.size() / 3);
  double pos = 0, neg = 0, abs_sum = 0, sum = 0;
  for (int a = 0; a < nodes; ++a) {
    const double v = diag[3 * a + d];
    sum += v;
    abs_sum += std::abs(v);
    if (v > 0) pos += v;
    if (v < 0) {
      neg += v;
      ++out->negative_entries;
    }
  }
  out->diagonal_sum[d] = sum;
  out->total[d] = total;
  out->negative_share = std::max(out->negative_share, abs_sum > 0 ? -neg / abs_sum : 0.0);
  const bool zero = !(total > 0) || !(pos > 0);
  out->zeroed[d] = zero;
  for (int a = 0; a < nodes; ++a) {
    const double v = diag[3 * a + d];
    out->values[3 * a + d] = (zero || v <= 0) ? 0.0 : v * total / pos;
  }
}

}  // namespace

Eigen::Vector3d LumpedVector::LumpedTotals() const {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < values.size(); ++k) t[k % 3] += values[k];
  return t;
}

Status MakeStillWaterMatrices(const ClosedBodySolver& solver, WettedSurface surface, double rho,
                              HydroelasticMatrices* out) {
  HF_VERIFY(out != nullptr, "out must not be null");
  if (!(rho > 0) || !std::isfinite(rho)) return Status::Make(StatusCode::kInvalidInput, "coupling: fluid density must be positive");
  if (!solver.status().ok()) return solver.status();
  if (surface.size() != solver.size())
    return Status::Make(StatusCode::kInvalidInput, "coupling: wetted surface and BEM sizes differ");
  auto t0 = std::chrono::steady_clock::now();
  HydroelasticMatrices& h = *out;
  h = HydroelasticMatrices{};
  h.rho = rho;
  h.surface = std::move(surface);
  ScopedEigenSingleThread one;
  // C = A^-1 B column by column (paper eq. 24): the potential of a unit normal velocity per panel.
  const Status st = solver.Solve(Eigen::MatrixXd::Identity(solver.size(), solver.size()), &h.C);
  h.seconds_c = Seconds(t0);
  return st;
}

Status MakeLiftingMatrices(const SteadyLiftingSolver& solver, WettedSurface surface, double rho,
                           const SteadyFlow& flow, const std::vector<Vec3>& v_in,
                           const LiftingHydroOptions& options, HydroelasticMatrices* out) {
  HF_VERIFY(out != nullptr, "out must not be null");
  if (!(rho > 0) || !std::isfinite(rho)) return Status::Make(StatusCode::kInvalidInput, "coupling: fluid density must be positive");
  if (!solver.status().ok()) return solver.status();
  const int n = solver.size();
  if (surface.size() != n) return Status::Make(StatusCode::kInvalidInput, "coupling: wetted surface and BEM sizes differ");
  HydroelasticMatrices& h = *out;
  h = HydroelasticMatrices{};
  h.rho = rho;
  h.surface = std::move(surface);
  auto t0 = std::chrono::steady_clock::now();
  Eigen::MatrixXd wake_jump;  // Ns x N: Delta phi_e = wake_jump sigma_e (Morino Kutta only)
  {
    ScopedEigenSingleThread one;
    // C = A^-1 B with A = 2 pi I - D, B = -S (paper eq. 24; wake frozen).
    h.C = solver.lu().solve(-solver.matrices().source);
    if (options.wake == ElasticWake::kMorinoKutta) {
      const KeyBladeLayout& L = solver.layout();
      const Eigen::MatrixXd& cw = solver.wake_response();
      const int ns = L.strips();
      Eigen::MatrixXd kc(ns, ns), kc0(ns, n);
      for (int m = 0; m < ns; ++m) {
        kc.row(m) = cw.row(L.te_back[m]) - cw.row(L.te_face[m]);
        kc0.row(m) = h.C.row(L.te_back[m]) - h.C.row(L.te_face[m]);
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(ns, ns) - kc);
      if (!lu.isInvertible()) return Status::Make(StatusCode::kSingular, "coupling: Morino Kutta system I - K C is singular");
      wake_jump = lu.solve(kc0);
      h.C += cw * wake_jump;
    }
  }
  h.seconds_c = Seconds(t0);
  if (!h.C.allFinite()) return Status::Make(StatusCode::kNumericalError, "coupling: C = A^-1 B is not finite");
  if (!options.damping) return Status::Ok();

  t0 = std::chrono::steady_clock::now();
  const std::vector<Vec3>* q = options.velocity == DampingVelocity::kTotal ? &flow.velocity : &v_in;
  if (static_cast<int>(q->size()) != n)
    return Status::Make(StatusCode::kInvalidInput, "coupling: the steady flow does not belong to this solver");
  KeyBladeVelocityMatrices vm;
  Status st = AssembleKeyBladeVelocity(solver.mesh(), solver.layout(), &vm);
  if (!st.ok()) return st;
  const double inv4pi = 1.0 / (4.0 * kPi);
  // QC = sum_xi diag(q_xi) C_xi with C_xi = (A_xi C - B_xi) / 4 pi (paper eq. 27 and the [QC] of
  // sect. 2.6.2; q the total steady velocity by default, the half-jump term is added below).
  h.R = Eigen::MatrixXd::Zero(n, n);
  h.Bq = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd qk(n);
    for (int i = 0; i < n; ++i) qk[i] = (*q)[i][k] * inv4pi;
    h.R.noalias() += qk.asDiagonal() * vm.dipole[k];
    h.Bq.noalias() += qk.asDiagonal() * vm.source[k];
    // Shed wake (Morino Kutta): + W_xi Delta phi_e / 4 pi, folded into Bq with the opposite sign.
    if (wake_jump.size()) h.Bq.noalias() -= qk.asDiagonal() * (vm.wake[k] * wake_jump);
  }
  vm = KeyBladeVelocityMatrices{};
  // Half the dipole-sheet jump: R += (1/2) diag(q) G_s, G_s probed column by column (it is linear
  // in phi; each probe touches the grid stencil only, so the zero entries are skipped).
  const std::vector<Vec3> zero_inflow(n, Vec3::Zero());
  std::vector<Vec3> g;
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    e[k] = 1.0;
    st = SurfaceVelocity(solver.mesh(), solver.layout(), e, zero_inflow, &g);
    e[k] = 0.0;
    if (!st.ok()) return st;
    for (int i = 0; i < n; ++i)
      if (g[i].x() != 0 || g[i].y() != 0 || g[i].z() != 0) h.R(i, k) += 0.5 * (*q)[i].dot(g[i]);
  }
  h.seconds_damping = Seconds(t0);
  if (!h.R.allFinite() || !h.Bq.allFinite())
    return Status::Make(StatusCode::kNumericalError, "coupling: damping operator is not finite");
  return Status::Ok();
}

LumpedHydro LumpHydroMatrices(const HydroelasticMatrices& h) {
  const auto t0 = std::chrono::steady_clock::now();
  const WettedSurface& s = h.surface;
  HF_VERIFY(h.C.rows() == s.size() && h.C.cols() == s.size(), "C is " << h.C.rows() << " x " << h.C.cols());
  LumpedHydro out;
  const int dofs = 3 * s.structure_nodes;
  const Incidence inc = NodeIncidence(s);
  const Eigen::VectorXd area = Areas(s);

  // Consistent diagonals: M_(ad,ad) = -rho sum_i sum_j w_i n_id S_i C_ij w_j n_jd over panels at a
  // (paper eqs. 40 and 44, with the sign of C used here).
  Eigen::VectorXd dm = Eigen::VectorXd::Zero(dofs), dd = Eigen::VectorXd::Zero(dofs);
  for (int a = 0; a < s.structure_nodes; ++a) {
    for (const auto& [i, wi] : inc[a])
      for (const auto& [j, wj] : inc[a]) {
        const double cij = h.C(i, j);
        const double qcij = h.has_damping() ? h.R.row(i).dot(h.C.col(j)) - h.Bq(i, j) : 0.0;
        for (int d = 0; d < 3; ++d) {
          const double f = -h.rho * wi * s.normal[i][d] * area[i] * wj * s.normal[j][d];
          dm[3 * a + d] += f * cij;
          dd[3 * a + d] += f * qcij;
        }
      }
  }
  out.added_mass.values = Eigen::VectorXd::Zero(dofs);
  if (h.has_damping()) out.damping.values = Eigen::VectorXd::Zero(dofs);
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd nd = TranslationNormal(s, d);
    const Eigen::VectorXd snd = area.cwiseProduct(nd);
    const Eigen::VectorXd cn = h.C * nd;
    LumpDirection(dm, d, -h.rho * snd.dot(cn), &out.added_mass);
    if (h.has_damping()) {
      const Eigen::VectorXd qcn = h.R * cn - h.Bq * nd;
      LumpDirection(dd, d, -h.rho * snd.dot(qcn), &out.damping);
    }
  }
  // Asymmetry of S C over the elastic panels.
  double num = 0, den = 0;
  for (int j = 0; j < s.size(); ++j) {
    if (!s.elastic[j]) continue;
    for (int i = 0; i < s.size(); ++i) {
      if (!s.elastic[i]) continue;
      const double a = area[i] * h.C(i, j), b = area[j] * h.C(j, i);
      num += (a - b) * (a - b);
      den += a * a;
    }
  }
  out.asymmetry = den > 0 ? std::sqrt(num / den) : 0.0;
  out.seconds = Seconds(t0);
  return out;
}

Eigen::MatrixXd ReducedAddedMass(const HydroelasticMatrices& h, const Eigen::MatrixXd& X) {
  HF_VERIFY(X.rows() == h.C.rows(), "X has " << X.rows() << " rows for " << h.C.rows() << " panels");
  const Eigen::VectorXd area = Areas(h.surface);
  const Eigen::MatrixXd m = -h.rho * X.transpose() * (area.asDiagonal() * (h.C * X));
  return 0.5 * (m + m.transpose());
}

Eigen::MatrixXd ReducedDamping(const HydroelasticMatrices& h, const Eigen::MatrixXd& X) {
  HF_VERIFY(h.has_damping(), "no damping operator");
  HF_VERIFY(X.rows() == h.C.rows(), "X has " << X.rows() << " rows for " << h.C.rows() << " panels");
  const Eigen::VectorXd area = Areas(h.surface);
  const Eigen::MatrixXd qcx = h.R * (h.C * X) - h.Bq * X;
  return -h.rho * X.transpose() * (area.asDiagonal() * qcx);
}

Eigen::VectorXd AddedMassTimes(const HydroelasticMatrices& h, const Eigen::VectorXd& v) {
  const WettedSurface& s = h.surface;
  const Eigen::VectorXd phi = h.C * PanelNormalVelocity(s, v);
  std::vector<Vec3> f(s.size());
  for (int i = 0; i < s.size(); ++i) f[i] = -h.rho * s.area[i] * phi[i] * s.normal[i];
  return TransferPanelForces(s, f);
}

}  // namespace hf

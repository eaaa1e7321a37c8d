#include "solver/coupling/time_domain.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <complex>
#include <sstream>

#include "parametrization/core/types.hpp"
#include "solver/fem/hht.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/stress.hpp"

namespace hf {

namespace {

using Complex = std::complex<double>;

SparseMatrix Diagonal(const Eigen::VectorXd& d) {
  SparseMatrix D(d.size(), d.size());
  D.reserve(Eigen::VectorXi::Constant(d.size(), 1));
  for (Eigen::Index i = 0; i < d.size(); ++i) D.insert(i, i) = d[i];
  D.makeCompressed();
  return D;
}

}  // namespace

TimeDomainResult RunTimeDomain(const Assembler& as, const SparseMatrix& K, const SparseMatrix& M,
                               const Eigen::VectorXd& m_lumped, const Eigen::VectorXd& d_lumped,
                               const std::vector<Eigen::VectorXd>& loads, double dt, int tip_node,
                               const TimeDomainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TimeDomainResult r;
  const DofMap& dofs = as.dofs();
  const int n = dofs.num_free(), N = static_cast<int>(loads.size());
  r.steps_per_revolution = N;
  if (N < 4 || !(dt > 0) || o.substeps < 1) {
    r.status = Status::Make(StatusCode::kInvalidInput, "time domain: need >= 4 load steps, dt > 0, substeps >= 1");
    return r;
  }
  const Eigen::VectorXd mx = dofs.Restrict(m_lumped);
  const Eigen::VectorXd dx = d_lumped.size() ? dofs.Restrict(d_lumped) : Eigen::VectorXd::Zero(n);
  SparseMatrix C = o.rayleigh_mass * M + o.rayleigh_stiffness * K;
  // M + M^Lh and C_s + D^Lh of paper eq. 45.
  const SparseMatrix Mw = M + Diagonal(mx), Cw = C + Diagonal(dx);
  const double omega = 2 * kPi / (N * dt);

  // Periodic start from the harmonics of the load by mode acceleration: the exact quasi-static part
  // K^-1 F_k plus the dynamic correction of the lowest wet modes (mass-normalised psi_j,
  // lambda_j, modal damping c_j = psi_j^T C_w psi_j, off-diagonal modal damping neglected):
  // u_k = K^-1 F_k + sum_j psi_j (psi_j^T F_k) [1 / (lambda_j - w^2 + i w c_j) - 1 / lambda_j].
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(n), v0 = Eigen::VectorXd::Zero(n);
  if (o.harmonic_start) {
    CholmodLlt kf;
    if (Status st = kf.Compute(K); !st.ok()) {
      r.status = Status::Make(st.code, "time domain: K_eff: " + st.message);
      return r;
    }
    ModalOptions mo;
    mo.num_modes = std::min(o.start_modes, n - 1);
    const ModalResult modes = SolveModal(K, Mw, mo);
    if (!modes.status.ok()) {
      r.status = Status::Make(modes.status.code, "time domain: wet modes of the periodic start: " + modes.status.message);
      return r;
    }
    const int m = static_cast<int>(modes.eigenvalues.size());
    Eigen::VectorXd cj(m);
    for (int j = 0; j < m; ++j) cj[j] = modes.modes.col(j).dot(Cw * modes.modes.col(j));
    std::vector<Eigen::VectorXcd> fk(N / 2 + 1, Eigen::VectorXcd::Zero(n));
    double fmax = 0;
    for (int k = 0; k <= N / 2; ++k) {
      for (int s = 0; s < N; ++s) fk[k] += loads[s].cast<Complex>() * std::exp(Complex(0, -2 * kPi * k * s / N));
      fk[k] /= static_cast<double>(N);
      fmax = std::max(fmax, fk[k].cwiseAbs().maxCoeff());
    }
    for (int k = 0; k <= N / 2; ++k) {
      if (!(fk[k].cwiseAbs().maxCoeff() > 1e-12 * fmax)) continue;
      ++r.start_harmonics;
      const double w = k * omega;
      const Eigen::VectorXd re = fk[k].real(), im = fk[k].imag();
      Eigen::VectorXcd uk(n);
      uk.real() = kf.Solve(re);
      uk.imag() = kf.Solve(im);
      for (int j = 0; j < m; ++j) {
        const double lam = modes.eigenvalues[j];
        const Complex denom(lam - w * w, w * cj[j]);
        if (std::abs(denom) < 1e-12 * lam) {
          std::ostringstream os;
          os << "time domain: wet mode " << j + 1 << " (" << modes.frequencies_hz[j] << " Hz) sits on shaft order " << k
             << " with no damping: no periodic response";
          r.status = Status::Make(StatusCode::kSingular, os.str());
          return r;
        }
        const Complex pf = modes.modes.col(j).cast<Complex>().dot(fk[k]);  // psi^T F (psi real)
        uk += modes.modes.col(j).cast<Complex>() * (pf * (1.0 / denom - 1.0 / lam));
      }
      const double weight = (k == 0 || 2 * k == N) ? 1.0 : 2.0;  // real signal: k and -k
      d0 += weight * uk.real();
      v0 += weight * (Complex(0, w) * uk).real();
    }
  }
  r.seconds_start = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  HhtOptions ho;
  ho.alpha = o.alpha;
  ho.dt = dt / o.substeps;
  HhtIntegrator hht(M, C, K, ho, mx, dx);
  auto load_at = [&](double t) {  // periodic, linear between the BEM steps
    double s = t / dt;
    s -= N * std::floor(s / N);
    const int i = static_cast<int>(std::floor(s)) % N;
    const double f = s - std::floor(s);
    return Eigen::VectorXd((1 - f) * loads[i] + f * loads[(i + 1) % N]);
  };
  Status st = hht.Init(d0, v0, loads[0]);
  if (!st.ok()) {
    r.status = st;
    return r;
  }
  const int tip[3] = {dofs.Equation(tip_node, 0), dofs.Equation(tip_node, 1), dofs.Equation(tip_node, 2)};
  auto tip_of = [&](const Eigen::VectorXd& d) {
    Eigen::Vector3d u;
    for (int c = 0; c < 3; ++c) u[c] = tip[c] >= 0 ? d[tip[c]] : 0.0;
    return u;
  };
  Eigen::MatrixXd tip_prev(N, 3), tip_now(N, 3);
  r.rigid_load.resize(N, 3);
  r.hydroelastic_load.resize(N, 3);
  r.rigid_moment.resize(N, 3);
  r.hydroelastic_moment.resize(N, 3);
  bool periodic = false;
  const double a = o.alpha;
  for (int rev = 0; rev < o.max_revolutions && !periodic; ++rev) {
    const bool last_possible = rev + 1 == o.max_revolutions;
    for (int s = 0; s < N; ++s) {
      // State at t_s is the current one; record, then step to t_{s+1}.
      tip_now.row(s) = tip_of(hht.d()).transpose();
      if (rev + 1 >= o.min_revolutions || last_possible) {
        const Eigen::VectorXd full_d = dofs.Expand(hht.d());
        // Hydroelastic force f = -M^Lh a - D^Lh v (paper eq. 46); F + f is eq. 47.
        const Eigen::VectorXd f_h = -(mx.cwiseProduct(hht.a()) + dx.cwiseProduct(hht.v()));
        const Eigen::VectorXd fh_full = dofs.Expand(f_h), fr_full = dofs.Expand(loads[s]);
        Eigen::Vector3d fr = Eigen::Vector3d::Zero(), fh = Eigen::Vector3d::Zero(), mr = fr, mh = fr;
        for (int node = 0; node < dofs.num_nodes(); ++node) {
          const Eigen::Vector3d x = as.mesh().nodes[node];
          fr += fr_full.segment<3>(3 * node);
          fh += fh_full.segment<3>(3 * node);
          mr += x.cross(Eigen::Vector3d(fr_full.segment<3>(3 * node)));
          mh += x.cross(Eigen::Vector3d(fh_full.segment<3>(3 * node)));
        }
        r.rigid_load.row(s) = fr.transpose();
        r.hydroelastic_load.row(s) = fh.transpose();
        r.rigid_moment.row(s) = mr.transpose();
        r.hydroelastic_moment.row(s) = mh.transpose();
        if (static_cast<int>(r.displacement.size()) < N) r.displacement.resize(N);
        r.displacement[s] = full_d;
      }
      for (int k = 0; k < o.substeps; ++k) {
        const double t = hht.time();
        hht.Step(load_at(t + (1 + a) * ho.dt));
      }
    }
    r.revolutions = rev + 1;
    if (rev > 0) {
      // Relative to the range of the tip motion, or to its size when it hardly moves.
      const double range = std::max({(tip_now.colwise().maxCoeff() - tip_now.colwise().minCoeff()).maxCoeff(),
                                     1e-6 * tip_now.cwiseAbs().maxCoeff(), 1e-300});
      r.periodic_change = (tip_now - tip_prev).cwiseAbs().maxCoeff() / range;
      periodic = rev + 1 >= o.min_revolutions && r.periodic_change < o.periodic_tolerance;
    }
    tip_prev = tip_now;
  }
  r.tip_displacement = tip_now;
  if (!tip_now.allFinite()) {
    r.status = Status::Make(StatusCode::kNumericalError, "time domain: non-finite displacement");
    return r;
  }
  const auto t_stress = std::chrono::steady_clock::now();
  if (o.stresses) {
    r.max_principal.resize(N);
    r.max_von_mises.resize(N);
    for (int s = 0; s < N; ++s) {
      const Eigen::MatrixXd sn = NodalStresses(as, r.displacement[s]);
      double p1 = -1e300, vm = 0;
      for (Eigen::Index v = 0; v < sn.rows(); ++v) {
        const Vector6d sv = sn.row(v).transpose();
        p1 = std::max(p1, PrincipalStresses(sv)[0]);
        vm = std::max(vm, VonMises(sv));
      }
      r.max_principal[s] = p1;
      r.max_von_mises[s] = vm;
    }
  }
  r.seconds_stress = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_stress).count();
  if (!periodic) {
    std::ostringstream os;
    os << "time domain: no periodic state after " << r.revolutions << " revolutions: tip displacement change "
       << r.periodic_change << " of its range (tolerance " << o.periodic_tolerance << ")";
    r.status = Status::Make(StatusCode::kNotConverged, os.str());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace hf

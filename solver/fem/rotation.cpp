#include "solver/fem/rotation.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "solver/fem/static_solver.hpp"
#include "solver/fem/stress.hpp"

namespace hf {

void RotationOptions::Validate() const {
  HF_INPUT_CHECK(std::isfinite(rpm), "rpm", "rpm = " << rpm << " must be finite");
  HF_INPUT_CHECK(axis.allFinite() && axis.norm() > 0, "axis",
                 "axis = (" << axis.transpose() << ") must be a finite non-zero vector");
  HF_INPUT_CHECK(origin.allFinite(), "origin", "origin = (" << origin.transpose() << ") must be finite");
}

double RotationOptions::Omega() const { return 2.0 * std::numbers::pi * rpm / 60.0; }

RotatingState RotatingStiffness(const Assembler& as, const SparseMatrix& K, const RotationOptions& o,
                                const Eigen::VectorXd* extra_load) {
  o.Validate();
  const int n = as.dofs().num_free();
  HF_VERIFY(K.rows() == n && K.cols() == n, "RotatingStiffness: K is " << K.rows() << " x " << K.cols()
                                                                        << ", the model has " << n << " free DOFs");
  HF_VERIFY(extra_load == nullptr || extra_load->size() == n,
            "RotatingStiffness: extra_load has " << extra_load->size() << " entries, expected " << n);
  RotatingState s;
  s.omega = o.Omega();
  s.u0 = Eigen::VectorXd::Zero(n);
  if (o.rpm == 0.0) {
    s.K_eff = K;
    return s;
  }
  const Eigen::Vector3d e = o.axis.normalized();
  const double omega2 = s.omega * s.omega;

  // Static equilibrium in the rotating frame: (K - Omega^2 M_P) u0 = f_c + f_extra.
  SparseMatrix K_static = K;
  if (o.spin_softening) K_static = K - omega2 * as.ProjectedMass(e);
  Eigen::VectorXd f = as.CentrifugalLoad(s.omega, e, o.origin);
  if (extra_load != nullptr) f += *extra_load;
  const StaticResult st = SolveStatic(K_static, f);
  s.static_rcond = st.rcond;
  if (!st.status.ok()) {
    std::ostringstream os;
    os << "rotating stiffness at rpm = " << o.rpm << " (Omega = " << s.omega
       << " rad/s): the static centrifugal solve failed (" << st.status.message
       << "); with spin softening this means Omega is above the lowest spin-softened frequency";
    s.status = Status::Make(st.status.code, os.str());
    s.K_eff = K;
    return s;
  }
  s.u0 = st.u;

  s.K_eff = K_static;
  if (o.stress_stiffening) {
    s.prestress = StiffnessPointStresses(as, as.dofs().Expand(s.u0));
    s.K_eff += as.GeometricStiffness(s.prestress);
  }
  s.K_eff.makeCompressed();
  return s;
}

std::vector<int> TrackModes(const Eigen::MatrixXd& previous, const Eigen::MatrixXd& current,
                            std::vector<double>* matched_mac) {
  HF_VERIFY(current.cols() >= previous.cols(), "TrackModes: " << current.cols() << " current modes for "
                                                               << previous.cols() << " tracked modes");
  const Eigen::MatrixXd mac = Mac(previous, current);
  const int np = static_cast<int>(previous.cols()), nc = static_cast<int>(current.cols());
  std::vector<int> perm(np, -1);
  std::vector<bool> used(nc, false);
  if (matched_mac) matched_mac->assign(np, 0.0);
  for (int step = 0; step < np; ++step) {
    int bi = -1, bj = -1;
    double best = -1.0;
    for (int i = 0; i < np; ++i) {
      if (perm[i] >= 0) continue;
      for (int j = 0; j < nc; ++j)
        if (!used[j] && mac(i, j) > best) {
          best = mac(i, j);
          bi = i;
          bj = j;
        }
    }
    perm[bi] = bj;
    used[bj] = true;
    if (matched_mac) (*matched_mac)[bi] = best;
  }
  return perm;
}

CampbellResult CampbellSweep(const Assembler& as, const SparseMatrix& K, const SparseMatrix& M,
                             const std::vector<double>& rpm, const ModalOptions& mo, const RotationOptions& base) {
  CampbellResult r;
  r.rpm = rpm;
  const int nr = static_cast<int>(rpm.size());
  const int nev = mo.num_modes;
  r.frequencies_hz = Eigen::MatrixXd::Constant(nr, nev, std::numeric_limits<double>::quiet_NaN());
  r.mode_index = Eigen::MatrixXi::Constant(nr, nev, -1);
  r.tracking_mac = Eigen::MatrixXd::Zero(nr, nev);
  r.modal.resize(nr);
  Eigen::MatrixXd tracked;  // shapes of the tracked modes at the last successful rpm, in column order
  auto fail = [&](int i, const Status& s) {
    if (r.status.ok()) {
      std::ostringstream os;
      os << "campbell: rpm[" << i << "] = " << rpm[i] << ": " << s.message;
      r.status = Status::Make(s.code, os.str());
    }
  };
  for (int i = 0; i < nr; ++i) {
    RotationOptions o = base;
    o.rpm = rpm[i];
    const RotatingState st = RotatingStiffness(as, K, o);
    if (!st.status.ok()) {
      r.modal[i].status = st.status;
      fail(i, st.status);
      continue;
    }
    r.modal[i] = SolveModal(st.K_eff, M, mo);
    const ModalResult& m = r.modal[i];
    if (!m.status.ok()) {
      fail(i, m.status);
      continue;
    }
    HF_VERIFY(m.modes.cols() == nev, "campbell: SolveModal returned " << m.modes.cols() << " modes, asked " << nev);
    std::vector<int> perm(nev);
    std::vector<double> matched(nev, 1.0);
    if (tracked.size() == 0) {
      for (int j = 0; j < nev; ++j) perm[j] = j;
    } else {
      perm = TrackModes(tracked, m.modes, &matched);
    }
    tracked.resize(m.modes.rows(), nev);
    for (int j = 0; j < nev; ++j) {
      r.mode_index(i, j) = perm[j];
      r.frequencies_hz(i, j) = m.frequencies_hz[perm[j]];
      r.tracking_mac(i, j) = matched[j];
      tracked.col(j) = m.modes.col(perm[j]);
    }
  }
  return r;
}

}  // namespace hf

#include "solver/bem/velocity_influence.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

constexpr int kVelocityRowBlock = 8;  ///< rows per OpenMP work item

}  // namespace

Status AssembleKeyBladeVelocityAt(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                  const std::vector<Vec3>& points,
                                  const std::vector<int>& self_unknown,
                                  KeyBladeVelocityMatrices* out) {
  KeyBladeVelocityMatrices& m = *out;
  m = KeyBladeVelocityMatrices{};
  const int np = static_cast<int>(mesh.panels.size());
  const int n = layout.size(), ns = layout.strips();
  const int npts = static_cast<int>(points.size());
  if (static_cast<int>(layout.fold.size()) != np || static_cast<int>(layout.wake_strip.size()) != np)
    return Status::Make(StatusCode::kInvalidInput, "layout does not belong to the mesh");
  if (!self_unknown.empty() && static_cast<int>(self_unknown.size()) != npts)
    return Status::Make(StatusCode::kInvalidInput, "self_unknown must be empty or one per point");
  for (int s : self_unknown)
    if (s < -1 || s >= n) return Status::Make(StatusCode::kInvalidInput, "self_unknown out of range");
  for (const Vec3& p : points)
    if (!p.allFinite()) return Status::Make(StatusCode::kInvalidInput, "non-finite field point");

  // Active panels (body panels of all blades, wake panels), their kernel data and fold targets.
  std::vector<int> active;
  std::vector<PanelGeometry> geom;
  std::vector<int> target;  // >= 0: unknown the panel folds onto; < 0: -1 - wake strip
  active.reserve(np);
  for (int p = 0; p < np; ++p) {
    if (layout.fold[p] < 0 && layout.wake_strip[p] < 0) continue;
    PanelGeometry g;
    if (Status st = MakeMeshPanelGeometry(mesh, p, &g); !st.ok()) return st;
    geom.push_back(g);
    active.push_back(p);
    target.push_back(layout.fold[p] >= 0 ? layout.fold[p] : -1 - layout.wake_strip[p]);
  }
  const int na = static_cast<int>(active.size());
  // Row i's own panel in the active list (self term), or -1.
  std::vector<int> self_active(npts, -1);
  if (!self_unknown.empty()) {
    std::vector<int> where(np, -1);
    for (int a = 0; a < na; ++a) where[active[a]] = a;
    for (int i = 0; i < npts; ++i)
      if (self_unknown[i] >= 0) self_active[i] = where[layout.unknown_panel[self_unknown[i]]];
  }

  m.points = points;
  for (int k = 0; k < 3; ++k) {
    m.dipole[k].setZero(npts, n);
    m.source[k].setZero(npts, n);
    m.wake[k].setZero(npts, ns);
  }
  const int nblocks = (npts + kVelocityRowBlock - 1) / kVelocityRowBlock;
  bool finite = true;
#pragma omp parallel
  {
    constexpr int B = kVelocityRowBlock;
    // Accumulators of one block: [(column * 3 + k) * B + b].
    std::vector<double> a_acc(static_cast<std::size_t>(n) * 3 * B), b_acc(a_acc.size()),
        w_acc(static_cast<std::size_t>(ns) * 3 * B);
#pragma omp for schedule(dynamic, 1) reduction(&& : finite)
    for (int blk = 0; blk < nblocks; ++blk) {
      const int i0 = blk * B, nb = std::min(B, npts - i0);
      std::fill(a_acc.begin(), a_acc.end(), 0.0);
      std::fill(b_acc.begin(), b_acc.end(), 0.0);
      std::fill(w_acc.begin(), w_acc.end(), 0.0);
      for (int j = 0; j < na; ++j) {
        const int t = target[j];
        for (int b = 0; b < nb; ++b) {
          const int i = i0 + b;
          const PanelInfluenceResult r = j == self_active[i]
                                             ? PanelSelfInfluence(geom[j], true)
                                             : PanelInfluence(geom[j], points[i], true, KernelMethod::kAuto);
          if (t >= 0) {
            double* pa = a_acc.data() + static_cast<std::size_t>(t) * 3 * B + b;
            double* ps = b_acc.data() + static_cast<std::size_t>(t) * 3 * B + b;
            for (int k = 0; k < 3; ++k) {
              pa[k * B] += r.grad_dipole[k];
              ps[k * B] += r.grad_source[k];
            }
          } else {
            double* pw = w_acc.data() + static_cast<std::size_t>(-1 - t) * 3 * B + b;
            for (int k = 0; k < 3; ++k) pw[k * B] += r.grad_dipole[k];
          }
        }
      }
      // Write the block's rows (column-major: the nb rows of a column are contiguous).
      for (int c = 0; c < n; ++c)
        for (int k = 0; k < 3; ++k)
          for (int b = 0; b < nb; ++b) {
            const double va = a_acc[(static_cast<std::size_t>(c) * 3 + k) * B + b];
            const double vs = b_acc[(static_cast<std::size_t>(c) * 3 + k) * B + b];
            finite = finite && std::isfinite(va) && std::isfinite(vs);
            m.dipole[k](i0 + b, c) = va;
            m.source[k](i0 + b, c) = vs;
          }
      for (int c = 0; c < ns; ++c)
        for (int k = 0; k < 3; ++k)
          for (int b = 0; b < nb; ++b) {
            const double vw = w_acc[(static_cast<std::size_t>(c) * 3 + k) * B + b];
            finite = finite && std::isfinite(vw);
            m.wake[k](i0 + b, c) = vw;
          }
    }
  }
  m.evaluations = static_cast<long long>(npts) * na;
  if (!finite) return Status::Make(StatusCode::kNumericalError, "non-finite velocity influence coefficient");
  return Status::Ok();
}

Status AssembleKeyBladeVelocity(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                KeyBladeVelocityMatrices* out) {
  const int n = layout.size();
  std::vector<Vec3> points(n);
  std::vector<int> self(n);
  for (int u = 0; u < n; ++u) {
    const int p = layout.unknown_panel[u];
    if (p < 0 || p >= static_cast<int>(mesh.panels.size()))
      return Status::Make(StatusCode::kInvalidInput, "layout does not belong to the mesh");
    const Panel& q = mesh.panels[p];
    std::array<Vec3, 4> c;
    for (int a = 0; a < 4; ++a) c[a] = mesh.nodes[q.nodes[a]];
    // PanelGeometry::center = the corner average, bit-identical to KeyBladeMatrices::points.
    try {
      points[u] = MakePanelGeometry(c).center;
    } catch (const Error& e) {
      return Status::Make(StatusCode::kInvalidInput, "panel " + std::to_string(p) + ": " + e.what());
    }
    self[u] = u;
  }
  return AssembleKeyBladeVelocityAt(mesh, layout, points, self, out);
}

std::vector<Vec3> CollocationVelocity(const KeyBladeVelocityMatrices& m, const Eigen::VectorXd& phi,
                                      const Eigen::VectorXd& sigma,
                                      const Eigen::VectorXd& delta_phi) {
  if (phi.size() != m.dipole[0].cols() || sigma.size() != m.source[0].cols() ||
      delta_phi.size() != m.wake[0].cols())
    throw Error("CollocationVelocity: phi / sigma / delta_phi sizes do not match the matrices");
  const Eigen::Index npts = m.dipole[0].rows();
  std::array<Eigen::VectorXd, 3> g;
  for (int k = 0; k < 3; ++k)
    g[k] = (m.dipole[k] * phi - m.source[k] * sigma + m.wake[k] * delta_phi) / (4.0 * kPi);
  std::vector<Vec3> v(static_cast<std::size_t>(npts));
  for (Eigen::Index i = 0; i < npts; ++i) v[i] = Vec3(g[0][i], g[1][i], g[2][i]);
  return v;
}

std::vector<Vec3> CollocationVelocity(const KeyBladeVelocityMatrices& m, const SteadyFlow& flow) {
  return CollocationVelocity(m, flow.phi, flow.sigma, flow.delta_phi);
}

}  // namespace hf

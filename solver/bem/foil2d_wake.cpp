// The wake cells of the 2-D foil for a supercavity (foil2d.hpp; cavity_host.hpp CavityWake and
// CavityWakeMatrices; docs/theory.md 4.6): panels of the straight wake line from the TE along the
// inflow, with the influences of the Green's formula on the back side of the line,
// 2 pi phi+ - pi Delta phi - D phi + S sigma + S^w q = 0 (the semi-infinite wake's angle is pi
// just above its own line, its principal value 0 on it).
#include <algorithm>
#include <cmath>

#include "solver/bem/foil2d.hpp"
#include "solver/bem/panel2d.hpp"

namespace hf {

using panel2d::Cross;
using panel2d::LogIntegral;

void Foil2dSolver::set_wake_extent(double chords) {
  wake_extent_ = chords;
  BuildWakeCells();
}

void Foil2dSolver::BuildWakeCells() {
  wake_ = CavityWake{};
  wake_nodes_.clear();
  wake_m_.reset();
  const int k_total = size();
  if (!status_.ok() || !(wake_extent_ > 0) || k_total < 2) return;
  const Vec2 te = nodes_[0], dir(std::cos(alpha_), std::sin(alpha_));
  double longest = 0;
  for (int k = 0; k < k_total; ++k) longest = std::max(longest, (nodes_[k + 1] - nodes_[k]).norm());
  double cell = (nodes_[k_total] - nodes_[k_total - 1]).norm(), s = 0;
  wake_.cells.resize(1);
  wake_.edge.assign(1, std::vector<double>{0.0});
  wake_.centre.resize(1);
  wake_nodes_.push_back(te);
  while (s < wake_extent_ * (1 - 1e-12)) {
    const double len = std::min(cell, wake_extent_ - s);
    wake_.cells[0].push_back(wake_.size());
    wake_.centre[0].push_back(s + 0.5 * len);
    const Vec2 mid = te + (s + 0.5 * len) * dir;
    wake_.point.emplace_back(mid.x(), mid.y(), 0.0);
    wake_.tangent.emplace_back(dir.x(), dir.y(), 0.0);
    wake_.span_tangent.push_back(Vec3::Zero());
    wake_.area.push_back(len);
    s += len;
    wake_.edge[0].push_back(s);
    wake_nodes_.push_back(te + s * dir);
    cell = std::min(1.15 * cell, longest);
  }
}

const CavityWakeMatrices* Foil2dSolver::wake_matrices() const {
  if (wake_m_) return wake_m_.get();
  const int nc = wake_.size(), n = size();
  if (nc == 0) return nullptr;
  auto m = std::make_unique<CavityWakeMatrices>();
  m->field = 2 * kPi;
  m->dipole.resize(nc, n);
  m->source.resize(nc, n);
  m->wake = Eigen::MatrixXd::Zero(nc, 1);  // the wake line's principal value on itself
  m->wake_source.resize(nc, nc);
  const Vec2 dir(std::cos(alpha_), std::sin(alpha_)), nw(-dir.y(), dir.x());
  // the source potential of cell d at p: -int ln |p - q| ds over the cell
  auto cell_source = [&](int d, const Vec2& p, bool self) {
    const Vec2 rel = p - wake_nodes_[d];
    return -LogIntegral(rel.dot(dir), self ? 0.0 : rel.dot(nw), (wake_nodes_[d + 1] - wake_nodes_[d]).norm());
  };
  for (int c = 0; c < nc; ++c) {
    const Vec2 p(wake_.point[c].x(), wake_.point[c].y());
    for (int j = 0; j < n; ++j) {
      const Vec2 ua = nodes_[j] - p, ub = nodes_[j + 1] - p;
      m->dipole(c, j) = std::atan2(Cross(ua, ub), ua.dot(ub));
      const Vec2 d = nodes_[j + 1] - nodes_[j];
      const double len = d.norm();
      const Vec2 t = d / len, nrm(-t.y(), t.x());
      const Vec2 rel = p - nodes_[j];
      m->source(c, j) = -LogIntegral(rel.dot(t), rel.dot(nrm), len);
    }
    for (int d = 0; d < nc; ++d) m->wake_source(c, d) = cell_source(d, p, c == d);
  }
  Eigen::MatrixXd sw(n, nc);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = 0.5 * (nodes_[i] + nodes_[i + 1]);
    for (int d = 0; d < nc; ++d) sw(i, d) = cell_source(d, p, false);
  }
  m->response = lu_.solve(sw);
  if (!m->response.allFinite() || !m->dipole.allFinite() || !m->source.allFinite() || !m->wake_source.allFinite())
    return nullptr;
  wake_m_ = std::move(m);
  return wake_m_.get();
}

std::vector<Vec3> Foil2dSolver::WakeInflow() const {
  return std::vector<Vec3>(static_cast<std::size_t>(wake_.size()),
                           Vec3(speed_ * std::cos(alpha_), speed_ * std::sin(alpha_), 0.0));
}

}  // namespace hf

/// \file steady_cavity_wake.cpp
/// \brief The supercavity cells of the key-blade host (steady_cavity.hpp) and their influences
/// (cavity_host.hpp, CavityWakeMatrices; docs/theory.md 4.6).
///
/// Green's formula at a field point P off the body and the wake sheet (docs/theory.md 2.1, the
/// field form of paper eq. 13 with G = 1/r, kernels.hpp), with the cell sources q (the jump of
/// dphi/dn across the sheet, every blade's copy of a cell carrying the same q):
/// \f[ 4\pi\phi(P) = \sum_j D_j(P)\phi_j - \sum_j S_j(P)\sigma_j + \sum_m W_m(P)\Delta\phi_m
///     - \sum_d S^w_d(P) q_d, \f]
/// the body sums folded over the Z blades as the host's D, S and W (propeller_influence.hpp).
/// On the cell's own panel, as P tends to its control point from the side its normal points to,
/// the panel's dipole tends to its principal value + 2 pi (kernels.hpp, PanelSelfInfluence); the
/// wake normal of the meshers' wakes points to the back (checked by cavity_wake_test.cpp), so with
/// W_cm holding the principal value, 4 pi phi+ = D phi - S sigma + W Delta phi + 2 pi Delta phi_m
/// - S^w q: the contract of CavityWakeMatrices with F = 4 pi. On the body (2 pi instead of 4 pi on
/// the left) the cell sources add -S^w q to the right-hand side of the host's system, so the body
/// potential per unit cell source is -A^-1 S^w e_c: `response` holds A^-1 S^w e_c, as the host's G
/// columns hold A^-1 S e_u.
/// Kernels: PanelInfluence with KernelMethod::kAuto (exact closed forms below 3 panel diagonals,
/// the second-moment expansion beyond), the host's kernel; own panel PanelSelfInfluence (for the
/// twisted helical wake panels its principal value is not 0: up to 0.046 on DTMB 4119 40 x 20,
/// twist / diagonal up to 2.7e-2). Sources: Katz & Plotkin (2001), Green's identity with source
/// and doublet sheets; Fine & Kinnas (1993), J. Ship Res. 37, the cavity over the wake as a
/// source sheet on the wake surface.
#include <algorithm>
#include <cmath>
#include <string>

#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/steady_cavity.hpp"

namespace hf {

namespace {

/// Two mesh nodes are the same point (the same id, or coincident to round-off).
bool SameNode(const PanelMesh& mesh, int a, int b) {
  return a == b || (mesh.nodes[a] - mesh.nodes[b]).norm() <= 1e-9 * (1.0 + mesh.nodes[a].norm());
}

}  // namespace

Status SteadyCavityHost::set_wake_extent(double extent) {
  if (!(extent > 0) || !std::isfinite(extent))
    return Status::Make(StatusCode::kInvalidInput, "wake extent must be positive and finite");
  wake_extent_ = extent;
  BuildWakeCells();
  return Status::Ok();
}

void SteadyCavityHost::BuildWakeCells() {
  wake_ = CavityWake{};
  cell_panel_.clear();
  cell_strip_.clear();
  cell_age_.clear();
  wake_matrices_.reset();
  wake_built_ = false;
  wake_status_ = Status::Ok();
  const PanelMesh& mesh = solver_->mesh();
  const int ms = static_cast<int>(surface_.rings.size()), nw = mesh.wake_panels_per_strip;
  if (ms == 0 || nw < 1) return;
  auto fail = [&](const std::string& why) {
    wake_ = CavityWake{};
    cell_panel_.clear();
    cell_strip_.clear();
    cell_age_.clear();
    wake_status_ = Status::Make(StatusCode::kInvalidInput, "no supercavity cells: " + why);
  };
  // The key blade's wake panels by (strip, age).
  std::vector<int> at(static_cast<std::size_t>(ms) * nw, -1);
  for (int p = 0; p < static_cast<int>(mesh.panels.size()); ++p) {
    const Panel& q = mesh.panels[p];
    if (q.kind != PanelKind::kWake || q.blade != 0) continue;
    if (q.strip < 0 || q.strip >= ms || q.chord_index < 0 || q.chord_index >= nw)
      return fail("wake panel " + std::to_string(p) + " outside the strips x ages grid");
    at[static_cast<std::size_t>(q.strip) * nw + q.chord_index] = p;
  }
  wake_.cells.resize(ms);
  wake_.edge.resize(ms);
  wake_.centre.resize(ms);
  const int kk = solver_->layout().ring, least = std::min(4, nw);
  for (int m = 0; m < ms; ++m) {
    const CavityRing& r = surface_.rings[m];
    const double target = wake_extent_ * (r.edge[kk] - r.edge[kk / 2]);
    std::vector<double>& edge = wake_.edge[m];
    edge.assign(1, 0.0);
    int prev = -1;
    for (int a = 0; a < nw; ++a) {
      const int p = at[static_cast<std::size_t>(m) * nw + a];
      if (p < 0) return fail("strip " + std::to_string(m) + " lacks the wake panel of age " + std::to_string(a));
      const Panel& q = mesh.panels[p];
      // Numbering of the meshers (panel_mesher.cpp, RepanelWake, wing meshes): nodes 0-3 on the
      // edge of age a (the TE nodes of rows m, m + 1 for a = 0), nodes 1-2 on the edge of age a + 1.
      const int up0 = prev < 0 ? mesh.BladeNode(0, m) : mesh.panels[prev].nodes[1];
      const int up3 = prev < 0 ? mesh.BladeNode(0, m + 1) : mesh.panels[prev].nodes[2];
      if (!SameNode(mesh, q.nodes[0], up0) || !SameNode(mesh, q.nodes[3], up3))
        return fail("wake panel " + std::to_string(p) + " does not start on the edge of the one before it");
      const Vec3 m0 = 0.5 * (mesh.nodes[q.nodes[0]] + mesh.nodes[q.nodes[3]]);
      const Vec3 m1 = 0.5 * (mesh.nodes[q.nodes[1]] + mesh.nodes[q.nodes[2]]);
      const int c = wake_.size();
      wake_.cells[m].push_back(c);
      wake_.centre[m].push_back(edge.back() + (q.centroid - m0).norm());
      edge.push_back(wake_.centre[m].back() + (m1 - q.centroid).norm());
      wake_.tangent.push_back(q.tangent_chord);
      wake_.span_tangent.push_back(q.tangent_span);
      wake_.point.push_back(q.centroid);
      wake_.area.push_back(q.area);
      cell_panel_.push_back(p);
      cell_strip_.push_back(m);
      cell_age_.push_back(a);
      prev = p;
      if (a + 1 >= least && edge.back() >= target) break;
    }
  }
}

const CavityWakeMatrices* SteadyCavityHost::wake_matrices() const {
  if (!wake_built_) {
    wake_built_ = true;
    if (cavity_wake()) {
      auto m = std::make_unique<CavityWakeMatrices>();
      wake_status_ = BuildWakeMatrices(m.get());
      if (wake_status_.ok()) wake_matrices_ = std::move(m);
    }
  }
  return wake_matrices_.get();
}

Status SteadyCavityHost::BuildWakeMatrices(CavityWakeMatrices* out) const {
  if (!solver_->status().ok()) return solver_->status();
  const PanelMesh& mesh = solver_->mesh();
  const KeyBladeLayout& lay = solver_->layout();
  const KeyBladeMatrices& km = solver_->matrices();
  const std::vector<PanelGeometry>& geo = km.geometry;  // every body and wake panel (all active)
  const int np = static_cast<int>(mesh.panels.size()), n = lay.size(), ns = lay.strips();
  const int nc = wake_.size(), nw = mesh.wake_panels_per_strip;
  if (static_cast<int>(geo.size()) != np || static_cast<int>(km.points.size()) != n)
    return Status::Make(StatusCode::kInvalidInput, "wake matrices: the solver's panel data do not match its mesh");
  // Every blade's copy of a cell: wake panels with the cell's strip and age.
  std::vector<int> cell_at(static_cast<std::size_t>(ns) * nw, -1), copy_cell(np, -1), copy_panel;
  for (int c = 0; c < nc; ++c) cell_at[static_cast<std::size_t>(cell_strip_[c]) * nw + cell_age_[c]] = c;
  for (int p = 0; p < np; ++p) {
    const Panel& q = mesh.panels[p];
    if (q.kind != PanelKind::kWake || q.strip < 0 || q.strip >= ns || q.chord_index < 0 || q.chord_index >= nw)
      continue;
    copy_cell[p] = cell_at[static_cast<std::size_t>(q.strip) * nw + q.chord_index];
    if (copy_cell[p] >= 0) copy_panel.push_back(p);
  }
  CavityWakeMatrices& m = *out;
  m.field = 4 * kPi;
  m.dipole.resize(nc, n);
  m.source.resize(nc, n);
  m.wake.resize(nc, ns);
  m.wake_source.resize(nc, nc);
  bool finite = true;
  // Rows at the cell points: body panels onto their unknowns, wake panels onto their strips (own
  // panel: principal value of the dipole, z = 0 source), cell copies' sources onto their cells.
#pragma omp parallel
  {
    Eigen::RowVectorXd d(n), s(n), w(ns), sw(nc);
#pragma omp for schedule(dynamic, 4) reduction(&& : finite)
    for (int c = 0; c < nc; ++c) {
      d.setZero();
      s.setZero();
      w.setZero();
      sw.setZero();
      const Vec3& x = wake_.point[c];
      for (int p = 0; p < np; ++p) {
        if (mesh.panels[p].kind == PanelKind::kWake) {
          const int strip = lay.wake_strip[p];
          if (strip < 0) continue;
          const PanelInfluenceResult r =
              p == cell_panel_[c] ? PanelSelfInfluence(geo[p], false) : PanelInfluence(geo[p], x, false);
          w[strip] += r.dipole;
          if (copy_cell[p] >= 0) sw[copy_cell[p]] += r.source;
        } else if (const int u = lay.fold[p]; u >= 0) {
          const PanelInfluenceResult r = PanelInfluence(geo[p], x, false);
          d[u] += r.dipole;
          s[u] += r.source;
        }
      }
      m.dipole.row(c) = d;
      m.source.row(c) = s;
      m.wake.row(c) = w;
      m.wake_source.row(c) = sw;
      finite = finite && d.allFinite() && s.allFinite() && w.allFinite() && sw.allFinite();
    }
  }
  // S^w at the body collocation points (never on a wake panel), then A^-1 S^w.
  Eigen::MatrixXd swb(n, nc);
#pragma omp parallel
  {
    Eigen::RowVectorXd row(nc);
#pragma omp for schedule(dynamic, 16) reduction(&& : finite)
    for (int i = 0; i < n; ++i) {
      row.setZero();
      for (int p : copy_panel) row[copy_cell[p]] += PanelInfluence(geo[p], km.points[i], false).source;
      swb.row(i) = row;
      finite = finite && row.allFinite();
    }
  }
  if (!finite) return Status::Make(StatusCode::kNumericalError, "non-finite wake-cell influence coefficient");
  // A^-1 S^w in blocks of columns, one block per OpenMP task (the LU solve is const; Eigen single
  // threaded inside): the back-substitutions (2 N^2 cells flops) are half the build on one thread.
  m.response.resize(n, nc);
  {
    ScopedEigenSingleThread one;
    constexpr int kBlock = 64;
    const int blocks = (nc + kBlock - 1) / kBlock;
#pragma omp parallel for schedule(dynamic, 1)
    for (int b = 0; b < blocks; ++b) {
      const int c0 = b * kBlock, w = std::min(kBlock, nc - c0);
      m.response.middleCols(c0, w) = solver_->lu().solve(swb.middleCols(c0, w));
    }
  }
  if (!m.response.allFinite()) return Status::Make(StatusCode::kNumericalError, "A^-1 S^w not finite");
  return Status::Ok();
}

}  // namespace hf

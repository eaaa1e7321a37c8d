#include "solver/bem/propeller_influence.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "parametrization/core/error.hpp"

namespace hf {

namespace {

bool IsBody(PanelKind k) {
  return k == PanelKind::kBlade || k == PanelKind::kTipCap || k == PanelKind::kRootCap ||
         k == PanelKind::kHub;
}

}  // namespace

Status MakeKeyBladeLayout(const PanelMesh& mesh, KeyBladeLayout* layout) {
  KeyBladeLayout& l = *layout;
  l = KeyBladeLayout{};
  if (!mesh.trailing_edge_closed)
    return Status::Make(StatusCode::kInvalidInput, "key-blade solver needs a sharp trailing edge");
  if (mesh.wake_panels_per_strip < 1)
    return Status::Make(StatusCode::kInvalidInput, "mesh has no trailing wake (a wake of at least one panel is needed)");
  l.ring = mesh.ring_nodes;
  l.spanwise = mesh.spanwise_panels;
  if (l.ring < 4 || l.spanwise < 2)
    return Status::Make(StatusCode::kInvalidInput, "mesh too coarse: K = " + std::to_string(l.ring) +
                                                       ", MR = " + std::to_string(l.spanwise));
  const int np = static_cast<int>(mesh.panels.size());
  l.fold.assign(np, -1);
  l.wake_strip.assign(np, -1);
  l.grid.assign(static_cast<std::size_t>(l.ring) * l.spanwise, -1);
  std::map<std::tuple<int, int, int>, int> key;
  for (int p = 0; p < np; ++p) {
    const Panel& q = mesh.panels[p];
    if (q.blade != 0 || !IsBody(q.kind)) continue;
    const int u = static_cast<int>(l.unknown_panel.size());
    l.unknown_panel.push_back(p);
    l.fold[p] = u;
    key[{static_cast<int>(q.kind), q.strip, q.chord_index}] = u;
    if (q.kind == PanelKind::kBlade) {
      if (q.chord_index < 0 || q.chord_index >= l.ring || q.strip < 0 || q.strip >= l.spanwise)
        return Status::Make(StatusCode::kInvalidInput, "blade panel outside the K x MR grid");
      l.grid[static_cast<std::size_t>(q.strip) * l.ring + q.chord_index] = u;
    }
  }
  for (int g : l.grid)
    if (g < 0) return Status::Make(StatusCode::kInvalidInput, "key blade grid incomplete");
  for (int p = 0; p < np; ++p) {
    const Panel& q = mesh.panels[p];
    if (q.kind == PanelKind::kWake) {
      if (q.strip < 0 || q.strip >= l.spanwise)
        return Status::Make(StatusCode::kInvalidInput, "wake strip index outside 0..MR-1");
      l.wake_strip[p] = q.strip;
      continue;
    }
    if (q.blade == 0 || !IsBody(q.kind)) continue;
    const auto it = key.find({static_cast<int>(q.kind), q.strip, q.chord_index});
    if (it == key.end())
      return Status::Make(StatusCode::kInvalidInput,
                          "panel " + std::to_string(p) + " of blade " + std::to_string(q.blade) +
                              " has no key-blade counterpart");
    l.fold[p] = it->second;
  }
  l.te_face.resize(l.spanwise);
  l.te_back.resize(l.spanwise);
  for (int j = 0; j < l.spanwise; ++j) {
    l.te_face[j] = l.grid[static_cast<std::size_t>(j) * l.ring + 0];
    l.te_back[j] = l.grid[static_cast<std::size_t>(j) * l.ring + l.ring - 1];
  }
  return Status::Ok();
}

Status RepanelWake(const PanelMesh& mesh, const WakeRepanelOptions& options, PanelMesh* out) {
  const int nw = mesh.wake_panels_per_strip, mr = mesh.spanwise_panels, z = mesh.blades;
  if (nw < 1) return Status::Make(StatusCode::kInvalidInput, "mesh has no wake to re-panel");
  if (!(options.growth >= 1.0) || !(options.max_angle_deg > 0) || !(options.first_ratio > 0))
    return Status::Make(StatusCode::kInvalidInput, "wake re-panelling: growth >= 1, max angle > 0, first ratio > 0");
  // Row start nodes and the first mesh wake node of every (blade, row).
  std::vector<int> first(static_cast<std::size_t>(z) * (mr + 1), -1), start(first.size(), -1);
  for (const Panel& p : mesh.panels) {
    if (p.kind != PanelKind::kWake || p.chord_index != 0) continue;
    const std::size_t r0 = static_cast<std::size_t>(p.blade) * (mr + 1) + p.strip;
    start[r0] = p.nodes[0];
    first[r0] = p.nodes[1];
    start[r0 + 1] = p.nodes[3];
    first[r0 + 1] = p.nodes[2];
  }
  for (int v : first)
    if (v < 0) return Status::Make(StatusCode::kInvalidInput, "wake rows incomplete");
  auto angle = [](const Vec3& x) { return std::atan2(x[2], x[1]); };
  auto radius = [](const Vec3& x) { return std::hypot(x[1], x[2]); };
  // Mesh panel angle and helix rates of the key blade's rows.
  const Vec3 &a0 = mesh.nodes[start[0]], &a1 = mesh.nodes[first[0]];
  double dpsi_mesh = std::remainder(angle(a1) - angle(a0), 2 * kPi);
  if (!(dpsi_mesh > 0)) return Status::Make(StatusCode::kInvalidInput, "wake does not trail towards +theta");
  const double total = options.revolutions > 0 ? options.revolutions * 2 * kPi : nw * dpsi_mesh;
  double mean_first = 0;
  for (int j = 0; j <= mr; ++j) {
    const Vec3 &p0 = mesh.nodes[start[j]], &p1 = mesh.nodes[first[j]];
    const double r = radius(p0), rate = std::hypot(r, (p1[0] - p0[0]) / dpsi_mesh);
    const double te = (mesh.nodes[mesh.BladeNode(1, j, 0)] - p0).norm();
    mean_first += options.first_ratio * te / rate / (mr + 1);
  }
  std::vector<double> psi{0.0};
  double d = std::min(mean_first, options.max_angle_deg * kPi / 180);
  while (psi.back() < total - 1e-12) {
    psi.push_back(std::min(total, psi.back() + d));
    d = std::min(d * options.growth, options.max_angle_deg * kPi / 180);
  }
  const int na = static_cast<int>(psi.size()) - 1;
  PanelMesh& m = *out;
  m = mesh;
  m.panels.erase(std::remove_if(m.panels.begin(), m.panels.end(),
                                [](const Panel& p) { return p.kind == PanelKind::kWake; }),
                 m.panels.end());
  m.wake_panels_per_strip = na;
  for (int b = 0; b < z; ++b) {
    std::vector<std::vector<int>> w(mr + 1, std::vector<int>(na + 1));
    for (int j = 0; j <= mr; ++j) {
      const std::size_t row = static_cast<std::size_t>(b) * (mr + 1) + j;
      const Vec3 p0 = mesh.nodes[start[row]], p1 = mesh.nodes[first[row]];
      const double r = radius(p0), th = angle(p0), dxdpsi = (p1[0] - p0[0]) / dpsi_mesh;
      w[j][0] = start[row];
      for (int a = 1; a <= na; ++a) {
        m.nodes.push_back(Vec3(p0[0] + dxdpsi * psi[a], r * std::cos(th + psi[a]), r * std::sin(th + psi[a])));
        w[j][a] = static_cast<int>(m.nodes.size()) - 1;
      }
    }
    for (int j = 0; j < mr; ++j)
      for (int a = 0; a < na; ++a) {
        Panel p;
        p.nodes = {w[j][a], w[j][a + 1], w[j + 1][a + 1], w[j + 1][a]};
        p.kind = PanelKind::kWake;
        p.side = PanelSide::kWake;
        p.blade = b;
        p.strip = j;
        p.chord_index = a;
        m.panels.push_back(p);
      }
  }
  UpdatePanelGeometry(m);
  return Status::Ok();
}

Status AssembleKeyBladeMatrices(const PanelMesh& mesh, const KeyBladeLayout& layout,
                                KeyBladeMatrices* out) {
  KeyBladeMatrices& m = *out;
  const int np = static_cast<int>(mesh.panels.size());
  const int n = layout.size(), ns = layout.strips();
  // Panels that take part (body panels of all blades and wake panels).
  std::vector<int> active;
  active.reserve(np);
  for (int p = 0; p < np; ++p)
    if (layout.fold[p] >= 0 || layout.wake_strip[p] >= 0) active.push_back(p);
  m.geometry.assign(np, PanelGeometry{});
  for (int p : active) {
    const Panel& q = mesh.panels[p];
    std::array<Vec3, 4> c;
    for (int a = 0; a < 4; ++a) {
      c[a] = mesh.nodes[q.nodes[a]];
      if (!c[a].allFinite())
        return Status::Make(StatusCode::kInvalidInput, "non-finite node in panel " + std::to_string(p));
    }
    try {
      m.geometry[p] = MakePanelGeometry(c);
    } catch (const Error& e) {
      return Status::Make(StatusCode::kInvalidInput,
                          "panel " + std::to_string(p) + " (kind " + std::to_string(static_cast<int>(q.kind)) +
                              "): " + e.what());
    }
  }
  m.points.resize(n);
  for (int u = 0; u < n; ++u) m.points[u] = m.geometry[layout.unknown_panel[u]].center;
  m.dipole.setZero(n, n);
  m.source.setZero(n, n);
  m.wake.setZero(n, ns);
  bool finite = true;
#pragma omp parallel
  {
    std::vector<double> d_row(n), s_row(n), w_row(ns);
#pragma omp for schedule(dynamic, 4) reduction(&& : finite)
    for (int i = 0; i < n; ++i) {
      std::fill(d_row.begin(), d_row.end(), 0.0);
      std::fill(s_row.begin(), s_row.end(), 0.0);
      std::fill(w_row.begin(), w_row.end(), 0.0);
      const Vec3 p = m.points[i];
      const int self = layout.unknown_panel[i];
      for (int j : active) {
        const PanelInfluenceResult r = j == self ? PanelSelfInfluence(m.geometry[j], false)
                                                 : PanelInfluence(m.geometry[j], p, false);
        const int u = layout.fold[j];
        if (u >= 0) {
          d_row[u] += r.dipole;
          s_row[u] += r.source;
        } else {
          w_row[layout.wake_strip[j]] += r.dipole;
        }
      }
      for (int u = 0; u < n; ++u) {
        m.dipole(i, u) = d_row[u];
        m.source(i, u) = s_row[u];
        finite = finite && std::isfinite(d_row[u]) && std::isfinite(s_row[u]);
      }
      for (int s = 0; s < ns; ++s) {
        m.wake(i, s) = w_row[s];
        finite = finite && std::isfinite(w_row[s]);
      }
    }
  }
  m.evaluations = static_cast<long long>(n) * static_cast<long long>(active.size());
  if (!finite) return Status::Make(StatusCode::kNumericalError, "non-finite influence coefficient");
  return Status::Ok();
}

}  // namespace hf

#include "tests/support/body_meshes.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

/// A panel with every geometric field zeroed (UpdatePanelGeometry fills them).
Panel BlankPanel() {
  Panel p;
  p.centroid = p.normal = p.tangent_chord = p.tangent_span = Vec3::Zero();
  return p;
}

}  // namespace

PanelMesh MakeCubeSphereMesh(double radius, int n, CubeSphereMapping mapping) {
  HF_INPUT_CHECK(n >= 1, "n", "cube-sphere needs n >= 1 panels per face edge, got " << n);
  HF_INPUT_CHECK(radius > 0.0, "radius", "cube-sphere radius must be > 0, got " << radius);
  PanelMesh mesh;
  std::map<std::tuple<int, int, int>, int> lattice_to_node;
  auto node_of = [&](const std::array<int, 3>& ijk) {
    const auto key = std::make_tuple(ijk[0], ijk[1], ijk[2]);
    auto it = lattice_to_node.find(key);
    if (it != lattice_to_node.end()) return it->second;
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const double u = 2.0 * ijk[k] / n - 1.0;
      p[k] = mapping == CubeSphereMapping::kEquiangular ? std::tan(0.25 * kPi * u) : u;
    }
    const int id = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(radius * p.normalized());
    lattice_to_node.emplace(key, id);
    return id;
  };
  // Faces: (normal axis, sign, u axis, v axis) with e_u x e_v = outward normal.
  struct Face {
    int axis, sign, u, v;
  };
  const Face faces[6] = {{0, +1, 1, 2}, {0, -1, 2, 1}, {1, +1, 2, 0},
                         {1, -1, 0, 2}, {2, +1, 0, 1}, {2, -1, 1, 0}};
  for (int f = 0; f < 6; ++f) {
    const Face& fc = faces[f];
    auto corner = [&](int i, int j) {
      std::array<int, 3> ijk{};
      ijk[fc.axis] = fc.sign > 0 ? n : 0;
      ijk[fc.u] = i;
      ijk[fc.v] = j;
      return node_of(ijk);
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Panel p = BlankPanel();
        p.nodes = {corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)};
        p.strip = f * n + j;
        p.chord_index = i;
        mesh.panels.push_back(p);
      }
  }
  UpdatePanelGeometry(mesh);
  return mesh;
}

PanelMesh MakeHemisphereMesh(double radius, int n, CubeSphereMapping mapping) {
  HF_INPUT_CHECK(n >= 2 && n % 2 == 0, "n",
                 "hemisphere needs an even n >= 2 panels per cube-face edge, got " << n);
  const PanelMesh full = MakeCubeSphereMesh(radius, n, mapping);
  // With n even no panel straddles y = 0: a panel's nodes are all y >= 0 or all y <= 0, and the
  // midline nodes have y = 0 exactly. Keep the panels above, renumber their nodes.
  PanelMesh mesh;
  std::vector<int> new_id(full.nodes.size(), -1);
  for (const Panel& p : full.panels) {
    if (!(p.centroid.y() > 0.0)) continue;
    Panel q = p;
    for (int& v : q.nodes) {
      if (new_id[v] < 0) {
        new_id[v] = static_cast<int>(mesh.nodes.size());
        mesh.nodes.push_back(full.nodes[v]);
      }
      v = new_id[v];
    }
    mesh.panels.push_back(q);
  }
  UpdatePanelGeometry(mesh);
  return mesh;
}

PanelMesh MakeEllipsoidCubeMesh(double a, double b, double c, int n, CubeSphereMapping mapping) {
  HF_INPUT_CHECK(a > 0.0 && b > 0.0 && c > 0.0, "semi_axes",
                 "ellipsoid semi-axes must be > 0, got " << a << ", " << b << ", " << c);
  PanelMesh mesh = MakeCubeSphereMesh(1.0, n, mapping);
  for (auto& x : mesh.nodes) x = Vec3(a * x.x(), b * x.y(), c * x.z());
  UpdatePanelGeometry(mesh);
  return mesh;
}

PanelMesh MakeSpheroidMesh(double a, double b, int n_axial, int n_circ) {
  HF_INPUT_CHECK(n_axial >= 2, "n_axial", "spheroid needs n_axial >= 2, got " << n_axial);
  HF_INPUT_CHECK(n_circ >= 3, "n_circ", "spheroid needs n_circ >= 3, got " << n_circ);
  HF_INPUT_CHECK(a > 0.0 && b > 0.0, "semi_axes",
                 "spheroid semi-axes must be > 0, got " << a << ", " << b);
  PanelMesh mesh;
  // Node (i, k): i = 0 (x = -a pole) .. n_axial (x = +a pole), k = 0..n_circ-1.
  mesh.nodes.push_back(Vec3(-a, 0.0, 0.0));
  for (int i = 1; i < n_axial; ++i) {
    const double t = kPi * i / n_axial;
    for (int k = 0; k < n_circ; ++k) {
      const double ph = kTwoPi * k / n_circ;
      mesh.nodes.push_back(
          Vec3(-a * std::cos(t), b * std::sin(t) * std::cos(ph), b * std::sin(t) * std::sin(ph)));
    }
  }
  mesh.nodes.push_back(Vec3(a, 0.0, 0.0));
  const int last = static_cast<int>(mesh.nodes.size()) - 1;
  auto node = [&](int i, int k) {
    if (i == 0) return 0;
    if (i == n_axial) return last;
    return 1 + (i - 1) * n_circ + (k % n_circ);
  };
  for (int i = 0; i < n_axial; ++i)
    for (int k = 0; k < n_circ; ++k) {
      Panel p = BlankPanel();
      // x increasing along i, angle increasing along k: (i,k), (i,k+1), (i+1,k+1), (i+1,k)
      // gives (x3 - x1) x (x4 - x2) = 2 e_phi x e_x = outward.
      p.nodes = {node(i, k), node(i, k + 1), node(i + 1, k + 1), node(i + 1, k)};
      p.strip = i;
      p.chord_index = k;
      mesh.panels.push_back(p);
    }
  UpdatePanelGeometry(mesh);
  return mesh;
}

}  // namespace hf

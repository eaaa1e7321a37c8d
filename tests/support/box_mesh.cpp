#include "tests/support/box_mesh.hpp"

#include <array>
#include <cmath>
#include <map>
#include <random>

#include "parametrization/core/error.hpp"
#include "parametrization/core/shape_functions.hpp"

namespace hf {

SolidMesh BuildBoxMesh(const BoxMeshOptions& o) {
  HF_VERIFY(o.nx >= 1 && o.ny >= 1 && o.nz >= 1, "box mesh needs nx, ny, nz >= 1");
  HF_VERIFY(o.length > 0 && o.width > 0 && o.height > 0, "box mesh needs positive dimensions");
  HF_VERIFY(o.perturbation >= 0.0 && o.perturbation < 0.25, "perturbation must be in [0, 0.25)");
  const bool quadratic = o.type == ElementType::kHex20 || o.type == ElementType::kWedge15;
  const bool wedge = o.type == ElementType::kWedge15 || o.type == ElementType::kWedge6;
  // Lattice with 2 steps per cell; cell corners at even indices.
  const int mx = 2 * o.nx, my = 2 * o.ny, mz = 2 * o.nz;
  const double hx = o.length / mx, hy = o.width / my, hz = o.height / mz;
  auto lin = [&](int i, int j, int k) { return (k * (my + 1) + j) * (mx + 1) + i; };
  // Corner positions (even lattice points), perturbed in the interior.
  std::vector<Vec3> corner((mx + 1) * (my + 1) * (mz + 1));
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double amp = o.perturbation * 2.0 * std::min({hx, hy, hz});
  for (int k = 0; k <= mz; k += 2)
    for (int j = 0; j <= my; j += 2)
      for (int i = 0; i <= mx; i += 2) {
        Vec3 p(i * hx, j * hy, k * hz);
        const bool interior_x = i > 0 && i < mx, interior_y = j > 0 && j < my, interior_z = k > 0 && k < mz;
        // Perturb in each direction in which the point is interior (keeps the box faces planar).
        const double dx = u(rng), dy = u(rng), dz = u(rng);
        if (amp > 0) {
          if (interior_x) p.x() += amp * dx;
          if (interior_y) p.y() += amp * dy;
          if (interior_z) p.z() += amp * dz;
        }
        corner[lin(i, j, k)] = p;
      }
  SolidMesh mesh;
  mesh.quadratic = quadratic;
  mesh.element_kind = o.element_kind;
  mesh.layers = o.nz;
  std::map<int, int> id_of;  // lattice index -> node id
  auto node = [&](int i, int j, int k) -> int {
    const int key = lin(i, j, k);
    auto it = id_of.find(key);
    if (it != id_of.end()) return it->second;
    // Position: midpoint of the two corners along the odd directions; for two odd directions
    // (xy-face centre, only used by the wedge diagonals) the midpoint of the (-,-)-(+,+) diagonal.
    Vec3 p;
    const int oi = i % 2, oj = j % 2, ok = k % 2;
    HF_VERIFY(oi + oj + ok <= 2 && !(ok && (oi || oj)), "internal: unexpected lattice point");
    p = 0.5 * (corner[lin(i - oi, j - oj, k - ok)] + corner[lin(i + oi, j + oj, k + ok)]);
    const int id = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(p);
    id_of[key] = id;
    return id;
  };
  const Eigen::MatrixXd& hc = Hex20NodeCoords();
  for (int ck = 0; ck < o.nz; ++ck)
    for (int cj = 0; cj < o.ny; ++cj)
      for (int ci = 0; ci < o.nx; ++ci) {
        const int i0 = 2 * ci, j0 = 2 * cj, k0 = 2 * ck;
        auto at = [&](int di, int dj, int dk) { return node(i0 + di, j0 + dj, k0 + dk); };
        if (!wedge) {
          SolidElement e;
          e.type = o.type;
          e.chord_index = ci;
          e.strip = cj;
          e.layer = ck;
          const int n = quadratic ? 20 : 8;
          for (int a = 0; a < n; ++a)
            e.nodes.push_back(at(static_cast<int>(hc(a, 0)) + 1, static_cast<int>(hc(a, 1)) + 1,
                                 static_cast<int>(hc(a, 2)) + 1));
          mesh.elements.push_back(std::move(e));
        } else {
          // Offsets (di, dj) in the xy plane of the triangle corners of wedges A and B.
          const std::array<std::array<int, 2>, 3> tri[2] = {{{{0, 0}, {2, 0}, {2, 2}}}, {{{0, 0}, {2, 2}, {0, 2}}}};
          for (int w = 0; w < 2; ++w) {
            SolidElement e;
            e.type = o.type;
            e.chord_index = ci;
            e.strip = cj;
            e.layer = ck;
            const auto& t = tri[w];
            for (int dk : {0, 2})
              for (int c = 0; c < 3; ++c) e.nodes.push_back(at(t[c][0], t[c][1], dk));
            if (quadratic) {
              for (int dk : {0, 2})
                for (int c = 0; c < 3; ++c) {
                  const auto& p = t[c];
                  const auto& q = t[(c + 1) % 3];
                  e.nodes.push_back(at((p[0] + q[0]) / 2, (p[1] + q[1]) / 2, dk));
                }
              for (int c = 0; c < 3; ++c) e.nodes.push_back(at(t[c][0], t[c][1], 1));
            }
            mesh.elements.push_back(std::move(e));
          }
        }
      }
  if (o.clamp_x0) {
    for (int a = 0; a < static_cast<int>(mesh.nodes.size()); ++a)
      if (std::abs(mesh.nodes[a].x()) < 1e-12 * o.length) mesh.clamped_nodes.push_back(a);
  }
  return mesh;
}

std::vector<int> BoxBoundaryNodes(const SolidMesh& mesh, const BoxMeshOptions& o) {
  const double tol = 1e-9 * std::max({o.length, o.width, o.height});
  std::vector<int> out;
  for (int a = 0; a < static_cast<int>(mesh.nodes.size()); ++a) {
    const Vec3& p = mesh.nodes[a];
    if (std::abs(p.x()) < tol || std::abs(p.x() - o.length) < tol || std::abs(p.y()) < tol ||
        std::abs(p.y() - o.width) < tol || std::abs(p.z()) < tol || std::abs(p.z() - o.height) < tol)
      out.push_back(a);
  }
  return out;
}

}  // namespace hf

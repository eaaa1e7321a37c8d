#include "solver/fem/assembler.hpp"

#include <Eigen/SparseCore>
#include <algorithm>
#include <exception>
#include <limits>
#include <string>

#include "parametrization/core/error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hf {


DofMap::DofMap(int num_nodes, const std::vector<int>& constrained_nodes) : equation_(3 * num_nodes, 0) {
  for (int n : constrained_nodes) {
    HF_VERIFY(n >= 0 && n < num_nodes, "constrained node " << n << " out of range [0, " << num_nodes << ")");
    for (int d = 0; d < 3; ++d) equation_[3 * n + d] = -1;
  }
  num_free_ = 0;
  for (int& e : equation_) e = e < 0 ? -1 : num_free_++;
}

Eigen::VectorXd DofMap::Expand(const Eigen::VectorXd& free, const Eigen::VectorXd* prescribed) const {
  HF_VERIFY(free.size() == num_free_, "Expand: size " << free.size() << " != " << num_free_);
  Eigen::VectorXd full(num_total());
  for (int i = 0; i < num_total(); ++i)
    full[i] = equation_[i] >= 0 ? free[equation_[i]] : (prescribed ? (*prescribed)[i] : 0.0);
  return full;
}

Eigen::VectorXd DofMap::Restrict(const Eigen::VectorXd& full) const {
  HF_VERIFY(full.size() == num_total(), "Restrict: size " << full.size() << " != " << num_total());
  Eigen::VectorXd free(num_free_);
  for (int i = 0; i < num_total(); ++i)
    if (equation_[i] >= 0) free[equation_[i]] = full[i];
  return free;
}

Assembler::Assembler(const SolidMesh& mesh, const Material& material)
    : Assembler(mesh, material, mesh.clamped_nodes) {}

Assembler::Assembler(const SolidMesh& mesh, const Material& material, const std::vector<int>& constrained_nodes)
    : mesh_(mesh), material_(material) {
  const int nn = static_cast<int>(mesh.nodes.size());
  for (int n : constrained_nodes)
    HF_INPUT_CHECK(n >= 0 && n < nn, "clamped_nodes",
                   "clamped node " << n << " out of range [0, " << nn << ")");
  dofs_ = DofMap(nn, constrained_nodes);
  formulation_.reserve(mesh.elements.size());
  for (const SolidElement& e : mesh.elements) formulation_.push_back(FormulationFor(e.type, mesh.element_kind));
  Validate();
  BuildPattern();
}

void Assembler::Validate() const {
  const int nn = static_cast<int>(mesh_.nodes.size());
  for (int e = 0; e < num_elements(); ++e) {
    const std::string key = "elements[" + std::to_string(e) + "]";
    const SolidElement& el = mesh_.elements[e];
    const Formulation f = formulation_[e];
    HF_INPUT_CHECK(static_cast<int>(el.nodes.size()) == NodeCount(f), key,
                   "element " << e << " (" << Name(f) << ") has " << el.nodes.size() << " nodes, expected "
                              << NodeCount(f));
    for (int n : el.nodes)
      HF_INPUT_CHECK(n >= 0 && n < nn, key, "element " << e << " references node " << n << " out of range [0, "
                                                        << nn << ")");
    const double det = MinDetJ(f, ElementCoords(e));
    HF_INPUT_CHECK(det > 0.0, key,
                   "element " << e << " (" << Name(f) << ") has a non-positive Jacobian (min det J = " << det
                              << " m^3): inverted or badly distorted element, or wrong node order");
  }
}

Eigen::MatrixX3d Assembler::ElementCoords(int e) const {
  const auto& nodes = mesh_.elements[e].nodes;
  Eigen::MatrixX3d X(nodes.size(), 3);
  for (std::size_t a = 0; a < nodes.size(); ++a) X.row(a) = mesh_.nodes[nodes[a]].transpose();
  return X;
}

Eigen::VectorXd Assembler::Gather(int e, const Eigen::VectorXd& full) const {
  const auto& nodes = mesh_.elements[e].nodes;
  Eigen::VectorXd ue(3 * nodes.size());
  for (std::size_t a = 0; a < nodes.size(); ++a) ue.segment<3>(3 * a) = full.segment<3>(3 * nodes[a]);
  return ue;
}

// Sparsity pattern of the free-DOF matrices. The DofMap constrains whole nodes and numbers the free
// DOFs node by node, so a free node owns three consecutive equations whose columns have the same
// rows: three rows per adjacent free node, in node order. Entry (3a + i, 3b + j) of element block
// (a, b) sits at block_pos[...] + j * column_length(b) + i in the values array.
struct Assembler::Pattern {
  int n = 0;                             // free DOFs
  std::vector<int> node_first;           // first equation of a node, -1 if constrained
  std::vector<int> adj_outer, adj;       // sorted free neighbours (incl. itself) of each node
  std::vector<int> col_start;            // per node: offset of its first column in the values
  std::vector<std::size_t> elem_offset;  // per element: start of its n_e x n_e block positions
  std::vector<int> block_pos;            // [b * n_e + a]: offset of (row 3a, col 3b), -1 if a or b constrained
  std::vector<std::vector<int>> colours;  // element colours for the parallel scatter
  Eigen::Index nnz = 0;

  int ColumnLength(int node) const { return 3 * (adj_outer[node + 1] - adj_outer[node]); }

  // Zero matrix with the pattern (row indices generated from the node adjacency).
  SparseMatrix Zero() const {
    SparseMatrix A(n, n);
    A.resizeNonZeros(nnz);
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    outer[0] = 0;
    const int nn = static_cast<int>(node_first.size());
    for (int b = 0; b < nn; ++b) {
      const int c = node_first[b];
      if (c < 0) continue;
      const int len = ColumnLength(b);
      for (int j = 0; j < 3; ++j) {
        int* col = inner + col_start[b] + j * len;
        for (int k = adj_outer[b], r = 0; k < adj_outer[b + 1]; ++k, r += 3) {
          const int e = node_first[adj[k]];
          col[r] = e;
          col[r + 1] = e + 1;
          col[r + 2] = e + 2;
        }
        outer[c + j + 1] = col_start[b] + (j + 1) * len;
      }
    }
    std::fill(A.valuePtr(), A.valuePtr() + nnz, 0.0);
    return A;
  }
};

void Assembler::BuildPattern() {
  auto p = std::make_shared<Pattern>();
  const int nn = static_cast<int>(mesh_.nodes.size());
  const int ne = num_elements();
  p->n = dofs_.num_free();
  p->node_first.assign(static_cast<std::size_t>(nn), -1);
  for (int a = 0; a < nn; ++a) {
    const int e0 = dofs_.Equation(a, 0);
    HF_VERIFY((e0 < 0 && dofs_.Equation(a, 1) < 0 && dofs_.Equation(a, 2) < 0) ||
                  (e0 >= 0 && dofs_.Equation(a, 1) == e0 + 1 && dofs_.Equation(a, 2) == e0 + 2),
              "Assembler: the DOFs of node " << a << " are neither all free (consecutive) nor all constrained");
    p->node_first[a] = e0;
  }
  // Node -> elements.
  std::vector<int> ne_outer(static_cast<std::size_t>(nn) + 1, 0), ne_list;
  for (const SolidElement& el : mesh_.elements)
    for (int a : el.nodes) ++ne_outer[a + 1];
  for (int a = 0; a < nn; ++a) ne_outer[a + 1] += ne_outer[a];
  ne_list.resize(static_cast<std::size_t>(ne_outer[nn]));
  {
    std::vector<int> fill(ne_outer.begin(), ne_outer.end() - 1);
    for (int e = 0; e < ne; ++e)
      for (int a : mesh_.elements[e].nodes) ne_list[fill[a]++] = e;
  }
  // Free neighbours of each free node, sorted (node order = equation order).
  std::vector<int> mark(static_cast<std::size_t>(nn), -1);
  p->adj_outer.assign(static_cast<std::size_t>(nn) + 1, 0);
  for (int b = 0; b < nn; ++b) {
    const std::size_t begin = p->adj.size();
    if (p->node_first[b] >= 0) {
      for (int k = ne_outer[b]; k < ne_outer[b + 1]; ++k)
        for (int a : mesh_.elements[ne_list[k]].nodes)
          if (p->node_first[a] >= 0 && mark[a] != b) {
            mark[a] = b;
            p->adj.push_back(a);
          }
      std::sort(p->adj.begin() + static_cast<std::ptrdiff_t>(begin), p->adj.end());
    }
    p->adj_outer[b + 1] = static_cast<int>(p->adj.size());
  }
  // Column offsets.
  p->col_start.assign(static_cast<std::size_t>(nn), 0);
  Eigen::Index pos = 0;
  for (int b = 0; b < nn; ++b) {
    p->col_start[b] = static_cast<int>(pos);
    if (p->node_first[b] >= 0) pos += 3 * static_cast<Eigen::Index>(p->ColumnLength(b));
  }
  HF_VERIFY(pos <= std::numeric_limits<int>::max(), "Assembler: " << pos << " nonzeros overflow int indices");
  p->nnz = pos;
  // Element block positions.
  p->elem_offset.resize(static_cast<std::size_t>(ne) + 1);
  p->elem_offset[0] = 0;
  for (int e = 0; e < ne; ++e) {
    const std::size_t m = mesh_.elements[e].nodes.size();
    p->elem_offset[e + 1] = p->elem_offset[e] + m * m;
  }
  p->block_pos.resize(p->elem_offset[ne]);
  for (int e = 0; e < ne; ++e) {
    const auto& nodes = mesh_.elements[e].nodes;
    const int m = static_cast<int>(nodes.size());
    int* bp = p->block_pos.data() + p->elem_offset[e];
    for (int b = 0; b < m; ++b) {
      const int nb = nodes[b];
      const int* first = p->adj.data() + p->adj_outer[nb];
      const int* last = p->adj.data() + p->adj_outer[nb + 1];
      for (int a = 0; a < m; ++a) {
        int q = -1;
        if (p->node_first[nb] >= 0 && p->node_first[nodes[a]] >= 0) {
          q = p->col_start[nb] + 3 * static_cast<int>(std::lower_bound(first, last, nodes[a]) - first);
        }
        bp[b * m + a] = q;
      }
    }
  }
  // Greedy colouring: an element takes the smallest colour not used by an element sharing a node.
  std::vector<int> colour(static_cast<std::size_t>(ne), -1);
  std::vector<int> seen;  // seen[c] == e: colour c is taken by a neighbour of e
  for (int e = 0; e < ne; ++e) {
    for (int a : mesh_.elements[e].nodes)
      for (int k = ne_outer[a]; k < ne_outer[a + 1]; ++k) {
        const int c = colour[ne_list[k]];
        if (c >= 0) seen[c] = e;
      }
    int c = 0;
    while (c < static_cast<int>(seen.size()) && seen[c] == e) ++c;
    if (c == static_cast<int>(seen.size())) {
      seen.push_back(-1);
      p->colours.emplace_back();
    }
    colour[e] = c;
    p->colours[c].push_back(e);
  }
  pattern_ = std::move(p);
}

template <typename Kernel>
SparseMatrix Assembler::AssembleMatrix(Kernel&& kernel) const {
  const Pattern& pat = *pattern_;
  SparseMatrix A = pat.Zero();
  double* values = A.valuePtr();
  std::exception_ptr error;
  const auto scatter = [&](int e) {
    const Eigen::MatrixXd Ke = kernel(e);
    const auto& nodes = mesh_.elements[e].nodes;
    const int m = static_cast<int>(nodes.size());
    const int* bp = pat.block_pos.data() + pat.elem_offset[e];
    for (int b = 0; b < m; ++b) {
      if (pat.node_first[nodes[b]] < 0) continue;
      const int len = pat.ColumnLength(nodes[b]);
      for (int j = 0; j < 3; ++j) {
        const double* kcol = Ke.col(3 * b + j).data();
        double* vcol = values + j * len;
        for (int a = 0; a < m; ++a) {
          const int q = bp[b * m + a];
          if (q < 0) continue;
          double* v = vcol + q;
          v[0] += kcol[3 * a];
          v[1] += kcol[3 * a + 1];
          v[2] += kcol[3 * a + 2];
        }
      }
    }
  };
  const auto guarded = [&](int e) {
    try {
      scatter(e);
    } catch (...) {
#pragma omp critical(hf_fem_assembly_error)
      if (!error) error = std::current_exception();
    }
  };
#ifdef _OPENMP
  const bool parallel = omp_get_max_threads() > 1 && !omp_in_parallel();
#else
  const bool parallel = false;
#endif
  if (!parallel) {
    for (int e = 0; e < num_elements(); ++e) guarded(e);  // element order: best locality
  } else {
#pragma omp parallel
    for (const std::vector<int>& c : pat.colours) {
      const int nc = static_cast<int>(c.size());
#pragma omp for schedule(dynamic, 8)
      for (int k = 0; k < nc; ++k) guarded(c[k]);
    }
  }
  if (error) std::rethrow_exception(error);
  return A;
}

template <typename Kernel>
Eigen::VectorXd Assembler::AssembleVector(Kernel&& kernel) const {
  // Element vectors in parallel, scattered in element order: the sum is bitwise the same for any
  // number of threads (a resumed optimisation replays its evaluations exactly).
  const int ne = num_elements();
  std::vector<Eigen::VectorXd> element(static_cast<std::size_t>(ne));
  std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 8)
  for (int e = 0; e < ne; ++e) {
    try {
      element[static_cast<std::size_t>(e)] = kernel(e);
    } catch (...) {
#pragma omp critical(hf_fem_assembly_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(dofs_.num_free());
  for (int e = 0; e < ne; ++e) {
    const Eigen::VectorXd& fe = element[static_cast<std::size_t>(e)];
    if (fe.size() == 0) continue;
    const auto& nodes = mesh_.elements[e].nodes;
    for (int a = 0; a < static_cast<int>(3 * nodes.size()); ++a) {
      const int eq = dofs_.Equation(3 * nodes[a / 3] + a % 3);
      if (eq >= 0) out[eq] += fe[a];
    }
  }
  return out;
}

SparseMatrix Assembler::Stiffness() const {
  return AssembleMatrix([&](int e) { return ElementStiffness(formulation_[e], ElementCoords(e), material_); });
}

SparseMatrix Assembler::Mass() const {
  return AssembleMatrix([&](int e) { return ElementMass(formulation_[e], ElementCoords(e), material_); });
}

SparseMatrix Assembler::ProjectedMass(const Eigen::Vector3d& axis) const {
  return AssembleMatrix(
      [&](int e) { return ElementProjectedMass(formulation_[e], ElementCoords(e), material_, axis); });
}

SparseMatrix Assembler::GeometricStiffness(const std::vector<std::vector<Vector6d>>& prestress) const {
  HF_VERIFY(static_cast<int>(prestress.size()) == num_elements(),
            "prestress given for " << prestress.size() << " elements, mesh has " << num_elements());
  return AssembleMatrix(
      [&](int e) { return ElementGeometricStiffness(formulation_[e], ElementCoords(e), prestress[e]); });
}

Eigen::VectorXd Assembler::CentrifugalLoad(double omega, const Eigen::Vector3d& axis,
                                           const Eigen::Vector3d& origin) const {
  return AssembleVector([&](int e) {
    return ElementCentrifugalLoad(formulation_[e], ElementCoords(e), material_, omega, axis, origin);
  });
}

Eigen::VectorXd Assembler::BodyLoad(const Eigen::Vector3d& b) const {
  return AssembleVector([&](int e) { return ElementBodyLoad(formulation_[e], ElementCoords(e), b); });
}

Eigen::VectorXd Assembler::FaceLoad(const std::vector<FaceTraction>& tractions) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(dofs_.num_free());
  for (const FaceTraction& t : tractions) {
    HF_VERIFY(t.element >= 0 && t.element < num_elements(), "face load on element " << t.element << " out of range");
    const Eigen::VectorXd fe = ElementFaceLoad(formulation_[t.element], ElementCoords(t.element), t.face, t.traction);
    const auto& nodes = mesh_.elements[t.element].nodes;
    for (int a = 0; a < static_cast<int>(3 * nodes.size()); ++a) {
      const int eq = dofs_.Equation(3 * nodes[a / 3] + a % 3);
      if (eq >= 0) out[eq] += fe[a];
    }
  }
  return out;
}

Eigen::VectorXd Assembler::PrescribedLoad(const Eigen::VectorXd& u_prescribed) const {
  HF_VERIFY(u_prescribed.size() == dofs_.num_total(), "prescribed vector must have " << dofs_.num_total() << " entries");
  Eigen::VectorXd uc = u_prescribed;
  for (int i = 0; i < dofs_.num_total(); ++i)
    if (dofs_.Equation(i) >= 0) uc[i] = 0.0;
  return AssembleVector([&](int e) -> Eigen::VectorXd {
    const Eigen::VectorXd ue = Gather(e, uc);
    if (ue.isZero(0.0)) return Eigen::VectorXd();
    return -(ElementStiffness(formulation_[e], ElementCoords(e), material_) * ue);
  });
}

}  // namespace hf

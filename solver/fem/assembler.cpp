#include "solver/fem/assembler.hpp"

#include <Eigen/SparseCore>
#include <exception>
#include <string>

#include "parametrization/core/error.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hf {

namespace {
int NumThreads() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}
int ThreadId() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
}  // namespace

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
    HF_INPUT_CHECK(n >= 0 && n < nn, "mesh.clamped_nodes",
                   "clamped node " << n << " out of range [0, " << nn << ")");
  dofs_ = DofMap(nn, constrained_nodes);
  formulation_.reserve(mesh.elements.size());
  for (const SolidElement& e : mesh.elements) formulation_.push_back(FormulationFor(e.type, mesh.element_kind));
  Validate();
}

void Assembler::Validate() const {
  const int nn = static_cast<int>(mesh_.nodes.size());
  for (int e = 0; e < num_elements(); ++e) {
    const std::string key = "mesh.elements[" + std::to_string(e) + "]";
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

template <typename Kernel>
SparseMatrix Assembler::AssembleMatrix(Kernel&& kernel) const {
  const int ne = num_elements();
  std::vector<std::vector<Eigen::Triplet<double, int>>> per_thread;
  std::exception_ptr error;
#pragma omp parallel
  {
#pragma omp single
    per_thread.resize(static_cast<std::size_t>(NumThreads()));
    auto& trip = per_thread[static_cast<std::size_t>(ThreadId())];
#pragma omp for schedule(dynamic, 8)
    for (int e = 0; e < ne; ++e) {
      try {
        const Eigen::MatrixXd Ke = kernel(e);
        const auto& nodes = mesh_.elements[e].nodes;
        const int nd = static_cast<int>(3 * nodes.size());
        std::vector<int> eq(nd);
        for (int a = 0; a < nd; ++a) eq[a] = dofs_.Equation(3 * nodes[a / 3] + a % 3);
        for (int j = 0; j < nd; ++j) {
          if (eq[j] < 0) continue;
          for (int i = 0; i < nd; ++i)
            if (eq[i] >= 0) trip.emplace_back(eq[i], eq[j], Ke(i, j));
        }
      } catch (...) {
#pragma omp critical(hf_fem_assembly_error)
        if (!error) error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
  std::size_t total = 0;
  for (const auto& t : per_thread) total += t.size();
  std::vector<Eigen::Triplet<double, int>> all;
  all.reserve(total);
  for (auto& t : per_thread) {
    all.insert(all.end(), t.begin(), t.end());
    std::vector<Eigen::Triplet<double, int>>().swap(t);
  }
  SparseMatrix A(dofs_.num_free(), dofs_.num_free());
  A.setFromTriplets(all.begin(), all.end());
  A.makeCompressed();
  return A;
}

template <typename Kernel>
Eigen::VectorXd Assembler::AssembleVector(Kernel&& kernel) const {
  const int ne = num_elements();
  Eigen::VectorXd out = Eigen::VectorXd::Zero(dofs_.num_free());
  std::exception_ptr error;
#pragma omp parallel
  {
    Eigen::VectorXd local = Eigen::VectorXd::Zero(dofs_.num_free());
#pragma omp for schedule(dynamic, 8)
    for (int e = 0; e < ne; ++e) {
      try {
        const Eigen::VectorXd fe = kernel(e);
        if (fe.size() == 0) continue;
        const auto& nodes = mesh_.elements[e].nodes;
        for (int a = 0; a < static_cast<int>(3 * nodes.size()); ++a) {
          const int eq = dofs_.Equation(3 * nodes[a / 3] + a % 3);
          if (eq >= 0) local[eq] += fe[a];
        }
      } catch (...) {
#pragma omp critical(hf_fem_assembly_error)
        if (!error) error = std::current_exception();
      }
    }
#pragma omp critical(hf_fem_vector_sum)
    out += local;
  }
  if (error) std::rethrow_exception(error);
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

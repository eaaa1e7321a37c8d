/// \file assembler.hpp
/// \brief DOF map and sparse assembly of the solid model (docs/theory.md 5, 6): the global M, K
/// and load vectors of the equation of motion of the blade, paper eq. 10 (Young 2007).
///
/// Three DOFs per node (ux, uy, uz), node-major. Constrained (clamped) DOFs are eliminated: global
/// matrices and vectors are over the free DOFs only, numbered in node order. A non-zero prescribed
/// displacement on constrained DOFs enters through PrescribedLoad() (-K_fc u_c, element by element).
/// Matrices are assembled by direct scatter into a sparsity pattern built once per Assembler from
/// the mesh (node adjacency; every matrix shares it: K, M, M_P, K_sigma have the same pattern, with
/// explicit zeros where an element block is zero). Element loops run in parallel with OpenMP over
/// an element colouring (no two elements of a colour share a node, so the scatter needs no locks).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/fem/cholmod_llt.hpp"
#include "solver/fem/element.hpp"
#include "solver/fem/material.hpp"

namespace hf {

/// Equation numbers of the nodal DOFs; -1 marks a constrained DOF.
class DofMap {
 public:
  DofMap() = default;
  /// All three DOFs of every node in `constrained_nodes` are constrained.
  DofMap(int num_nodes, const std::vector<int>& constrained_nodes);
  /// Equation of DOF `dir` (0, 1, 2) of `node`, or -1 if constrained.
  int Equation(int node, int dir) const { return equation_[3 * node + dir]; }
  int Equation(int global_dof) const { return equation_[global_dof]; }
  int num_free() const { return num_free_; }
  int num_total() const { return static_cast<int>(equation_.size()); }
  int num_nodes() const { return num_total() / 3; }
  /// Full (3 n_nodes) vector from free values; constrained DOFs take `prescribed` (full size) or 0.
  Eigen::VectorXd Expand(const Eigen::VectorXd& free, const Eigen::VectorXd* prescribed = nullptr) const;
  /// Free part of a full vector.
  Eigen::VectorXd Restrict(const Eigen::VectorXd& full) const;

 private:
  std::vector<int> equation_;
  int num_free_ = 0;
};

/// A traction on one element face (element index, 0-based face in ABAQUS S-order, traction [Pa]).
struct FaceTraction {
  int element = 0;
  int face = 0;
  TractionFunction traction;
};

/// Assembles global matrices and load vectors of a SolidMesh for one material.
class Assembler {
 public:
  /// Constrains mesh.clamped_nodes. \throws hf::InputError naming the field of the mesh,
  /// "elements[i]" for a wrong node count, a node id out of range or a non-positive Jacobian
  /// (element id named), "clamped_nodes" for a constrained node out of range.
  Assembler(const SolidMesh& mesh, const Material& material);
  /// As above with an explicit list of constrained nodes (patch tests).
  Assembler(const SolidMesh& mesh, const Material& material, const std::vector<int>& constrained_nodes);
  /// The mesh and the material are referenced, not copied: temporaries would dangle.
  Assembler(SolidMesh&&, const Material&) = delete;
  Assembler(const SolidMesh&, Material&&) = delete;
  Assembler(SolidMesh&&, const Material&, const std::vector<int>&) = delete;
  Assembler(const SolidMesh&, Material&&, const std::vector<int>&) = delete;

  const SolidMesh& mesh() const { return mesh_; }        ///< not owned, must outlive this
  const Material& material() const { return material_; }  ///< not owned, must outlive this
  const DofMap& dofs() const { return dofs_; }
  int num_elements() const { return static_cast<int>(mesh_.elements.size()); }
  Formulation formulation(int e) const { return formulation_[e]; }
  /// Reference coordinates of element e's nodes (n x 3) [m].
  Eigen::MatrixX3d ElementCoords(int e) const;
  /// Element DOF values gathered from a full (3 n_nodes) vector.
  Eigen::VectorXd Gather(int e, const Eigen::VectorXd& full) const;

  /// K = sum_e int B^T E B dV (paper eq. 10; free DOFs) [N/m].
  SparseMatrix Stiffness() const;
  /// Consistent mass M = sum_e int rho_s N^T N dV (paper eq. 10; free DOFs) [kg].
  SparseMatrix Mass() const;
  /// Projected mass M_P = int rho N^T (I - e e^T) N dV; spin softening is -Omega^2 M_P [kg].
  SparseMatrix ProjectedMass(const Eigen::Vector3d& axis) const;
  /// Geometric stiffness K_sigma from the prestress at each element's StiffnessRule points [N/m].
  SparseMatrix GeometricStiffness(const std::vector<std::vector<Vector6d>>& prestress) const;

  /// Centrifugal load F_c (paper eq. 10, sect. 2.4; free DOFs) [N] for rotation omega [rad/s]
  /// about the axis through `origin`.
  Eigen::VectorXd CentrifugalLoad(double omega, const Eigen::Vector3d& axis,
                                  const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) const;
  /// Body load for a force per unit volume b [N/m^3] (free DOFs).
  Eigen::VectorXd BodyLoad(const Eigen::Vector3d& b) const;
  /// Consistent surface loads int N^T t dS (as paper eqs. 11-12; free DOFs) [N].
  Eigen::VectorXd FaceLoad(const std::vector<FaceTraction>& tractions) const;
  /// Load -K_fc u_c of prescribed values on the constrained DOFs (full vector u_prescribed; free
  /// entries ignored), free DOFs [N].
  Eigen::VectorXd PrescribedLoad(const Eigen::VectorXd& u_prescribed) const;

 private:
  struct Pattern;
  template <typename Kernel>
  SparseMatrix AssembleMatrix(Kernel&& kernel) const;
  void BuildPattern();
  template <typename Kernel>
  Eigen::VectorXd AssembleVector(Kernel&& kernel) const;
  void Validate() const;

  const SolidMesh& mesh_;
  const Material& material_;
  DofMap dofs_;
  std::vector<Formulation> formulation_;
  std::shared_ptr<const Pattern> pattern_;
};

}  // namespace hf

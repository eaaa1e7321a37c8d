/// \file stress.hpp
/// \brief Stress recovery (docs/theory.md 5.4): sigma = D B u at the sampling points, extrapolated
/// to the nodes and averaged component-wise at shared nodes; von Mises and principal stresses.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solver/fem/assembler.hpp"

namespace hf {

/// Stresses [Pa] of every element at its StressPoints (2x2x2 Gauss for bricks, 3 x 2 for wedges).
/// \param u_full full (3 n_nodes) displacement [m].
std::vector<std::vector<Vector6d>> SampleStresses(const Assembler& assembler, const Eigen::VectorXd& u_full);

/// Stresses at each element's StiffnessRule points: the prestress sigma0 of the geometric stiffness.
std::vector<std::vector<Vector6d>> StiffnessPointStresses(const Assembler& assembler, const Eigen::VectorXd& u_full);

/// Extrapolation matrix E (n_nodes x n_samples) of a formulation: nodal value = E * sampled values.
/// Bricks: trilinear functions at (sqrt3 xi_a, sqrt3 eta_a, sqrt3 zeta_a) through the 2x2x2 Gauss
/// values; wedges: the lowest complete polynomial {1, L1, L2} x {1, zeta} through the 3 x 2 points,
/// i.e. Wedge6 functions at (2 L1 - 1/3, 2 L2 - 1/3, sqrt3 zeta).
Eigen::MatrixXd ExtrapolationMatrix(Formulation f);

/// Nodal stresses (n_nodes x 6) [Pa]: extrapolated per element, then averaged (equal weights) over
/// the elements sharing each node. Nodes of no element get zeros.
Eigen::MatrixXd NodalStresses(const Assembler& assembler, const Eigen::VectorXd& u_full);

/// von Mises stress sqrt(sx^2 + sy^2 + sz^2 - sx sy - sy sz - sz sx + 3 (txy^2 + tyz^2 + tzx^2)) [Pa].
double VonMises(const Vector6d& s);

/// Principal stresses s1 >= s2 >= s3 [Pa]: closed-form trigonometric solution of the cubic, with a
/// cyclic Jacobi fallback when two roots nearly coincide (the trigonometric form loses accuracy).
Eigen::Vector3d PrincipalStresses(const Vector6d& s);

}  // namespace hf

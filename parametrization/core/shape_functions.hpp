/// \file shape_functions.hpp
/// \brief Shape functions and quadrature rules of the solid elements (docs/theory.md section 5).
///
/// Node orders are ABAQUS/CalculiX. Hex: natural coordinates (xi, eta, zeta) in [-1, 1]^3.
/// Wedge: triangle coordinates (L1, L2) with L3 = 1 - L1 - L2 (node 1 at L1 = 1, node 2 at L2 = 1,
/// node 3 at L3 = 1) and zeta in [-1, 1]; natural coordinates are (L1, L2, zeta).
/// These are pure geometry (used by the mesher's Jacobian checks and by solver/fem).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hf {

/// A quadrature point in natural coordinates with its weight.
struct QuadPoint {
  Eigen::Vector3d xi;
  double w;
};

/// Shape function values N (n) and natural derivatives dN (n x 3) at natural point xi.
void Hex20Shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN);
void Hex8Shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN);
void Wedge15Shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN);
void Wedge6Shape(const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN);

/// Natural coordinates of the nodes (rows) for each element.
const Eigen::MatrixXd& Hex20NodeCoords();
const Eigen::MatrixXd& Wedge15NodeCoords();

/// Tensor Gauss rule with n points per direction on [-1, 1]^3, n in {1, 2, 3, 4}.
std::vector<QuadPoint> HexGauss(int n);
/// Wedge rule: triangle rule with `tri_points` in {1, 3, 6, 7} (degree 1, 2, 4, 5) times Gauss with
/// `line_points` in zeta. Triangle weights sum to 1/2.
std::vector<QuadPoint> WedgeRule(int tri_points, int line_points);
/// 1-D Gauss-Legendre points and weights on [-1, 1], n >= 1 (see core/quadrature.hpp).
void GaussLegendre(int n, std::vector<double>& x, std::vector<double>& w);

}  // namespace hf

/// \file element.hpp
/// \brief Element kernels of the solid elements (docs/theory.md sections 5 and 6): stiffness,
/// consistent mass, spin-softening mass, centrifugal, body and surface loads, geometric stiffness
/// and stresses. The kernels know nothing of global DOFs (assembler.hpp does) nor of the material
/// law (material.hpp).
///
/// Conventions: natural coordinates and node order as in parametrization/core/shape_functions.hpp
/// (ABAQUS/CalculiX); element DOFs are node-major, [u1x u1y u1z u2x ...]; X holds the reference node
/// coordinates, one row per node [m]; Voigt order [xx yy zz xy yz zx] with engineering shear strains.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string_view>
#include <vector>

#include "parametrization/meshing/mesh_options.hpp"
#include "parametrization/core/shape_functions.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/fem/material.hpp"

namespace hf {

/// Element formulation = interpolation + integration rule.
enum class Formulation {
  kHex20,    ///< C3D20: 20-node serendipity brick, 3x3x3 Gauss
  kHex20R,   ///< C3D20R: 20-node brick, 2x2x2 Gauss (reduced; single elements have spurious modes)
  kWedge15,  ///< C3D15: 15-node wedge, 3-point triangle x 3 Gauss (9 points)
  kHex8,     ///< C3D8: trilinear brick, 2x2x2 Gauss (locks in bending)
  kHex8I,    ///< C3D8I: trilinear brick + 9 incompatible modes (Wilson-Taylor, Taylor's modified
             ///< form with the centre Jacobian so that the patch test passes), condensed statically
  kWedge6,   ///< C3D6: linear wedge, 3-point triangle x 2 Gauss (the 1 x 2 rule has a zero-energy mode)
};

/// Formulation of a mesh element: Hex20 with kHex20R -> kHex20R, Hex8 with kHex8I -> kHex8I, a
/// wedge keeps its own formulation (kWedge15 or kWedge6).
Formulation FormulationFor(ElementType type, FeElement kind);
/// Number of nodes (20, 15 or 8, 6).
int NodeCount(Formulation f);
/// ABAQUS-like name ("C3D20R", ...).
std::string_view Name(Formulation f);
/// True for the brick formulations (hexahedral natural domain).
bool IsHex(Formulation f);

/// Shape functions N and natural derivatives dN (n x 3) of the formulation's interpolation.
void Shape(Formulation f, const Eigen::Vector3d& xi, Eigen::VectorXd& N, Eigen::MatrixXd& dN);
/// Stiffness rule (also the points of geometric stiffness and prestress).
const std::vector<QuadPoint>& StiffnessRule(Formulation f);
/// Mass and body-load rule, exact for N^T N on affine elements: 3x3x3 for Hex20/Hex20R,
/// 6-point triangle (degree 4) x 3 Gauss for Wedge15, 2x2x2 for Hex8/Hex8I, 3-point x 2 for Wedge6.
const std::vector<QuadPoint>& MassRule(Formulation f);
/// Stress sampling points: 2x2x2 Gauss (Barlow points) for bricks, 3-point triangle x 2 Gauss
/// (zeta = +-1/sqrt 3) for wedges (docs/theory.md 5.4). Ordered like the corners of Hex8/Wedge6.
const std::vector<Eigen::Vector3d>& StressPoints(Formulation f);

/// Geometry at one natural point: N, physical gradients G (n x 3, G(a, i) = dN_a/dx_i), det J.
struct PointGeometry {
  Eigen::VectorXd N;
  Eigen::MatrixXd G;
  double det_j = 0.0;
};
/// \param X node coordinates (n x 3) [m]. det_j may be <= 0 (the caller checks).
PointGeometry EvaluateGeometry(Formulation f, const Eigen::MatrixX3d& X, const Eigen::Vector3d& xi);

/// Smallest det J over the stiffness and mass rules [m^3] (<= 0 means an inverted element).
double MinDetJ(Formulation f, const Eigen::MatrixX3d& X);
/// Volume int dV (mass rule) [m^3].
double ElementVolume(Formulation f, const Eigen::MatrixX3d& X);

/// Strain-displacement matrix B (6 x 3n) from the physical gradients G (n x 3).
Eigen::MatrixXd StrainDisplacement(const Eigen::MatrixXd& G);

/// Stiffness \f$K_e = \int B^T D B\, dV\f$ (paper eq. 10, whose [E] is D here; stiffness rule;
/// Hex8I condensed) [N/m], 3n x 3n.
Eigen::MatrixXd ElementStiffness(Formulation f, const Eigen::MatrixX3d& X, const Material& material);

/// Consistent mass \f$M_e = \int \rho N^T N\, dV\f$ (paper eq. 10; mass rule) [kg], 3n x 3n.
Eigen::MatrixXd ElementMass(Formulation f, const Eigen::MatrixX3d& X, const Material& material);

/// Projected (spin-softening) mass \f$M_P = \int \rho N^T P N\, dV\f$, \f$P = I - e e^T\f$ [kg];
/// the spin-softening stiffness is \f$-\Omega^2 M_P\f$ (docs/theory.md 6; the displacement part
/// of the centrifugal force of paper sect. 2.4). \param axis unit e.
Eigen::MatrixXd ElementProjectedMass(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                     const Eigen::Vector3d& axis);

/// Centrifugal load \f$f_c = \int \rho \Omega^2 N^T P (X - X_0)\, dV\f$ [N] in the rotating frame,
/// from the undeformed coordinates (the F_c of paper sect. 2.4 without its u part).
/// \param omega Omega [rad/s]; \param axis unit shaft axis e;
/// \param origin a point X_0 on the axis [m].
Eigen::VectorXd ElementCentrifugalLoad(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                       double omega, const Eigen::Vector3d& axis,
                                       const Eigen::Vector3d& origin);

/// Body load \f$f = \int N^T b\, dV\f$ for a force per unit volume b [N/m^3] (gravity: rho g).
Eigen::VectorXd ElementBodyLoad(Formulation f, const Eigen::MatrixX3d& X, const Eigen::Vector3d& b);

/// Geometric (stress) stiffness \f$(K_\sigma)_{ab} = [\int \nabla N_a^T \sigma^0 \nabla N_b\, dV] I_3\f$
/// [N/m] with the prestress sigma0 [Pa] (Voigt) given at the points of StiffnessRule(f) (one per
/// point, same order). Hex8I: compatible part only.
Eigen::MatrixXd ElementGeometricStiffness(Formulation f, const Eigen::MatrixX3d& X,
                                          const std::vector<Vector6d>& prestress);

/// Stresses \f$\sigma = D B u_e\f$ [Pa] at natural points `points` (Hex8I: incompatible modes
/// recovered from the condensation). \param u_e element displacements (3n) [m].
std::vector<Vector6d> ElementStresses(Formulation f, const Eigen::MatrixX3d& X, const Material& material,
                                      const Eigen::VectorXd& u_e, const std::vector<Eigen::Vector3d>& points);

/// Number of faces (6 for bricks, 5 for wedges).
int FaceCount(Formulation f);
/// Local node indices (0-based) of face `face` (0-based, ABAQUS S1..S6 order: brick S1 zeta = -1,
/// S2 zeta = +1, S3 eta = -1, S4 xi = +1, S5 eta = +1, S6 xi = -1; wedge S1 triangle 1-2-3, S2
/// triangle 4-5-6, S3 quad 1-2-5-4, S4 quad 2-3-6-5, S5 quad 3-1-4-6).
std::vector<int> FaceNodes(Formulation f, int face);

/// Traction on a face: a function of the reference point x [m] and the outward unit normal n,
/// returning the force per unit area [Pa].
using TractionFunction = std::function<Eigen::Vector3d(const Eigen::Vector3d& x, const Eigen::Vector3d& n)>;

/// Consistent nodal load \f$f = \int_{face} N^T t\, dA\f$ [N] (3n vector, zero at nodes off the
/// face; the element form of paper eqs. 11-12). On a face the element's shape functions reduce to
/// the face shape functions (8-node serendipity quad, 6-node triangle, 4-node quad, 3-node
/// triangle), so these are the face shape-function loads. Rule: 3x3 Gauss on quads, 6-point
/// (degree 4) triangle.
Eigen::VectorXd ElementFaceLoad(Formulation f, const Eigen::MatrixX3d& X, int face,
                                const TractionFunction& traction);

/// Pressure load: t = -p n (p > 0 pushes into the element, as in ABAQUS *DSLOAD P).
/// \param pressure p(x) [Pa] at reference point x.
Eigen::VectorXd ElementPressureLoad(Formulation f, const Eigen::MatrixX3d& X, int face,
                                    const std::function<double(const Eigen::Vector3d&)>& pressure);

/// Face area [m^2] (same rule as the face loads).
double FaceArea(Formulation f, const Eigen::MatrixX3d& X, int face);

}  // namespace hf

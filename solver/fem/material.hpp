/// \file material.hpp
/// \brief Constitutive models of the structural solver, kept apart from the elements
/// (docs/conventions.md 9.5): an element only asks for the 6x6 elasticity matrix (the [E] of
/// paper eq. 10) and the density.
#pragma once

#include <Eigen/Core>
#include <memory>

namespace hf {

/// 6x6 matrix in Voigt order [exx eyy ezz gxy gyz gzx] (engineering shear strains).
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// Stress or strain in Voigt order [xx yy zz xy yz zx].
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Linear elastic material: \f$\sigma = D \varepsilon\f$ (Voigt, engineering shear strains).
/// An orthotropic (composite) material is a new subclass; elements are not touched.
class Material {
 public:
  virtual ~Material() = default;
  /// Elasticity matrix D [Pa] in the global frame (symmetric positive definite).
  virtual Matrix6d Elasticity() const = 0;
  /// Mass density rho [kg/m^3].
  virtual double Density() const = 0;
};

/// Isotropic linear elastic material (Hooke's law with Lame constants
/// \f$\lambda = E\nu/((1+\nu)(1-2\nu))\f$, \f$\mu = E/(2(1+\nu))\f$).
class IsotropicMaterial final : public Material {
 public:
  /// \param youngs_modulus E [Pa], E > 0.
  /// \param poisson_ratio nu [-], -1 < nu < 0.5.
  /// \param density rho [kg/m^3], rho > 0.
  /// \throws hf::InputError on a bad value, keyed by the parameter's name ("youngs_modulus",
  /// "poisson_ratio", "density"), its message giving the allowed range.
  IsotropicMaterial(double youngs_modulus, double poisson_ratio, double density);

  Matrix6d Elasticity() const override { return D_; }
  double Density() const override { return density_; }
  double YoungsModulus() const { return youngs_modulus_; }
  double PoissonRatio() const { return poisson_ratio_; }
  /// Shear modulus G = E / (2 (1 + nu)) [Pa].
  double ShearModulus() const { return youngs_modulus_ / (2.0 * (1.0 + poisson_ratio_)); }

 private:
  double youngs_modulus_;
  double poisson_ratio_;
  double density_;
  Matrix6d D_;
};

}  // namespace hf

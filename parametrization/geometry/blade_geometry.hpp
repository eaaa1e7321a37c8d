/// \file blade_geometry.hpp
/// \brief Blade descriptions (propeller and cantilever foil) and their surface maps X(side, x/c, eta).
///
/// Frames (docs/conventions.md 2; the blade-fixed frame of the paper, Young 2007 sect. 2.1):
/// blade-fixed, x downstream along the shaft, y along the key blade's reference line, z completing
/// a right-handed set; a right-handed propeller turns with Omega = (-omega, 0, 0),
/// so its blades move towards -theta, theta = atan2(z, y).
///
/// Propeller (standard helicoidal construction, e.g. Kerwin's lecture notes; PSF-2/PROPCAV input):
/// the mid-chord point of the section at radius r sits at axial position x_m = rake(r) (positive
/// downstream: "total rake" of the generator line) and angle theta_m = skew(r) (positive towards the
/// TE, i.e. against the rotation: "skewed back"). The section lies on the cylinder of radius r along
/// the pitch helix, nose-tail pitch angle phi = atan(P / (2 pi r)). With the section coordinates
/// (u, v) of section.hpp, s = u - c/2 measured from mid-chord:
///   x = x_m + s sin(phi) - v cos(phi),    theta = theta_m + (s cos(phi) + v sin(phi)) / r.
/// The back (suction side, v > 0) therefore faces upstream. Blade k (k = 0..Z-1) is the key blade
/// turned by +2 pi k / Z about x.
///
/// Cantilever foil (validation): root at y = 0 (clamped), span along +y, chord along +x (flow
/// direction), back side towards +z; linear pre-twist beta(y) = twist * y / span about the mid-chord
/// line (positive raises the LE towards +z); rectangular or elliptic planform.
///
/// Tip: a propeller whose tip chord vanishes is cut at r/R = tip_cut (default 0.995): the surface ends
/// at a small finite chord, and the panel mesh closes the cut with a flat tip cap.
#pragma once

#include <memory>
#include <string>

#include "parametrization/geometry/radial_distribution.hpp"
#include "parametrization/geometry/section.hpp"
#include "parametrization/core/types.hpp"

namespace hf {

/// Propeller blade parameters. Distributions are functions of r/R on [hub_ratio, 1].
struct PropellerParams {
  int blades = 3;                 ///< Z, [1, 12]
  double diameter = 1.0;          ///< D [m], > 0
  double hub_ratio = 0.2;         ///< r_h/R, (0, 0.6)
  double tip_cut = 0.995;         ///< r/R of the last section, (hub_ratio, 1]
  RadialDistribution chord;       ///< c/D
  RadialDistribution pitch;       ///< P/D
  RadialDistribution skew_deg;    ///< theta_m [deg]
  RadialDistribution rake;        ///< x_m/D (positive downstream)
  RadialDistribution camber;      ///< f0/c
  RadialDistribution thickness;   ///< t0/c, or t0/D when thickness_over_diameter
  bool thickness_over_diameter = false;
  SectionShape section{ThicknessForm::kNaca66TmbModified, MeanlineForm::kNacaA08, true};
  std::string name = "propeller";

  double radius() const { return 0.5 * diameter; }
  /// Checks every consistency rule; throws hf::InputError naming the quantity and station. Its
  /// key is the member: "blades", "tip_cut", "chord[5]" (a station), "thickness" (between
  /// stations), "pitch.abscissae[3]" (the stations of a distribution).
  void Validate() const;
};

/// Cantilever foil / plate parameters (lengths in metres).
struct FoilParams {
  enum class Planform { kRectangular, kElliptic };
  double span = 1.0;              ///< [m]
  double chord = 0.1;             ///< root chord [m]
  Planform planform = Planform::kRectangular;
  double tip_cut = 1.0;           ///< y/span of the last section for an elliptic planform (< 1)
  double thickness_over_chord = 0.05;  ///< t0/c (ignored if thickness > 0)
  double thickness = 0.0;         ///< absolute t0 [m] (plates); 0 = use thickness_over_chord
  double camber_over_chord = 0.0; ///< f0/c
  double twist_deg = 0.0;         ///< linear pre-twist at the tip [deg]
  SectionShape section{ThicknessForm::kElliptic, MeanlineForm::kNone, true};
  std::string name = "foil";
  /// Throws hf::InputError whose key is the member ("span", "tip_cut", "thickness_over_chord", ...).
  void Validate() const;
};

/// The names of the foil planforms in a case file (enum_table.hpp).
inline constexpr std::array<EnumName<FoilParams::Planform>, 2> kPlanformNames = {{
    {FoilParams::Planform::kRectangular, "rectangular"},
    {FoilParams::Planform::kElliptic, "elliptic"},
}};
constexpr const auto& NameTable(FoilParams::Planform) { return kPlanformNames; }

/// Spanwise sections of a blade, as the meshers see it.
class BladeSurface {
 public:
  virtual ~BladeSurface() = default;
  /// Surface point [m] at chordwise x/c in [0, 1] and spanwise parameter eta in [0, 1]
  /// (0 = root section, 1 = last (tip) section), on the key blade.
  virtual Vec3 Point(Side side, double x, double eta) const = 0;
  /// Mean-line (mid-thickness) point at (x, eta).
  virtual Vec3 CamberPoint(double x, double eta) const = 0;
  /// Spanwise coordinate of the section at eta: r [m] for propellers, y [m] for foils.
  virtual double SpanCoordinate(double eta) const = 0;
  /// Chord length [m] at eta.
  virtual double Chord(double eta) const = 0;
  virtual bool closed_leading_edge() const = 0;
  virtual bool closed_trailing_edge() const = 0;
  /// Number of blades (copies by rotation about the x axis); 1 for a foil.
  virtual int blades() const = 0;
  /// True for a propeller (rotation about x, wake helices), false for a foil.
  virtual bool is_propeller() const = 0;
  /// Point at fraction t in [0, 1] from `face` to `back` through the thickness of one section.
  /// Propellers interpolate in cylindrical coordinates (x, r, theta), so the point stays on the
  /// section's cylinder (t = 1/2 is the mean-line point); foils interpolate linearly.
  virtual Vec3 ThroughThickness(const Vec3& face, const Vec3& back, double t) const {
    return (1 - t) * face + t * back;
  }
};

class PropellerSurface final : public BladeSurface {
 public:
  explicit PropellerSurface(PropellerParams p);  // validates
  Vec3 Point(Side side, double x, double eta) const override;
  Vec3 CamberPoint(double x, double eta) const override;
  double SpanCoordinate(double eta) const override;
  double Chord(double eta) const override;
  bool closed_leading_edge() const override { return p_.section.closed_leading_edge(); }
  bool closed_trailing_edge() const override { return p_.section.closed_trailing_edge(); }
  int blades() const override { return p_.blades; }
  bool is_propeller() const override { return true; }
  Vec3 ThroughThickness(const Vec3& face, const Vec3& back, double t) const override;

  const PropellerParams& params() const { return p_; }
  /// r/R at eta.
  double RadiusRatio(double eta) const;
  /// eta at r/R (inverse of RadiusRatio).
  double EtaAt(double r_over_R) const;
  /// Nose-tail pitch angle phi = atan(P / (2 pi r)) [rad] at r/R.
  double PitchAngle(double r_over_R) const;
  /// Expanded area ratio A_E/A_0 = Z int_{r_h}^{R} c dr / (pi R^2) over the full blade (to r = R).
  double ExpandedAreaRatio() const;

 private:
  Vec3 Place(double u, double v, double r_over_R) const;  // section frame -> 3-D
  PropellerParams p_;
};

class FoilSurface final : public BladeSurface {
 public:
  explicit FoilSurface(FoilParams p);  // validates
  Vec3 Point(Side side, double x, double eta) const override;
  Vec3 CamberPoint(double x, double eta) const override;
  double SpanCoordinate(double eta) const override;
  double Chord(double eta) const override;
  bool closed_leading_edge() const override { return p_.section.closed_leading_edge(); }
  bool closed_trailing_edge() const override { return p_.section.closed_trailing_edge(); }
  int blades() const override { return 1; }
  bool is_propeller() const override { return false; }
  const FoilParams& params() const { return p_; }

 private:
  Vec3 Place(double u, double v, double eta) const;
  FoilParams p_;
};

/// Rotates a key-blade point to blade k of Z (angle 2 pi k / Z about +x).
Vec3 RotateToBlade(const Vec3& x, int k, int blades);

}  // namespace hf

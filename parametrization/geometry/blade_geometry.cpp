#include "parametrization/geometry/blade_geometry.hpp"

#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "parametrization/core/shape_functions.hpp"

namespace hf {

namespace {

std::string Station(std::size_t i, double r) {
  std::ostringstream os;
  os << "station " << i << " (r/R = " << r << ")";
  return os.str();
}

/// The stations of distribution `d` (the member `field` of PropellerParams, called `name` in the
/// messages); errors name the field's abscissae, "<field>.abscissae[i]".
void CheckAbscissae(const RadialDistribution& d, const std::string& field, const std::string& name, double lo,
                    double hi) {
  const auto& s = d.abscissae();
  const std::string key = field + ".abscissae";
  HF_INPUT_CHECK(s.size() >= 2, key,
                 "needs at least 2 stations for " << name << ", got " << s.size());
  for (std::size_t i = 1; i < s.size(); ++i)
    HF_INPUT_CHECK(s[i] > s[i - 1], key + "[" + std::to_string(i) + "]",
                   "r/R must increase strictly: " << Station(i, s[i]) << " follows r/R = " << s[i - 1]);
  HF_INPUT_CHECK(s.front() <= lo + 1e-9, key + "[0]",
                 "the table starts at r/R = " << s.front() << " but the blade starts at the hub, r/R = "
                                              << lo << ": extend the table to the hub");
  HF_INPUT_CHECK(s.back() >= hi - 1e-9, key + "[" + std::to_string(s.size() - 1) + "]",
                 "the table ends at r/R = " << s.back() << " but the blade extends to r/R = " << hi);
}
}  // namespace

void PropellerParams::Validate() const {
  HF_INPUT_CHECK(blades >= 1 && blades <= 12, "blades",
                 "blades = " << blades << " is outside the allowed range [1, 12]");
  HF_INPUT_CHECK(diameter > 0 && std::isfinite(diameter), "diameter",
                 "diameter = " << diameter << " m must be > 0");
  HF_INPUT_CHECK(hub_ratio > 0 && hub_ratio < 0.6, "hub_ratio",
                 "hub_ratio = " << hub_ratio << " is outside the allowed range (0, 0.6)");
  HF_INPUT_CHECK(tip_cut > hub_ratio && tip_cut <= 1.0, "tip_cut",
                 "tip_cut = " << tip_cut << " is outside the allowed range (hub_ratio = " << hub_ratio
                              << ", 1]");
  struct Item {
    const RadialDistribution* d;
    const char* field;  ///< the member (the error's key)
    const char* name;   ///< the quantity's name in the messages
  };
  const Item items[] = {{&chord, "chord", "chord_over_D"},      {&pitch, "pitch", "pitch_over_D"},
                        {&skew_deg, "skew_deg", "skew_deg"},    {&rake, "rake", "rake_over_D"},
                        {&camber, "camber", "camber_over_c"},   {&thickness, "thickness", "thickness"}};
  for (const auto& it : items) {
    HF_INPUT_CHECK(!it.d->values().empty(), it.field, "distribution " << it.name << " is empty");
    CheckAbscissae(*it.d, it.field, it.name, hub_ratio, tip_cut);
  }
  // Station values (tables): chord > 0 and 0 < t0 < chord inside the blade (r/R < 1), P/D > 0.
  const bool table = chord.kind() != DistributionKind::kBSpline;
  if (table) {
    const auto& s = chord.abscissae();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] < hub_ratio - 1e-9 || s[i] > tip_cut + 1e-9) continue;
      const std::string idx = "[" + std::to_string(i) + "]";
      const double c = chord.values()[i];
      HF_INPUT_CHECK(c > 0, "chord" + idx,
                     "chord c/D = " << c << " at " << Station(i, s[i]) << " must be > 0 inside the blade"
                                    << (s[i] >= tip_cut - 1e-12 ? "; the tip chord is zero: cut the blade "
                                                                  "below the tip with tip_cut < 1 (e.g. 0.995)"
                                                                : ""));
      if (thickness.abscissae() == s && pitch.abscissae() == s) {
        const double t = thickness.values()[i], pd = pitch.values()[i];
        HF_INPUT_CHECK(pd > 0, "pitch" + idx,
                       "pitch P/D = " << pd << " at " << Station(i, s[i]) << " must be > 0");
        HF_INPUT_CHECK(t > 0, "thickness" + idx,
                       "thickness t0 = " << t << " at " << Station(i, s[i]) << " must be > 0");
        const double t_over_c = thickness_over_diameter ? t / c : t;
        HF_INPUT_CHECK(t_over_c < 1.0, "thickness" + idx,
                       "t0 >= chord at " << Station(i, s[i]) << ": t0/c = " << t_over_c << " must be < 1");
      }
    }
  }
  // Dense check of the interpolated distributions over the blade [hub_ratio, tip_cut].
  const int n = 400;
  for (int k = 0; k <= n; ++k) {
    const double r = hub_ratio + (tip_cut - hub_ratio) * k / n;
    const double c = chord(r), t = thickness(r), p = pitch(r), f = camber(r);
    std::ostringstream at;
    at << "at r/R = " << r;
    HF_INPUT_CHECK(c > 0, "chord",
                   "interpolated chord c/D = " << c << " " << at.str() << " must be > 0 inside the blade");
    HF_INPUT_CHECK(p > 0, "pitch", "pitch P/D = " << p << " " << at.str() << " must be > 0");
    HF_INPUT_CHECK(t > 0, "thickness", "thickness t0 = " << t << " " << at.str() << " must be > 0");
    const double t_over_c = thickness_over_diameter ? t / c : t;
    HF_INPUT_CHECK(t_over_c < 1.0, "thickness",
                   "t0 >= chord " << at.str() << ": t0/c = " << t_over_c << " must be < 1");
    HF_INPUT_CHECK(std::abs(f) < 0.25, "camber",
                   "camber f0/c = " << f << " " << at.str() << " is outside (-0.25, 0.25)");
    HF_INPUT_CHECK(std::abs(skew_deg(r)) < 90.0, "skew_deg",
                   "skew = " << skew_deg(r) << " deg " << at.str() << " is outside (-90, 90)");
  }
}

void FoilParams::Validate() const {
  HF_INPUT_CHECK(span > 0, "span", "span = " << span << " m must be > 0");
  HF_INPUT_CHECK(chord > 0, "chord", "chord = " << chord << " m must be > 0");
  HF_INPUT_CHECK(tip_cut > 0 && tip_cut <= 1, "tip_cut",
                 "tip_cut = " << tip_cut << " is outside the allowed range (0, 1]");
  HF_INPUT_CHECK(planform != Planform::kElliptic || tip_cut < 1, "tip_cut",
                 "an elliptic planform has zero tip chord: tip_cut must be < 1 (e.g. 0.99)");
  HF_INPUT_CHECK(thickness >= 0, "thickness", "thickness = " << thickness << " m must be >= 0");
  const double t0c = thickness > 0 ? thickness / chord : thickness_over_chord;
  // Lower limit 1e-4: a thinner section gives solid elements of aspect ratio > 1e4 whose
  // Jacobians (and volumes) are round-off; the thinnest plates of interest are ~1e-3.
  HF_INPUT_CHECK(t0c >= 1e-4 && t0c < 1,
                 thickness > 0 ? "thickness" : "thickness_over_chord",
                 "t0/c = " << t0c << " must lie in [1e-4, 1) (t0 >= chord, or thinner than 1e-4 c)");
  HF_INPUT_CHECK(std::abs(camber_over_chord) < 0.25, "camber_over_chord",
                 "camber_over_chord = " << camber_over_chord << " is outside (-0.25, 0.25)");
  HF_INPUT_CHECK(std::abs(twist_deg) <= 90, "twist_deg",
                 "twist_deg = " << twist_deg << " is outside [-90, 90]");
}

Vec3 RotateToBlade(const Vec3& x, int k, int blades) {
  if (k == 0) return x;
  const double a = kTwoPi * k / blades, c = std::cos(a), s = std::sin(a);
  return {x[0], c * x[1] - s * x[2], s * x[1] + c * x[2]};
}

// ---------------------------------------------------------------------------------------------
PropellerSurface::PropellerSurface(PropellerParams p) : p_(std::move(p)) { p_.Validate(); }

double PropellerSurface::RadiusRatio(double eta) const {
  return p_.hub_ratio + eta * (p_.tip_cut - p_.hub_ratio);
}
double PropellerSurface::EtaAt(double r) const { return (r - p_.hub_ratio) / (p_.tip_cut - p_.hub_ratio); }
double PropellerSurface::SpanCoordinate(double eta) const { return RadiusRatio(eta) * p_.radius(); }
double PropellerSurface::Chord(double eta) const { return p_.chord(RadiusRatio(eta)) * p_.diameter; }

double PropellerSurface::PitchAngle(double rr) const {
  return std::atan(p_.pitch(rr) / (kPi * rr));  // P / (2 pi r) with r = rr D / 2
}

Vec3 PropellerSurface::Place(double u, double v, double rr) const {
  const double r = rr * p_.radius();
  const double c = p_.chord(rr) * p_.diameter;
  const double phi = PitchAngle(rr);
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double s = u - 0.5 * c;
  const double xm = p_.rake(rr) * p_.diameter;
  const double thm = p_.skew_deg(rr) * kDegToRad;
  const double x = xm + s * sp - v * cp;
  const double th = thm + (s * cp + v * sp) / r;
  return {x, r * std::cos(th), r * std::sin(th)};
}

Vec3 PropellerSurface::Point(Side side, double x, double eta) const {
  const double rr = RadiusRatio(eta);
  const double c = p_.chord(rr) * p_.diameter;
  const double t = p_.thickness(rr);
  const double tc = p_.thickness_over_diameter ? t * p_.diameter / c : t;
  const Vec2 uv = p_.section.Point(side, x, p_.camber(rr), tc) * c;
  return Place(uv[0], uv[1], rr);
}

Vec3 PropellerSurface::CamberPoint(double x, double eta) const {
  const double rr = RadiusRatio(eta);
  const double c = p_.chord(rr) * p_.diameter;
  return Place(x * c, p_.section.CamberHeight(x, p_.camber(rr)) * c, rr);
}

Vec3 PropellerSurface::ThroughThickness(const Vec3& face, const Vec3& back, double t) const {
  const double rf = std::hypot(face[1], face[2]), rb = std::hypot(back[1], back[2]);
  const double tf = std::atan2(face[2], face[1]);
  double tb = std::atan2(back[2], back[1]);
  if (tb - tf > kPi) tb -= kTwoPi;
  if (tf - tb > kPi) tb += kTwoPi;
  const double r = (1 - t) * rf + t * rb, th = (1 - t) * tf + t * tb;
  return {(1 - t) * face[0] + t * back[0], r * std::cos(th), r * std::sin(th)};
}

double PropellerSurface::ExpandedAreaRatio() const {
  // A_E/A_0 = Z int_{r_h}^{R} c dr / (pi R^2) = (2 Z / pi) int_{h}^{1} (c/D) d(r/R);
  // composite 4-point Gauss on 200 intervals (the chord spline is smooth).
  std::vector<double> gx, gw;
  GaussLegendre(4, gx, gw);
  const int n = 200;
  const double a = p_.hub_ratio, b = 1.0, h = (b - a) / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (std::size_t q = 0; q < gx.size(); ++q)
      sum += gw[q] * 0.5 * h * std::max(0.0, p_.chord(a + h * (i + 0.5 * (gx[q] + 1))));
  return 2.0 * p_.blades / kPi * sum;
}

// ---------------------------------------------------------------------------------------------
FoilSurface::FoilSurface(FoilParams p) : p_(std::move(p)) { p_.Validate(); }

double FoilSurface::SpanCoordinate(double eta) const { return eta * p_.tip_cut * p_.span; }

double FoilSurface::Chord(double eta) const {
  if (p_.planform == FoilParams::Planform::kRectangular) return p_.chord;
  const double y = SpanCoordinate(eta) / p_.span;
  return p_.chord * std::sqrt(std::max(0.0, 1.0 - y * y));
}

Vec3 FoilSurface::Place(double u, double v, double eta) const {
  const double c = Chord(eta);
  const double y = SpanCoordinate(eta);
  const double beta = p_.twist_deg * kDegToRad * y / p_.span;
  const double xi = u - 0.5 * c;
  const double cb = std::cos(beta), sb = std::sin(beta);
  return {xi * cb + v * sb, y, -xi * sb + v * cb};
}

Vec3 FoilSurface::Point(Side side, double x, double eta) const {
  const double c = Chord(eta);
  const double tc = p_.thickness > 0 ? p_.thickness / c : p_.thickness_over_chord;
  const Vec2 uv = p_.section.Point(side, x, p_.camber_over_chord, tc) * c;
  return Place(uv[0], uv[1], eta);
}

Vec3 FoilSurface::CamberPoint(double x, double eta) const {
  const double c = Chord(eta);
  return Place(x * c, p_.section.CamberHeight(x, p_.camber_over_chord) * c, eta);
}

}  // namespace hf

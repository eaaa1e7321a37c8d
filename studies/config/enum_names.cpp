#include "studies/config/enum_names.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

std::string ThicknessFormName(ThicknessForm f) {
  switch (f) {
    case ThicknessForm::kNaca66TmbModified: return "naca66_tmb";
    case ThicknessForm::kNaca4Digit: return "naca4";
    case ThicknessForm::kElliptic: return "elliptic";
    case ThicknessForm::kRectangular: return "rectangular";
  }
  return "?";
}
std::vector<std::string> ThicknessFormNames() { return {"naca66_tmb", "naca4", "elliptic", "rectangular"}; }

std::string MeanlineFormName(MeanlineForm f) {
  switch (f) {
    case MeanlineForm::kNacaA08: return "naca_a08";
    case MeanlineForm::kParabolic: return "parabolic";
    case MeanlineForm::kCircularArc: return "circular_arc";
    case MeanlineForm::kNone: return "none";
  }
  return "?";
}
std::vector<std::string> MeanlineFormNames() { return {"naca_a08", "parabolic", "circular_arc", "none"}; }

std::string DistributionKindName(DistributionKind k) {
  switch (k) {
    case DistributionKind::kCubicSpline: return "cubic";
    case DistributionKind::kMonotone: return "monotone";
    case DistributionKind::kLinear: return "linear";
    case DistributionKind::kBSpline: return "bspline";
  }
  return "?";
}
std::vector<std::string> DistributionKindNames() { return {"cubic", "monotone", "linear", "bspline"}; }

std::string SpacingName(Spacing s) {
  switch (s) {
    case Spacing::kUniform: return "uniform";
    case Spacing::kCosine: return "cosine";
    case Spacing::kHalfCosineTip: return "half_cosine_tip";
    case Spacing::kHalfCosineRoot: return "half_cosine_root";
  }
  return "?";
}
std::vector<std::string> SpacingNames() { return {"uniform", "cosine", "half_cosine_tip", "half_cosine_root"}; }

std::string FeElementName(FeElement e) {
  switch (e) {
    case FeElement::kHex20R: return "hex20r";
    case FeElement::kHex20: return "hex20";
    case FeElement::kHex8: return "hex8";
    case FeElement::kHex8I: return "hex8i";
  }
  return "?";
}
std::vector<std::string> FeElementNames() { return {"hex20r", "hex20", "hex8", "hex8i"}; }

std::string PlanformName(FoilParams::Planform p) {
  return p == FoilParams::Planform::kElliptic ? "elliptic" : "rectangular";
}
std::vector<std::string> PlanformNames() { return {"rectangular", "elliptic"}; }

FoilParams::Planform ParsePlanform(const std::string& name, const std::string& key) {
  if (name == "rectangular") return FoilParams::Planform::kRectangular;
  if (name == "elliptic") return FoilParams::Planform::kElliptic;
  throw InputError(key, "unknown planform '" + name + "' (allowed: rectangular, elliptic)");
}

std::vector<std::string> AnalysisNames() {
  return {"mesh", "static", "modal", "campbell", "open_water", "unsteady", "hydroelastic", "optimize", "study"};
}

}  // namespace hf

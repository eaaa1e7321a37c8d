#include "studies/config/enum_names.hpp"

#include "parametrization/core/error.hpp"

namespace hf {

// The names themselves live beside the enums (ToString in parametrization/); this file only lists
// every value once, for the schema's allowed sets.

std::string ThicknessFormName(ThicknessForm f) { return ToString(f); }
std::vector<std::string> ThicknessFormNames() {
  return {ToString(ThicknessForm::kNaca66TmbModified), ToString(ThicknessForm::kNaca4Digit),
          ToString(ThicknessForm::kElliptic), ToString(ThicknessForm::kRectangular)};
}

std::string MeanlineFormName(MeanlineForm f) { return ToString(f); }
std::vector<std::string> MeanlineFormNames() {
  return {ToString(MeanlineForm::kNacaA08), ToString(MeanlineForm::kParabolic), ToString(MeanlineForm::kCircularArc),
          ToString(MeanlineForm::kNone)};
}

std::string DistributionKindName(DistributionKind k) { return ToString(k); }
std::vector<std::string> DistributionKindNames() {
  return {ToString(DistributionKind::kCubicSpline), ToString(DistributionKind::kMonotone),
          ToString(DistributionKind::kLinear), ToString(DistributionKind::kBSpline)};
}

std::string SpacingName(Spacing s) { return ToString(s); }
std::vector<std::string> SpacingNames() {
  return {ToString(Spacing::kUniform), ToString(Spacing::kCosine), ToString(Spacing::kHalfCosineTip),
          ToString(Spacing::kHalfCosineRoot)};
}

std::string FeElementName(FeElement e) { return ToString(e); }
std::vector<std::string> FeElementNames() {
  return {ToString(FeElement::kHex20R), ToString(FeElement::kHex20), ToString(FeElement::kHex8),
          ToString(FeElement::kHex8I)};
}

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

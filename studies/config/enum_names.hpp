/// \file enum_names.hpp
/// \brief The strings a case file uses for the parametrization's enumerations.
///
/// They are the strings the parsers of the parametrization headers accept (ParseThicknessForm,
/// ParseMeanlineForm, ParseDistributionKind, ParseSpacing, ParseFeElement); studies_tests checks
/// that every one of them parses and maps back to the same enumerator, so a rename in either place
/// is caught. FoilParams::Planform has no parser in parametrization/, so ParsePlanform lives here.
#pragma once

#include <string>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/geometry/radial_distribution.hpp"
#include "parametrization/geometry/section.hpp"
#include "parametrization/meshing/mesh_options.hpp"

namespace hf {

std::string ThicknessFormName(ThicknessForm f);
std::vector<std::string> ThicknessFormNames();
std::string MeanlineFormName(MeanlineForm f);
std::vector<std::string> MeanlineFormNames();
/// "cubic", "monotone", "linear", "bspline".
std::string DistributionKindName(DistributionKind k);
std::vector<std::string> DistributionKindNames();
std::string SpacingName(Spacing s);
std::vector<std::string> SpacingNames();
std::string FeElementName(FeElement e);
std::vector<std::string> FeElementNames();
std::string PlanformName(FoilParams::Planform p);
std::vector<std::string> PlanformNames();
/// Parses "rectangular" or "elliptic"; throws hf::InputError(key, ...) otherwise.
FoilParams::Planform ParsePlanform(const std::string& name, const std::string& key);
/// The values of case.analysis: mesh, static, modal, campbell, open_water, unsteady, hydroelastic,
/// optimize, study.
std::vector<std::string> AnalysisNames();

}  // namespace hf

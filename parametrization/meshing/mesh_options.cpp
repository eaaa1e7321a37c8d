#include "parametrization/meshing/mesh_options.hpp"

#include <cmath>

#include "parametrization/core/error.hpp"
#include "parametrization/core/types.hpp"

namespace hf {

Spacing ParseSpacing(const std::string& n, const std::string& key) { return ParseName<Spacing>(n, key, "spacing"); }

std::string ToString(Spacing s) { return ToName(s); }

double SpacingParameter(Spacing s, double t) {
  switch (s) {
    case Spacing::kUniform: return t;
    case Spacing::kCosine: return 0.5 * (1.0 - std::cos(kPi * t));
    case Spacing::kHalfCosineTip: return std::sin(0.5 * kPi * t);
    case Spacing::kHalfCosineRoot: return 1.0 - std::cos(0.5 * kPi * t);
  }
  return t;
}

double LatticeParameter(Spacing s, int k, int n) {
  if (k % 2 == 0) return SpacingParameter(s, double(k / 2) / n);
  return 0.5 * (SpacingParameter(s, double((k - 1) / 2) / n) + SpacingParameter(s, double((k + 1) / 2) / n));
}

FeElement ParseFeElement(const std::string& n, const std::string& key) {
  return ParseName<FeElement>(n, key, "element");
}

std::string ToString(FeElement e) { return ToName(e); }

void MeshOptions::Validate() const {
  HF_INPUT_CHECK(chordwise_panels % 2 == 0, "chordwise_panels",
                 "chordwise_panels = " << chordwise_panels
                                       << " must be even (NC/2 panels on each side of the section)");
  HF_INPUT_CHECK(chordwise_panels >= 4 && chordwise_panels <= 400, "chordwise_panels",
                 "chordwise_panels = " << chordwise_panels << " is outside the allowed range [4, 400]");
  HF_INPUT_CHECK(spanwise_panels >= 1 && spanwise_panels <= 200, "spanwise_panels",
                 "spanwise_panels = " << spanwise_panels << " is outside the allowed range [1, 200]");
  HF_INPUT_CHECK(fe_layers >= 1 && fe_layers <= 8, "fe_layers",
                 "layers = " << fe_layers << " is outside the allowed range [1, 8]");
  // C3D20R meshes one element wide in two directions have zero-energy modes (docs/theory.md 5.2):
  // with one layer through the thickness we need >= 2 elements chordwise and spanwise.
  if (fe_element == FeElement::kHex20R && fe_layers == 1) {
    HF_INPUT_CHECK(spanwise_panels >= 2, "spanwise_panels",
                   "a one-layer hex20r (reduced integration) mesh needs at least 2 elements spanwise, got "
                       << spanwise_panels << " (one element wide in two directions has spurious zero-energy modes)");
    HF_INPUT_CHECK(chordwise_panels / 2 >= 2, "chordwise_panels",
                   "a one-layer hex20r mesh needs at least 2 elements chordwise (chordwise_panels >= 4)");
  }
  HF_INPUT_CHECK(wake.revolutions > 0 && wake.revolutions <= 20, "wake.revolutions",
                 "revolutions = " << wake.revolutions << " is outside the allowed range (0, 20]");
  HF_INPUT_CHECK(wake.panel_angle_deg >= 0.5 && wake.panel_angle_deg <= 30, "wake.panel_angle_deg",
                 "panel_angle_deg = " << wake.panel_angle_deg << " is outside the allowed range [0.5, 30]");
  HF_INPUT_CHECK(wake.revolutions * 360.0 >= wake.panel_angle_deg, "wake.revolutions",
                 "the wake (" << wake.revolutions * 360.0 << " deg) is shorter than one panel ("
                              << wake.panel_angle_deg << " deg)");
  HF_INPUT_CHECK(wake.pitch == "geometric" || wake.pitch == "constant" || wake.pitch == "table", "wake.pitch",
                 "unknown wake pitch '" << wake.pitch << "'; allowed: geometric, constant, table");
  if (wake.pitch == "table") {
    HF_INPUT_CHECK(wake.table_r_over_R.size() >= 2 && wake.table_r_over_R.size() == wake.table_pitch_over_D.size(),
                   "wake.table_pitch_over_D",
                   "the wake pitch table needs >= 2 entries and as many pitches ("
                       << wake.table_pitch_over_D.size() << ") as radii (" << wake.table_r_over_R.size() << ")");
    for (std::size_t i = 0; i < wake.table_r_over_R.size(); ++i) {
      HF_INPUT_CHECK(i == 0 || wake.table_r_over_R[i] > wake.table_r_over_R[i - 1],
                     "wake.table_r_over_R[" + std::to_string(i) + "]", "wake table r/R must increase strictly");
      HF_INPUT_CHECK(wake.table_pitch_over_D[i] > 0, "wake.table_pitch_over_D[" + std::to_string(i) + "]",
                     "wake pitch P_w/D = " << wake.table_pitch_over_D[i] << " must be > 0");
    }
  }
  HF_INPUT_CHECK(wake.pitch != "constant" || wake.pitch_over_D > 0, "wake.pitch_over_D",
                 "pitch_over_D = " << wake.pitch_over_D << " must be > 0");
  if (hub.enabled) {
    HF_INPUT_CHECK(hub.upstream_over_D > 0 && hub.downstream_over_D > 0, "hub.upstream_over_D",
                   "hub lengths must be > 0");
    HF_INPUT_CHECK(hub.nose_over_D > 0 && hub.nose_over_D <= hub.upstream_over_D &&
                       hub.nose_over_D <= hub.downstream_over_D,
                   "hub.nose_over_D",
                   "nose_over_D = " << hub.nose_over_D << " must lie in (0, min(upstream, downstream) length]");
    HF_INPUT_CHECK(hub.circumferential_panels >= 2 && hub.circumferential_panels <= 100,
                   "hub.circumferential_panels", "circumferential_panels must lie in [2, 100]");
    HF_INPUT_CHECK(hub.upstream_panels >= 2 && hub.upstream_panels <= 100, "hub.upstream_panels",
                   "upstream_panels must lie in [2, 100]");
    HF_INPUT_CHECK(hub.downstream_panels >= 2 && hub.downstream_panels <= 100, "hub.downstream_panels",
                   "downstream_panels must lie in [2, 100]");
  }
}

}  // namespace hf

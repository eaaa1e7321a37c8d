#include "studies/config/case_keys.hpp"

namespace hf {

std::string CaseKeyOf(const std::string& key, const CaseKeys& keys) {
  const CaseKey* best = nullptr;
  for (const CaseKey& k : keys.renamed) {
    const std::size_t n = k.field.size();
    if (!key.starts_with(k.field) || (key.size() > n && key[n] != '.' && key[n] != '[')) continue;
    if (!best || n > best->field.size()) best = &k;
  }
  if (best) return std::string(best->key) + (best->keep_rest ? key.substr(best->field.size()) : std::string());
  return InputError(key, "").Within(keys.section).key();
}

InputError InCaseTerms(const InputError& e, const CaseKeys& keys) { return InputError(CaseKeyOf(e.key(), keys), e.what()); }

const CaseKeys& MeshCaseKeys() {
  static const CaseKeys k{"mesh", {{"fe_layers", "mesh.fe.layers"}, {"fe_element", "mesh.fe.element"}}};
  return k;
}

const CaseKeys& PropellerCaseKeys() {
  // A PropellerParams distribution is a list of geometry.propeller.distributions; the abscissae of
  // every distribution are the case's one list r_over_R.
  static const CaseKeys k{"geometry.propeller",
                          {{"chord", "geometry.propeller.distributions.chord_over_D"},
                           {"pitch", "geometry.propeller.distributions.pitch_over_D"},
                           {"skew_deg", "geometry.propeller.distributions.skew_deg"},
                           {"rake", "geometry.propeller.distributions.rake_over_D"},
                           {"camber", "geometry.propeller.distributions.camber_over_c"},
                           {"thickness", "geometry.propeller.distributions.thickness"},
                           {"chord.abscissae", "geometry.propeller.distributions.r_over_R"},
                           {"pitch.abscissae", "geometry.propeller.distributions.r_over_R"},
                           {"skew_deg.abscissae", "geometry.propeller.distributions.r_over_R"},
                           {"rake.abscissae", "geometry.propeller.distributions.r_over_R"},
                           {"camber.abscissae", "geometry.propeller.distributions.r_over_R"},
                           {"thickness.abscissae", "geometry.propeller.distributions.r_over_R"}}};
  return k;
}

const CaseKeys& FoilCaseKeys() {
  static const CaseKeys k{"geometry.foil", {}};
  return k;
}

}  // namespace hf

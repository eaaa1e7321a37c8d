// The layers below studies/ key an hf::InputError by the field of the object they check;
// studies/config/case_keys.hpp turns that field into the key of the case file.
#include "studies/config/case_keys.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <stdexcept>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/mesh_options.hpp"
#include "studies/config/schema.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

/// The key of the InputError that f throws ("no error" when it throws none).
std::string KeyOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.key();
  }
  return "no error";
}

/// `key` without its list index ("a.b[3]" -> "a.b").
std::string WithoutIndex(const std::string& key) {
  const std::size_t bracket = key.find('[');
  return bracket == std::string::npos ? key : key.substr(0, bracket);
}

/// True when `key` (list index dropped) is a key or a section of the schema.
bool InSchema(const std::string& key) {
  const std::string path = WithoutIndex(key);
  return FindKey(path) != nullptr || IsSection(path);
}

TEST(InputErrorWithin, PutsTheSectionInFront) {
  // Reference: error.hpp — section + "." + key, section + key before an index, section for "".
  const InputError e("revolutions", "must be > 0");
  EXPECT_EQ(e.Within("wake").key(), "wake.revolutions");
  EXPECT_EQ(e.Within("wake").Within("mesh").key(), "mesh.wake.revolutions");
  EXPECT_STREQ(e.Within("wake").what(), "must be > 0");
  EXPECT_EQ(InputError("[2].lower", "m").Within("variables").key(), "variables[2].lower");
  EXPECT_EQ(InputError("", "m").Within("material").key(), "material");
  EXPECT_EQ(e.Within("").key(), "revolutions");
}

TEST(CaseKeys, RenamedFieldsAndTheSection) {
  // Reference: case_keys.hpp — the longest renamed field that is the key or starts it before '.'
  // or '[' is replaced (the rest kept unless keep_rest is false); any other key goes in the section.
  EXPECT_EQ(CaseKeyOf("chordwise_panels", MeshCaseKeys()), "mesh.chordwise_panels");
  EXPECT_EQ(CaseKeyOf("fe_layers", MeshCaseKeys()), "mesh.fe.layers");
  EXPECT_EQ(CaseKeyOf("wake.table_r_over_R[2]", MeshCaseKeys()), "mesh.wake.table_r_over_R[2]");
  EXPECT_EQ(CaseKeyOf("", MeshCaseKeys()), "mesh");
  EXPECT_EQ(CaseKeyOf("blades", PropellerCaseKeys()), "geometry.propeller.blades");
  EXPECT_EQ(CaseKeyOf("chord[5]", PropellerCaseKeys()), "geometry.propeller.distributions.chord_over_D[5]");
  EXPECT_EQ(CaseKeyOf("thickness", PropellerCaseKeys()), "geometry.propeller.distributions.thickness");
  EXPECT_EQ(CaseKeyOf("pitch.abscissae[3]", PropellerCaseKeys()), "geometry.propeller.distributions.r_over_R[3]");
  EXPECT_EQ(CaseKeyOf("chord_x", PropellerCaseKeys()), "geometry.propeller.chord_x");  // not the field chord
  EXPECT_EQ(CaseKeyOf("thickness_over_chord", FoilCaseKeys()), "geometry.foil.thickness_over_chord");
  const CaseKeys k{"optimize", {{"design", "optimize", false}, {"design.rpm", "flow.rpm"}, {"design.variables", "optimize.variables"}}};
  EXPECT_EQ(CaseKeyOf("design.rpm", k), "flow.rpm");
  EXPECT_EQ(CaseKeyOf("design.variables[2].lower", k), "optimize.variables[2].lower");
  EXPECT_EQ(CaseKeyOf("design.mesh.fe_layers", k), "optimize");
  EXPECT_EQ(CaseKeyOf("objective", k), "optimize.objective");
}

TEST(CaseKeys, WithCaseKeysRethrowsInCaseTermsAndPassesTheRestThrough) {
  EXPECT_EQ(WithCaseKeys(MeshCaseKeys(), [] { return 7; }), 7);
  try {
    WithCaseKeys(CaseKeys{"material", {}}, [] { throw InputError("density", "density rho = -1 kg/m^3"); });
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "material.density");
    EXPECT_STREQ(e.what(), "density rho = -1 kg/m^3");
  }
  EXPECT_THROW(WithCaseKeys(MeshCaseKeys(), [] { throw std::runtime_error("x"); }), std::runtime_error);
}

TEST(CaseKeys, EveryKeyOfTheMeshAndBladeChecksIsASchemaKey) {
  // Each rule of MeshOptions::Validate, PropellerParams::Validate and FoilParams::Validate broken
  // once: the key it names, put in case-file terms, is a key (or section) of the schema.
  std::set<std::string> seen;  // the case keys
  const std::vector<std::function<void(MeshOptions&)>> mesh = {
      [](MeshOptions& o) { o.chordwise_panels = 41; },
      [](MeshOptions& o) { o.spanwise_panels = 0; },
      [](MeshOptions& o) { o.fe_layers = 9; },
      [](MeshOptions& o) { o.spanwise_panels = 1; },  // one-layer hex20r
      [](MeshOptions& o) { o.wake.revolutions = 0; },
      [](MeshOptions& o) { o.wake.panel_angle_deg = 40; },
      [](MeshOptions& o) { o.wake.pitch = "spiral"; },
      [](MeshOptions& o) { o.wake.pitch = "table"; },
      [](MeshOptions& o) { o.wake.pitch = "table"; o.wake.table_r_over_R = {0.5, 0.4}; o.wake.table_pitch_over_D = {1, 1}; },
      [](MeshOptions& o) { o.wake.pitch = "table"; o.wake.table_r_over_R = {0.4, 0.5}; o.wake.table_pitch_over_D = {1, 0}; },
      [](MeshOptions& o) { o.wake.pitch = "constant"; o.wake.pitch_over_D = 0; },
      [](MeshOptions& o) { o.hub.enabled = true; o.hub.upstream_over_D = 0; },
      [](MeshOptions& o) { o.hub.enabled = true; o.hub.nose_over_D = 1; },
      [](MeshOptions& o) { o.hub.enabled = true; o.hub.circumferential_panels = 1; },
      [](MeshOptions& o) { o.hub.enabled = true; o.hub.upstream_panels = 1; },
      [](MeshOptions& o) { o.hub.enabled = true; o.hub.downstream_panels = 1; },
  };
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    MeshOptions o;
    mesh[i](o);
    const std::string field = KeyOf([&] { o.Validate(); });
    ASSERT_NE(field, "no error") << "mesh edit " << i;
    EXPECT_TRUE(InSchema(CaseKeyOf(field, MeshCaseKeys()))) << field << " -> " << CaseKeyOf(field, MeshCaseKeys());
    seen.insert(CaseKeyOf(field, MeshCaseKeys()));
  }
  const PropellerParams base = test::Dtmb4119();
  // Distribution d with value (or abscissa) i set to v, linear between the stations.
  auto value = [](RadialDistribution& d, std::size_t i, double v) {
    std::vector<double> y = d.values();
    y[i] = v;
    d = RadialDistribution(DistributionKind::kLinear, d.abscissae(), y);
  };
  auto station = [](RadialDistribution& d, std::size_t i, double r) {
    std::vector<double> x = d.abscissae();
    x[i] = r;
    d = RadialDistribution(DistributionKind::kLinear, x, d.values());
  };
  const std::vector<std::function<void(PropellerParams&)>> propeller = {
      [](PropellerParams& p) { p.blades = 0; },
      [](PropellerParams& p) { p.diameter = -1; },
      [](PropellerParams& p) { p.hub_ratio = 0.7; },
      [](PropellerParams& p) { p.tip_cut = 1.5; },
      [&](PropellerParams& p) { value(p.chord, 4, -0.1); },
      [&](PropellerParams& p) { value(p.pitch, 3, -1); },
      [&](PropellerParams& p) { value(p.thickness, 2, 5); },
      [&](PropellerParams& p) { value(p.camber, 2, 0.3); },
      [&](PropellerParams& p) { value(p.skew_deg, 2, 120); },
      [&](PropellerParams& p) { station(p.rake, 1, 0.1); },  // not increasing
      [&](PropellerParams& p) { station(p.rake, 0, 0.3); },  // above the hub
  };
  for (std::size_t i = 0; i < propeller.size(); ++i) {
    PropellerParams p = base;
    propeller[i](p);
    const std::string field = KeyOf([&] { p.Validate(); });
    ASSERT_NE(field, "no error") << "propeller edit " << i;
    const std::string key = CaseKeyOf(field, PropellerCaseKeys());
    EXPECT_TRUE(InSchema(key)) << field << " -> " << key;
    EXPECT_EQ(key.rfind("geometry.propeller.", 0), 0u) << key;
    seen.insert(key);
  }
  const std::vector<std::function<void(FoilParams&)>> foil = {
      [](FoilParams& f) { f.span = 0; },
      [](FoilParams& f) { f.chord = 0; },
      [](FoilParams& f) { f.tip_cut = 0; },
      [](FoilParams& f) { f.planform = FoilParams::Planform::kElliptic; },
      [](FoilParams& f) { f.thickness = -1; },
      [](FoilParams& f) { f.thickness_over_chord = 1; },
      [](FoilParams& f) { f.thickness = 1; },
      [](FoilParams& f) { f.camber_over_chord = 0.3; },
      [](FoilParams& f) { f.twist_deg = 100; },
  };
  for (std::size_t i = 0; i < foil.size(); ++i) {
    FoilParams f;
    foil[i](f);
    const std::string field = KeyOf([&] { f.Validate(); });
    ASSERT_NE(field, "no error") << "foil edit " << i;
    EXPECT_TRUE(InSchema(CaseKeyOf(field, FoilCaseKeys()))) << field << " -> " << CaseKeyOf(field, FoilCaseKeys());
    seen.insert(CaseKeyOf(field, FoilCaseKeys()));
  }
  // The renamed fields among them, and one station index kept.
  std::string all;
  for (const std::string& k : seen) all += k + " ";
  for (const char* k : {"mesh.fe.layers", "mesh.wake.table_r_over_R[1]", "geometry.propeller.distributions.chord_over_D[4]",
                        "geometry.propeller.distributions.r_over_R[1]", "geometry.foil.thickness_over_chord"})
    EXPECT_TRUE(seen.count(k)) << k << " not among: " << all;
}

}  // namespace
}  // namespace hf

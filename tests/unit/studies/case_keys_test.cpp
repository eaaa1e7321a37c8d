// The layers below studies/ key an hf::InputError by the field of the object they check;
// studies/config/case_keys.hpp turns that field into the key of the case file.
#include "studies/config/case_keys.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hf {
namespace {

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

}  // namespace
}  // namespace hf

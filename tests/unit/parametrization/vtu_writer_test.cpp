// VTU output (parametrization/meshing/vtu_writer.hpp): well-formed, counts and tags; a non-finite
// field value or coordinate is refused before anything is written.
#include "parametrization/meshing/vtu_writer.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_util.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

using test::Slurp;

TEST(Vtu, PanelAndSolidFilesCarryCountsTagsAndFields) {
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = 12;
  o.spanwise_panels = 4;
  o.wake.revolutions = 0.5;
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  const auto dir = std::filesystem::temp_directory_path() / "hf_vtu_test";
  std::filesystem::remove_all(dir);
  VtuFields f;
  f["cp"].values.assign(pm.panels.size(), 0.5);
  WritePanelMeshVtu(dir / "panels.vtu", pm, {}, f);
  WriteSolidMeshVtu(dir / "solid.vtu", sm);
  const std::string a = Slurp(dir / "panels.vtu"), b = Slurp(dir / "solid.vtu");
  EXPECT_NE(a.find("NumberOfPoints=\"" + std::to_string(pm.nodes.size()) + "\" NumberOfCells=\"" +
                   std::to_string(pm.panels.size()) + "\""), std::string::npos);
  for (const char* tag : {"Name=\"kind\"", "Name=\"side\"", "Name=\"strip\"", "Name=\"blade\"", "Name=\"cp\"", "Name=\"normal\" NumberOfComponents=\"3\""})
    EXPECT_NE(a.find(tag), std::string::npos) << tag;
  EXPECT_NE(b.find("NumberOfCells=\"" + std::to_string(sm.elements.size()) + "\""), std::string::npos);
  EXPECT_NE(b.find("Name=\"element_type\""), std::string::npos);
  EXPECT_NE(b.find("Name=\"bem_node\""), std::string::npos);
  EXPECT_EQ(a.substr(a.size() - 11), "</VTKFile>\n");
  EXPECT_EQ(b.substr(b.size() - 11), "</VTKFile>\n");
  // a field of the wrong size is refused and the old file is left untouched (atomic write)
  VtuFields bad;
  bad["cp"].values.assign(3, 0.0);
  EXPECT_THROW(WritePanelMeshVtu(dir / "panels.vtu", pm, {}, bad), Error);
  EXPECT_EQ(Slurp(dir / "panels.vtu"), a);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2u);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

TEST(Vtu, NonFiniteFieldValueIsRefusedNamingFileFieldAndElement) {
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = 12;
  o.spanwise_panels = 4;
  o.wake.revolutions = 0.5;
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  const auto dir = std::filesystem::temp_directory_path() / "hf_vtu_nonfinite_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);

  // A NaN in cell 7 of "cp": refused (Reference: vtu_writer.hpp and docs/conventions.md 7 — a run
  // never writes NaN or Inf), naming the file, the field and the first bad cell; no file written.
  VtuFields cells;
  cells["cp"].values.assign(pm.panels.size(), 0.5);
  cells["cp"].values[7] = std::numeric_limits<double>::quiet_NaN();
  try {
    WritePanelMeshVtu(dir / "panels.vtu", pm, {}, cells);
    ADD_FAILURE() << "a NaN field value was written";
  } catch (const NonFiniteOutput& e) {
    EXPECT_EQ(e.file(), "panels.vtu");
    EXPECT_EQ(e.field(), "cell field 'cp'");
    EXPECT_NE(e.where().find("cell 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NaN"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "panels.vtu"));

  // An Inf in component 2 of point 3 of a vector field of the solid: refused the same way.
  VtuFields points;
  points["displacement"] = {3, std::vector<double>(3 * sm.nodes.size(), 0.0)};
  points["displacement"].values[3 * 3 + 2] = std::numeric_limits<double>::infinity();
  try {
    WriteSolidMeshVtu(dir / "solid.vtu", sm, points);
    ADD_FAILURE() << "an Inf field value was written";
  } catch (const NonFiniteOutput& e) {
    EXPECT_EQ(e.file(), "solid.vtu");
    EXPECT_NE(e.where().find("point 3, component 2"), std::string::npos) << e.what();
  }
  // A non-finite node coordinate is refused too.
  SolidMesh broken = sm;
  broken.nodes[5][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WriteSolidMeshVtu(dir / "solid.vtu", broken), NonFiniteOutput);
  EXPECT_FALSE(std::filesystem::exists(dir / "solid.vtu"));
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no temporary left behind
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hf

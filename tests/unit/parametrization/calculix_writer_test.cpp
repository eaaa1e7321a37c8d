// CalculiX deck of a solid mesh (tests/support/calculix_writer.hpp).
#include "tests/support/calculix_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "parametrization/meshing/panel_mesh.hpp"
#include "tests/support/blade_fixtures.hpp"

namespace hf {
namespace {

TEST(CalculixWriter, DeckStructureAndFieldWidths) {
  // One *NODE line per node, one element per data line (plus a continuation for 20-node
  // elements: at most 16 entries per line, ABAQUS rule), every numeric field at most 20 characters
  // (CalculiX's limit; a longer field is a fatal read error), root set = clamped nodes.
  const PropellerSurface s(test::Dtmb4119());
  MeshOptions o;
  o.chordwise_panels = 12;
  o.spanwise_panels = 4;
  const PanelMesh pm = BuildPanelMesh(s, o);
  const SolidMesh sm = BuildSolidMesh(s, pm, o);
  const auto path = std::filesystem::temp_directory_path() / "hf_ccx_test.inp";
  WriteCalculixInp(path, sm, CalculixJob{});
  std::ifstream is(path);
  std::string line, block;
  int nodes = 0, elements = 0, root = 0;
  while (std::getline(is, line)) {
    if (line.rfind("**", 0) == 0) continue;
    if (line[0] == '*') {
      block = line.substr(0, line.find(','));
      continue;
    }
    std::stringstream ss(line);
    std::string field;
    int entries = 0;
    while (std::getline(ss, field, ',')) {
      EXPECT_LE(field.size(), 21u) << line;  // leading blank + 20 characters
      ++entries;
    }
    EXPECT_LE(entries, 16) << line;
    if (block == "*NODE") ++nodes;
    if (block == "*ELEMENT" && line.back() == ',') ++elements;  // 20-node: first of two lines
    if (block == "*ELEMENT" && entries == 16 && line.back() != ',') ++elements;  // 15-node wedge
    if (block == "*NSET") root += entries;
  }
  EXPECT_EQ(nodes, static_cast<int>(sm.nodes.size()));
  EXPECT_EQ(elements, static_cast<int>(sm.elements.size()));
  EXPECT_EQ(root, static_cast<int>(sm.clamped_nodes.size()));
  EXPECT_EQ(CalculixElementName(ElementType::kHex20, FeElement::kHex20R), "C3D20R");
  EXPECT_EQ(CalculixElementName(ElementType::kHex8, FeElement::kHex8I), "C3D8I");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hf

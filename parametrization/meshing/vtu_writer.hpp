/// \file vtu_writer.hpp
/// \brief VTK XML unstructured-grid (.vtu) output of the panel and solid meshes, with cell tags and
/// optional point/cell fields, written atomically (ASCII, opens in ParaView). A coordinate or field value
/// that is not finite is refused before anything is written: hf::NonFiniteOutput names the file, the
/// field and the first bad point or cell (docs/conventions.md 7).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"

namespace hf {

/// Named fields: scalar (1 component) or vector (3 components, stored interleaved).
struct VtuField {
  int components = 1;
  std::vector<double> values;
};
using VtuFields = std::map<std::string, VtuField>;

/// Writes panels (tags: kind, side, blade, strip, chord_index, plus normal and area) and fields.
void WritePanelMeshVtu(const std::filesystem::path& path, const PanelMesh& mesh,
                       const VtuFields& point_fields = {}, const VtuFields& cell_fields = {});
/// Writes the solid mesh (tags: element_type, strip, chord_index, layer; point tag bem_node).
void WriteSolidMeshVtu(const std::filesystem::path& path, const SolidMesh& mesh,
                       const VtuFields& point_fields = {}, const VtuFields& cell_fields = {});

}  // namespace hf

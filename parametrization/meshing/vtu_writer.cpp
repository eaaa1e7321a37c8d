#include "parametrization/meshing/vtu_writer.hpp"

#include <cmath>
#include <iomanip>
#include <ostream>

#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/error.hpp"
#include "parametrization/core/finite_output.hpp"

namespace hf {

namespace {

void WriteDataArray(std::ostream& os, const std::string& name, int comps, const std::vector<double>& v) {
  os << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << comps
     << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) os << v[i] << ((i + 1) % 9 == 0 ? "\n" : " ");
  os << "\n        </DataArray>\n";
}

void WriteIntArray(std::ostream& os, const std::string& name, const std::vector<long>& v) {
  os << "        <DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) os << v[i] << ((i + 1) % 20 == 0 ? "\n" : " ");
  os << "\n        </DataArray>\n";
}

void WriteFields(std::ostream& os, const VtuFields& f) {
  for (const auto& [name, field] : f) WriteDataArray(os, name, field.components, field.values);
}

/// Sizes and finiteness of every field, and finite coordinates, before anything is written: a VTU
/// file never holds NaN or Inf (NonFiniteOutput names the file, the field and the first bad point or
/// cell).
void CheckFields(const std::string& file, const VtuFields& f, std::size_t count, const char* what) {
  for (const auto& [name, field] : f) {
    HF_VERIFY(field.values.size() == count * field.components,
              "VTU " << what << " field '" << name << "' has " << field.values.size() << " values, expected "
                     << count * field.components);
    CheckFiniteValues(file, std::string(what) + " field '" + name + "'", field.values, field.components, what);
  }
}

struct Grid {
  const std::vector<Vec3>* points;
  std::vector<std::vector<int>> cells;
  std::vector<int> types;
};

/// Checks the grid's coordinates and fields (CheckFields), then writes it atomically to `path`.
void WriteGridFile(const std::filesystem::path& path, const Grid& g, const VtuFields& point_fields,
                   const VtuFields& cell_fields);

void WriteGrid(std::ostream& os, const Grid& g, const VtuFields& point_fields, const VtuFields& cell_fields) {
  os << std::setprecision(15);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  os << "    <Piece NumberOfPoints=\"" << g.points->size() << "\" NumberOfCells=\"" << g.cells.size() << "\">\n";
  os << "      <Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * g.points->size());
  for (const Vec3& p : *g.points) xyz.insert(xyz.end(), {p[0], p[1], p[2]});
  WriteDataArray(os, "Points", 3, xyz);
  os << "      </Points>\n      <Cells>\n";
  std::vector<long> conn, offsets, types;
  long off = 0;
  for (std::size_t c = 0; c < g.cells.size(); ++c) {
    for (int v : g.cells[c]) conn.push_back(v);
    off += static_cast<long>(g.cells[c].size());
    offsets.push_back(off);
    types.push_back(g.types[c]);
  }
  WriteIntArray(os, "connectivity", conn);
  WriteIntArray(os, "offsets", offsets);
  os << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (long t : types) os << t << " ";
  os << "\n        </DataArray>\n      </Cells>\n";
  os << "      <PointData>\n";
  WriteFields(os, point_fields);
  os << "      </PointData>\n      <CellData>\n";
  WriteFields(os, cell_fields);
  os << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

void WriteGridFile(const std::filesystem::path& path, const Grid& g, const VtuFields& point_fields,
                   const VtuFields& cell_fields) {
  const std::string file = path.filename().string();
  for (std::size_t i = 0; i < g.points->size(); ++i) {
    const Vec3& p = (*g.points)[i];
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(p[d]))
        throw NonFiniteOutput(file, "Points", "point " + std::to_string(i) + ", component " + std::to_string(d));
  }
  CheckFields(file, point_fields, g.points->size(), "point");
  CheckFields(file, cell_fields, g.cells.size(), "cell");
  WriteFileAtomically(path, [&](std::ostream& os) { WriteGrid(os, g, point_fields, cell_fields); });
}

}  // namespace

void WritePanelMeshVtu(const std::filesystem::path& path, const PanelMesh& mesh, const VtuFields& point_fields,
                       const VtuFields& cell_fields) {
  Grid g;
  g.points = &mesh.nodes;
  VtuFields cells = cell_fields;
  auto& kind = cells["kind"];
  auto& side = cells["side"];
  auto& blade = cells["blade"];
  auto& strip = cells["strip"];
  auto& chord = cells["chord_index"];
  auto& area = cells["area"];
  auto& normal = cells["normal"];
  normal.components = 3;
  for (const auto& p : mesh.panels) {
    g.cells.push_back({p.nodes[0], p.nodes[1], p.nodes[2], p.nodes[3]});
    g.types.push_back(9);  // VTK_QUAD
    kind.values.push_back(static_cast<int>(p.kind));
    side.values.push_back(static_cast<int>(p.side));
    blade.values.push_back(p.blade);
    strip.values.push_back(p.strip);
    chord.values.push_back(p.chord_index);
    area.values.push_back(p.area);
    normal.values.insert(normal.values.end(), {p.normal[0], p.normal[1], p.normal[2]});
  }
  WriteGridFile(path, g, point_fields, cells);
}

void WriteSolidMeshVtu(const std::filesystem::path& path, const SolidMesh& mesh, const VtuFields& point_fields,
                       const VtuFields& cell_fields) {
  Grid g;
  g.points = &mesh.nodes;
  VtuFields cells = cell_fields;
  auto& type = cells["element_type"];
  auto& strip = cells["strip"];
  auto& chord = cells["chord_index"];
  auto& layer = cells["layer"];
  for (const auto& e : mesh.elements) {
    // ABAQUS and VTK share the corner and mid-edge order of the quadratic hexahedron and wedge
    // (VTK's wedge parametric coordinates put (0,1,2) at z = 0 and (3,4,5) at z = 1, so the first
    // triangle's right-hand normal points towards the second, as in ABAQUS; the VTK class
    // documentation says the opposite, a known documentation error: Kitware/vtk-examples PR 9).
    const std::vector<int>& c = e.nodes;
    int vtk = 0;
    switch (e.type) {
      case ElementType::kHex20: vtk = 25; break;
      case ElementType::kHex8: vtk = 12; break;
      case ElementType::kWedge6: vtk = 13; break;
      case ElementType::kWedge15: vtk = 26; break;
    }
    g.cells.push_back(c);
    g.types.push_back(vtk);
    type.values.push_back(static_cast<int>(e.type));
    strip.values.push_back(e.strip);
    chord.values.push_back(e.chord_index);
    layer.values.push_back(e.layer);
  }
  VtuFields points = point_fields;
  auto& bem = points["bem_node"];
  for (int v = 0; v < static_cast<int>(mesh.nodes.size()); ++v) bem.values.push_back(v < mesh.bem_nodes ? v : -1);
  WriteGridFile(path, g, points, cells);
}

}  // namespace hf

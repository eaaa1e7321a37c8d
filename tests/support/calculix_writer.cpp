#include "tests/support/calculix_writer.hpp"

#include <iomanip>
#include <map>
#include <ostream>

#include "parametrization/core/atomic_file.hpp"

namespace hf {

std::string CalculixElementName(ElementType type, FeElement kind) {
  switch (type) {
    case ElementType::kHex20: return kind == FeElement::kHex20 ? "C3D20" : "C3D20R";
    case ElementType::kWedge15: return "C3D15";
    case ElementType::kHex8: return kind == FeElement::kHex8I ? "C3D8I" : "C3D8";
    case ElementType::kWedge6: return "C3D6";
  }
  return "C3D20R";
}

void WriteCalculixInp(const std::filesystem::path& path, const SolidMesh& mesh, const CalculixJob& job) {
  WriteFileAtomically(path, [&](std::ostream& os) {
    os << "** hydroflex solid mesh: " << mesh.nodes.size() << " nodes, " << mesh.elements.size()
       << " elements (ABAQUS node order)\n";
    os << std::setprecision(14);  // CalculiX reads fields of at most 20 characters
    os << "*NODE, NSET=NALL\n";
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
      os << i + 1 << ", " << mesh.nodes[i][0] << ", " << mesh.nodes[i][1] << ", " << mesh.nodes[i][2] << "\n";
    std::map<std::string, std::vector<std::size_t>> by_type;
    for (std::size_t e = 0; e < mesh.elements.size(); ++e)
      by_type[CalculixElementName(mesh.elements[e].type, mesh.element_kind)].push_back(e);
    for (const auto& [name, ids] : by_type) {
      os << "*ELEMENT, TYPE=" << name << ", ELSET=EALL\n";
      for (std::size_t e : ids) {
        const auto& n = mesh.elements[e].nodes;
        os << e + 1;
        // ABAQUS data lines hold at most 16 entries: continue long elements on the next line
        for (std::size_t k = 0; k < n.size(); ++k) os << (k == 15 ? ",\n" : ", ") << n[k] + 1;
        os << "\n";
      }
    }
    os << "*NSET, NSET=ROOT\n";
    for (std::size_t k = 0; k < mesh.clamped_nodes.size(); ++k)
      os << mesh.clamped_nodes[k] + 1 << ((k + 1) % 10 == 0 || k + 1 == mesh.clamped_nodes.size() ? "\n" : ", ");
    os << "*MATERIAL, NAME=MAT\n*ELASTIC\n" << job.youngs_modulus << ", " << job.poisson_ratio
       << "\n*DENSITY\n" << job.density << "\n*SOLID SECTION, ELSET=EALL, MATERIAL=MAT\n";
    os << "*BOUNDARY\nROOT, 1, 3\n";
    if (job.frequency_modes > 0) {
      os << "*STEP\n*FREQUENCY\n" << job.frequency_modes << "\n*NODE FILE\nU\n*END STEP\n";
    }
  });
}

}  // namespace hf

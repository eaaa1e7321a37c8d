/// \file calculix_writer.hpp
/// \brief ABAQUS/CalculiX input deck (.inp) of a solid mesh, for cross-checking the structural
/// solver with CalculiX (`ccx`) on the identical mesh.
///
/// The deck holds *NODE, one *ELEMENT block per element type (C3D20R, C3D20, C3D15, C3D8, C3D8I,
/// C3D6; the node order of SolidMesh is already ABAQUS's), the node set ROOT (clamped), an
/// isotropic *MATERIAL and, optionally, a *FREQUENCY step asking for the lowest modes.
#pragma once

#include <filesystem>

#include "parametrization/meshing/solid_mesh.hpp"

namespace hf {

struct CalculixJob {
  double youngs_modulus = 75e9;  ///< E [Pa]
  double poisson_ratio = 0.33;   ///< nu
  double density = 2800.0;       ///< rho [kg/m^3]
  int frequency_modes = 10;      ///< modes of the *FREQUENCY step; 0 = no step (mesh only)
};

/// CalculiX element name of a mesh element given the requested element kind
/// (kHex20R -> C3D20R for hexahedra; wedges are always C3D15 or C3D6; kHex8I -> C3D8I).
std::string CalculixElementName(ElementType type, FeElement kind);

/// Writes the deck atomically. Node and element numbers are 1-based (id + 1).
void WriteCalculixInp(const std::filesystem::path& path, const SolidMesh& mesh, const CalculixJob& job);

}  // namespace hf

/// \file fem_cases.hpp
/// \brief Geometries and helpers shared by the structural validation tests (docs/validation.md S3-S5,
/// CalculiX cross-check): the foils of studies/cases/{elliptic_hydrofoil,twisted_plate,
/// curved_fan_blade}.yaml, their solid meshes, and a modal solve with mode labels.
#pragma once

#include <chrono>
#include <cmath>
#include <numbers>
#include <vector>

#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/modal.hpp"

namespace hf::test {

/// S3, studies/cases/elliptic_hydrofoil.yaml: span 0.5 m, chord 0.125 m, rectangular planform,
/// elliptic section t0 = 0.00625 m (t/c = 0.05), no camber or twist, sharp (closed) TE.
inline FoilParams EllipticHydrofoil() {
  FoilParams p;
  p.name = "elliptic_hydrofoil";
  p.span = 0.5;
  p.chord = 0.125;
  p.planform = FoilParams::Planform::kRectangular;
  p.thickness = 0.00625;
  p.section = SectionShape(ThicknessForm::kElliptic, MeanlineForm::kNone, true);
  return p;
}

/// S5, studies/cases/twisted_plate.yaml: span 0.1524 m, chord 0.0508 m, thickness 0.00254 m,
/// linear pre-twist 30 deg at the tip, rectangular section (blunt LE and TE).
inline FoilParams TwistedPlate() {
  FoilParams p;
  p.name = "twisted_plate";
  p.span = 0.1524;
  p.chord = 0.0508;
  p.planform = FoilParams::Planform::kRectangular;
  p.thickness = 0.00254;
  p.twist_deg = 30.0;
  p.section = SectionShape(ThicknessForm::kRectangular, MeanlineForm::kNone, false);
  return p;
}

/// S4, studies/cases/curved_fan_blade.yaml (Olson & Lindberg 1968): generators 0.3048 m along the
/// span, chord 2 R sin(0.25) = 0.301635 m, circular-arc mean line f0/c = 0.062828 (R = 0.6096 m),
/// thickness 0.003048 m, clamped along the curved root edge.
inline FoilParams CurvedFanBlade() {
  FoilParams p;
  p.name = "curved_fan_blade";
  p.span = 0.3048;
  p.chord = 0.301635;
  p.planform = FoilParams::Planform::kRectangular;
  p.thickness = 0.003048;
  p.camber_over_chord = 0.062828;
  p.section = SectionShape(ThicknessForm::kRectangular, MeanlineForm::kCircularArc, false);
  return p;
}

/// Solid mesh of a blade surface: chordwise_panels = 2 x (elements chordwise), spanwise_panels =
/// elements spanwise, one layer.
inline SolidMesh MeshOf(const BladeSurface& surface, int elements_chordwise, int elements_spanwise, FeElement kind,
                        Spacing chordwise_spacing, int layers = 1) {
  MeshOptions o;
  o.chordwise_panels = 2 * elements_chordwise;
  o.spanwise_panels = elements_spanwise;
  o.chordwise_spacing = chordwise_spacing;
  o.fe_element = kind;
  o.fe_layers = layers;
  o.wake.enabled = false;
  o.Validate();
  const PanelMesh pm = BuildPanelMesh(surface, o);
  return BuildSolidMesh(surface, pm, o);
}

/// Modal solution with the label of each mode (span axis +y, thickness axis +z: the foil frame).
struct LabelledModes {
  ModalResult modal;
  std::vector<ModeType> types;
  int dofs = 0;
  double seconds = 0;  ///< assembly + eigen-solution wall time [s]
  /// Frequencies [Hz] of the modes labelled `t`, ascending.
  std::vector<double> Of(ModeType t) const {
    std::vector<double> f;
    for (std::size_t k = 0; k < types.size(); ++k)
      if (types[k] == t) f.push_back(modal.frequencies_hz[static_cast<Eigen::Index>(k)]);
    return f;
  }
};

inline LabelledModes SolveLabelled(const SolidMesh& mesh, const Material& mat, int num_modes) {
  const auto t0 = std::chrono::steady_clock::now();
  const Assembler as(mesh, mat);
  LabelledModes r;
  r.modal = SolveModal(as.Stiffness(), as.Mass(), {.num_modes = num_modes});
  r.dofs = as.dofs().num_free();
  for (Eigen::Index k = 0; k < r.modal.eigenvalues.size(); ++k)
    r.types.push_back(ClassifyMode(mesh, as.dofs().Expand(r.modal.modes.col(k)), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitZ()));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace hf::test

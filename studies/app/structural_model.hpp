/// \file structural_model.hpp
/// \brief What the structural and coupled analyses of `hydroflex run` share: the case's material and
/// assembled matrices, rotation options, where a node lies in the designer's terms, the stress
/// summary of a displacement field, the mode table and the added mass of the case.
#pragma once

#include <nlohmann/json.hpp>
#include <chrono>
#include <memory>
#include <string>

#include "parametrization/core/format.hpp"
#include "parametrization/core/status.hpp"
#include "parametrization/core/timing.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/wet_modes.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"
#include "studies/app/commands.hpp"

namespace hf {

/// The case's material; a bad value is an hf::InputError keyed material.youngs_modulus etc.
IsotropicMaterial MakeMaterial(const RunConfig& c);

/// Shaft rotation about +x at `rpm` with the case's fem.spin_softening / fem.stress_stiffening.
RotationOptions Rotation(const RunConfig& c, double rpm);

/// r/R (propeller) or y/span (foil), x/c, side (face, back, leading_edge, trailing_edge) and xyz of
/// a solid node.
nlohmann::ordered_json Location(const RunConfig& c, const CaseMeshes& m, int node);

/// Span and thickness unit vectors of the key blade (mode labels).
void BladeAxes(const CaseMeshes& m, Eigen::Vector3d& span, Eigen::Vector3d& thickness);

/// The case's structural model: material, assembler and the matrices every analysis needs.
/// Built in place (the assembler references the material); a bad element (negative Jacobian,
/// named) is a status, not an exception.
struct StructuralModel {
  StructuralModel(const AnalysisContext& ctx, bool with_mass);
  StructuralModel(const StructuralModel&) = delete;
  StructuralModel& operator=(const StructuralModel&) = delete;
  /// fem.modes, capped below the number of free DOFs.
  ModalOptions Modes(const RunConfig& c) const;

  IsotropicMaterial material;
  std::unique_ptr<Assembler> as;
  SparseMatrix K, M;
  Status status;
};

/// Maxima of a static displacement field: von Mises, max principal stress and |u| with their
/// locations (summary keys max_von_mises_pa, max_principal_pa, max_displacement_m), and the nodal
/// fields for solid.vtu. kNumericalError on NaN.
struct StressSummary {
  Status status;
  nlohmann::ordered_json json;
  double max_von_mises = 0, max_principal = 0, max_displacement = 0;
  int node_von_mises = 0, node_principal = 0, node_displacement = 0;
  std::vector<double> displacement, von_mises, principal_max, principal_min;  ///< per node (VTU)
};
StressSummary SummariseStresses(const RunConfig& c, const CaseMeshes& m, const Assembler& as, const Eigen::VectorXd& u_full);

/// The added-mass matrices of the case's body (foil: still water, optional root wall; propeller:
/// key-blade problem, frozen wake), fluid density flow.density.
Status CaseAddedMass(const RunConfig& c, const CaseMeshes& m, HydroelasticMatrices* out);

/// summary["added_mass"]: totals per direction (consistent r^T M^h r and lumped), negative
/// diagonal entries removed, asymmetry of S C, panels, wetted nodes, the model's assumptions, time.
nlohmann::ordered_json AddedMassJson(const RunConfig& c, const HydroelasticMatrices& h, const LumpedHydro& lh, double seconds);

/// Writes modes.csv and fills summary["modes"] with the dry modes and, when given, the wet modes
/// (lumped) and the consistent wet modes (reduced basis); the wet/dry ratios pair modes by MAC.
/// Prints the table to ctx.out. Returns the VTU fields of the dry and wet mode shapes.
void ReportModes(AnalysisContext& ctx, const Assembler& as, double rpm, const ModalResult& dry, const ModalResult* wet,
                 const ReducedWetModes* consistent, VtuFields* fields);

}  // namespace hf

#include "solver/coupling/added_mass.hpp"

#include <optional>

#include "solver/bem/closed_body.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "solver/coupling/wetted_surface.hpp"

namespace hf {

Status PropellerAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool repanel_wake,
                          HydroelasticMatrices* out) {
  PropellerEvaluationOptions o;
  o.stages = EvaluationStages{};
  o.stages.steady_bem = false;
  o.stages.static_response = false;
  o.stages.hydro_matrices = true;
  o.hydro.damping = false;
  o.bem.rho = rho;
  o.repanel_wake = repanel_wake;
  const IsotropicMaterial unused(1.0, 0.3, 1.0);  // the structure is not assembled
  PropellerEvaluation r = EvaluatePropeller(panels, solid, unused, o);
  if (r.status.ok()) *out = std::move(r.hydro);
  return r.status;
}

Status FoilAddedMass(const PanelMesh& panels, const SolidMesh& solid, double rho, bool root_wall,
                     HydroelasticMatrices* out) {
  PanelMesh body = panels;
  body.panels.clear();
  for (const Panel& p : panels.panels) {
    if (p.kind == PanelKind::kWake || p.kind == PanelKind::kHub) continue;
    if (root_wall && p.kind == PanelKind::kRootCap) continue;
    body.panels.push_back(p);
  }
  std::optional<SymmetryPlane> wall;
  if (root_wall) wall = SymmetryPlane{Vec3::Zero(), Vec3::UnitY()};
  const ClosedBodySolver solver(body, KernelMethod::kAuto, wall);
  if (!solver.status().ok()) return solver.status();
  std::vector<int> ids(body.panels.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  WettedSurface ws;
  const Status st = MakeWettedSurface(body, ids, solid, WettedSurfaceOptions{}, &ws);
  if (!st.ok()) return st;
  return MakeStillWaterMatrices(solver, std::move(ws), rho, out);
}

}  // namespace hf

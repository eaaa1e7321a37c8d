#include "studies/app/fem_analyses.hpp"

#include "studies/app/plots.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/core/error.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"
#include "solver/fem/static_solver.hpp"
#include "solver/fem/stress.hpp"
#include "studies/app/structural_model.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

/// Consistent load of a uniform pressure p on the face side (t = 0 surface) of the blade.
Eigen::VectorXd FacePressureLoad(const Assembler& as, const SolidMesh& mesh, double p) {
  std::vector<FaceTraction> tr;
  for (int e = 0; e < as.num_elements(); ++e) {
    const Formulation f = as.formulation(e);
    const auto& nodes = mesh.elements[e].nodes;
    for (int face = 0; face < FaceCount(f); ++face) {
      bool on_face = true;
      for (int a : FaceNodes(f, face)) {
        const Eigen::Vector3d& q = mesh.node_param[nodes[a]];
        on_face = on_face && (q[2] == 0.0 || (q[2] == 0.5 && (q[0] == 0.0 || q[0] == 1.0)));
      }
      if (on_face)  // pressure pushes into the blade: t = -p n_out
        tr.push_back({e, face, [p](const Eigen::Vector3d&, const Eigen::Vector3d& n) { return Eigen::Vector3d(-p * n); }});
    }
  }
  return as.FaceLoad(tr);
}

}  // namespace

Status StaticAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const StructuralModel model(ctx, false);
  if (!model.status.ok()) return model.status;
  const Assembler* as = model.as.get();
  const SparseMatrix& K = model.K;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(K.rows());
  if (c.loads.face_pressure != 0.0) f += FacePressureLoad(*as, ctx.meshes.solid, c.loads.face_pressure);
  Eigen::VectorXd u;
  if (c.flow.rpm > 0) {  // (K - Omega^2 M_P) u = f_c + f_p
    const RotatingState rs = RotatingStiffness(*as, K, Rotation(c, c.flow.rpm), &f);
    if (!rs.status.ok()) return rs.status;
    u = rs.u0;
  } else {
    const StaticResult r = SolveStatic(K, f);
    if (!r.status.ok()) return r.status;
    u = r.u;
  }
  const Eigen::VectorXd u_full = as->dofs().Expand(u);
  const StressSummary ss = SummariseStresses(c, ctx.meshes, *as, u_full);
  if (!ss.status.ok()) return Status::Make(ss.status.code, "static: " + ss.status.message);
  Json& s = ctx.summary;
  s["rpm"] = c.flow.rpm;
  s["face_pressure_pa"] = c.loads.face_pressure;
  s["dofs"] = static_cast<int>(K.rows());
  for (const auto& [k, v] : ss.json.items()) s[k] = v;
  if (c.output.vtu)
    WriteSolidMeshVtu(ctx.out_dir / "solid.vtu", ctx.meshes.solid,
                      {{"displacement", {3, ss.displacement}}, {"von_mises", {1, ss.von_mises}},
                       {"principal_max", {1, ss.principal_max}}, {"principal_min", {1, ss.principal_min}}});
  const double max_vm = ss.max_von_mises, max_s1 = ss.max_principal, max_u = ss.max_displacement;
  const int i_vm = ss.node_von_mises, i_s1 = ss.node_principal;
  ctx.out << "  static      : rpm " << c.flow.rpm << ", face pressure " << c.loads.face_pressure << " Pa\n"
          << "                max von Mises " << Fmt(max_vm) << " Pa at node " << i_vm << ", max principal "
          << Fmt(max_s1) << " Pa at node " << i_s1 << ", max displacement " << Fmt(max_u) << " m\n";
  return Status::Ok();
}

Status ModalAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const StructuralModel model(ctx, true);
  if (!model.status.ok()) return model.status;
  const Assembler* as = model.as.get();
  const SparseMatrix &K = model.K, &M = model.M;
  const RotatingState rs = RotatingStiffness(*as, K, Rotation(c, c.flow.rpm));
  if (!rs.status.ok()) return rs.status;
  const ModalOptions mo = model.Modes(c);
  const ModalResult r = SolveModal(rs.K_eff, M, mo);
  if (!r.status.ok()) return r.status;
  VtuFields fields;
  if (!c.coupling.wet_modes) {
    ReportModes(ctx, *as, c.flow.rpm, r, nullptr, nullptr, &fields);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    HydroelasticMatrices h;
    if (Status st = CaseAddedMass(c, ctx.meshes, &h); !st.ok()) return st;
    const LumpedHydro lh = LumpHydroMatrices(h);
    const double t_added = Seconds(t0);
    const ModalResult wet = SolveWetModesLumped(rs.K_eff, M, as->dofs(), lh.added_mass.values, mo);
    if (!wet.status.ok()) return wet.status;
    ReducedWetModes cons;
    if (c.coupling.consistent_basis > 0) {
      ModalOptions mb = mo;
      mb.num_modes = std::min<int>(std::max(mo.num_modes, c.coupling.consistent_basis), static_cast<int>(K.rows()) - 1);
      const ModalResult basis = mb.num_modes == mo.num_modes ? r : SolveModal(rs.K_eff, M, mb);
      if (!basis.status.ok()) return basis.status;
      cons = SolveWetModesConsistent(rs.K_eff, M, as->dofs(), h, basis.modes, mo.num_modes);
      if (!cons.status.ok()) return cons.status;
    }
    ReportModes(ctx, *as, c.flow.rpm, r, &wet, c.coupling.consistent_basis > 0 ? &cons : nullptr, &fields);
    ctx.summary["added_mass"] = AddedMassJson(c, h, lh, t_added);
  }
  if (c.output.vtu) WriteSolidMeshVtu(ctx.out_dir / "solid.vtu", ctx.meshes.solid, fields);
  return Status::Ok();
}

Status CampbellAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const StructuralModel model(ctx, true);
  if (!model.status.ok()) return model.status;
  const Assembler* as = model.as.get();
  const SparseMatrix &K = model.K, &M = model.M;
  std::vector<double> rpm;
  for (int i = 0; i < c.campbell.points; ++i) rpm.push_back(c.campbell.rpm_max * i / (c.campbell.points - 1));
  const ModalOptions mo = model.Modes(c);
  const CampbellResult r = CampbellSweep(*as, K, M, rpm, mo, Rotation(c, 0.0));
  if (!r.status.ok()) return r.status;
  // Wet curves: the added mass of the undeformed blade (frozen wake: independent of rpm and J) on
  // the same rotating stiffness.
  CampbellResult wet;
  if (c.coupling.wet_modes) {
    const auto t0 = std::chrono::steady_clock::now();
    HydroelasticMatrices h;
    if (Status st = CaseAddedMass(c, ctx.meshes, &h); !st.ok()) return st;
    const LumpedHydro lh = LumpHydroMatrices(h);
    ctx.summary["added_mass"] = AddedMassJson(c, h, lh, Seconds(t0));
    wet = CampbellSweep(*as, K, WetMass(M, as->dofs(), lh.added_mass.values), rpm, mo, Rotation(c, 0.0));
    if (!wet.status.ok()) return wet.status;
  }
  const int nm = static_cast<int>(r.frequencies_hz.cols());
  const int nw = c.coupling.wet_modes ? static_cast<int>(wet.frequencies_hz.cols()) : 0;
  std::ostringstream csv;
  csv << "rpm";
  for (int j = 0; j < nm; ++j) csv << ",mode_" << j + 1 << "_hz";
  for (int j = 0; j < nw; ++j) csv << ",wet_mode_" << j + 1 << "_hz";
  csv << "\n";
  Json modes = Json::array();
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    csv << Fmt(rpm[i], 10);
    for (int j = 0; j < nm; ++j) {
      csv << ',' << Fmt(r.frequencies_hz(i, j), 10);
      modes.push_back({{"index", j + 1}, {"frequency_hz", r.frequencies_hz(i, j)}, {"wet", false}, {"rpm", rpm[i]}});
    }
    for (int j = 0; j < nw; ++j) {
      csv << ',' << Fmt(wet.frequencies_hz(i, j), 10);
      modes.push_back({{"index", j + 1}, {"frequency_hz", wet.frequencies_hz(i, j)}, {"wet", true}, {"rpm", rpm[i]}});
    }
    csv << "\n";
  }
  WriteCsvAtomically(ctx.out_dir / "campbell.csv", csv.str());
  const int z = ctx.meshes.surface->blades();
  ctx.summary["dofs"] = static_cast<int>(K.rows());
  ctx.summary["modes"] = modes;
  ctx.summary["campbell"] = {{"rpm_max", c.campbell.rpm_max}, {"points", c.campbell.points}, {"blades", z},
                             {"orders", c.campbell.orders}, {"margin", c.campbell.margin},
                             {"tracking", "MAC against the previous speed"}};
  RunPlotScript("campbell.py",
                {(ctx.out_dir / "campbell.csv").string(), "--blades", std::to_string(z), "--out", (ctx.out_dir / "campbell.png").string(),
                 "--orders", std::to_string(c.campbell.orders), "--margin", Fmt(c.campbell.margin),
                 "--title=Campbell diagram: " + c.name + (nw ? " (dry solid, wet dotted)" : " (dry)")},
                ctx.out_dir, "campbell.png", ctx.out);
  ctx.out << "  campbell    : " << nm << (nw ? " dry and wet" : "") << " modes at " << rpm.size() << " speeds up to " << c.campbell.rpm_max
          << " rpm (campbell.csv, campbell.png)\n";
  for (int j = 0; j < nm; ++j)
    ctx.out << "                mode " << std::setw(2) << j + 1 << ": " << Fmt(r.frequencies_hz(0, j), 6) << " Hz at 0 rpm -> "
            << Fmt(r.frequencies_hz(rpm.size() - 1, j), 6) << " Hz at " << c.campbell.rpm_max << " rpm"
            << (j < nw ? " (wet " + Fmt(wet.frequencies_hz(0, j), 6) + " -> " + Fmt(wet.frequencies_hz(rpm.size() - 1, j), 6) + " Hz)" : "")
            << "\n";
  return Status::Ok();
}

}  // namespace hf

#include "studies/app/coupling_analyses.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "studies/app/plots.hpp"
#include "studies/config/schema.hpp"
#include "studies/app/structural_model.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

Json Coefficients(const OpenWaterPoint& p) {
  return {{"KT", p.kt}, {"KQ", p.kq}, {"eta", p.eta}, {"KT_inviscid", p.kt_inviscid}, {"KQ_inviscid", p.kq_inviscid},
          {"kutta_iterations", p.flow.kutta_iterations}, {"kutta_residual", p.flow.kutta_residual}};
}

/// The steady hydroelastic chain of the case: rigid BEM, matrices, static response, the
/// deformed-blade iteration (coupling.deformed_iteration), dry, wet and consistent-wet modes.
PropellerEvaluationOptions Options(const RunConfig& c, const ModalOptions& modal) {
  PropellerEvaluationOptions o = c.evaluation;
  o.stages.deformed_iteration = c.coupling.deformed_iteration;
  o.stages.dry_modes = true;
  o.stages.wet_modes = true;
  o.stages.consistent_basis = c.coupling.consistent_basis;
  o.measure_pitch = true;
  o.advance_ratio = c.flow.advance_ratio;
  o.rpm = c.flow.rpm;
  o.diameter = c.propeller->diameter;
  o.hub_ratio = c.propeller->hub_ratio;
  o.modal = modal;
  return o;
}

const char* const kCoefficients[6] = {"K_Fx", "K_Fy", "K_Fz", "K_Mx", "K_My", "K_Mz"};

/// The time-domain part of `hydroelastic` (coupling.time_domain): rigid vs elastic force
/// coefficients, tip displacement and stress histories, their harmonics; CSV, summary, PNG.
Status TimeDomainPart(AnalysisContext& ctx, const IsotropicMaterial& material) {
  const RunConfig& c = ctx.config;
  // Loads from the unsteady BEM on the mesher's wake (no re-panelling); damping convected by the
  // steady flow at the disc-mean inflow; the mean load prestresses.
  PropellerEvaluationOptions o = c.evaluation;
  o.stages.time_domain = true;
  o.advance_ratio = c.flow.advance_ratio;
  o.rpm = c.flow.rpm;
  o.diameter = c.propeller->diameter;
  o.hub_ratio = c.propeller->hub_ratio;
  o.repanel_wake = false;  // the unsteady wake sheds one of the mesher's panels per step
  o.steady_in_mean_wake = true;
  o.accept_unconverged_bem = true;
  o.wake = c.flow.wake.get();
  o.modal.num_modes = 3;
  const PropellerEvaluation r = EvaluatePropeller(ctx.meshes.panels, ctx.meshes.solid, material, o);
  if (!r.status.ok() && r.status.code != StatusCode::kNotConverged) return r.status;
  const int n = r.unsteady.steps_per_revolution, kmax = std::min(c.output.harmonics, n / 2 - 1);
  Json td;
  td["wake"] = c.flow.wake_file.empty() ? std::string("uniform") : c.flow.wake_file.string();
  td["step_deg"] = c.evaluation.unsteady.step_deg;
  td["bem_revolutions"] = r.unsteady.revolutions;
  td["structure_revolutions"] = r.response.revolutions;
  td["periodic_change"] = r.response.periodic_change;
  td["status"] = std::string(StatusName(r.status.code));
  td["message"] = r.status.message;
  td["wet_frequencies_hz"] = std::vector<double>(r.wet.frequencies_hz.data(), r.wet.frequencies_hz.data() + r.wet.frequencies_hz.size());
  td["wet_f1_over_shaft_rate"] = r.wet.frequencies_hz.size() ? r.wet.frequencies_hz[0] / (c.flow.rpm / 60.0) : 0.0;
  std::ostringstream hcsv;
  hcsv << "# hydroflex " << HF_VERSION << ": time-domain harmonics of case " << c.name
       << " (k = 0: mean; key blade, ship frame; rigid = BEM load, elastic = with the hydroelastic force f, eq. 47; tip"
          " displacement of the trailing-edge tip node, blade frame [m])\norder";
  for (const char* w : {"rigid", "elastic"})
    for (const char* q : kCoefficients) hcsv << ',' << w << '_' << q;
  hcsv << ",tip_u,tip_v,tip_w\n";
  std::array<Eigen::VectorXd, 6> hr, he;
  std::array<Eigen::VectorXd, 3> hu;
  for (int q = 0; q < 6; ++q) {
    hr[q] = HarmonicAmplitudes(r.rigid_coefficients.col(q), kmax);
    he[q] = HarmonicAmplitudes(r.elastic_coefficients.col(q), kmax);
    td["harmonics"]["rigid"][kCoefficients[q]] = std::vector<double>(hr[q].data(), hr[q].data() + hr[q].size());
    td["harmonics"]["elastic"][kCoefficients[q]] = std::vector<double>(he[q].data(), he[q].data() + he[q].size());
  }
  const char* const tip_names[3] = {"u", "v", "w"};
  for (int d = 0; d < 3; ++d) {
    hu[d] = HarmonicAmplitudes(r.response.tip_displacement.col(d), kmax);
    td["tip_displacement_harmonics_m"][tip_names[d]] = std::vector<double>(hu[d].data(), hu[d].data() + hu[d].size());
  }
  for (int k = 0; k <= kmax; ++k) {
    hcsv << k;
    for (int q = 0; q < 6; ++q) hcsv << ',' << FormatNumber(hr[q][k]);
    for (int q = 0; q < 6; ++q) hcsv << ',' << FormatNumber(he[q][k]);
    for (int d = 0; d < 3; ++d) hcsv << ',' << FormatNumber(hu[d][k]);
    hcsv << "\n";
  }
  std::ostringstream csv;
  csv << "# hydroflex " << HF_VERSION << ": time-domain hydroelastic response of case " << c.name
      << ", one revolution of the periodic state; angle = key blade from top dead centre in the direction of rotation\n"
      << "angle_deg,tip_u_m,tip_v_m,tip_w_m,max_principal_pa,max_von_mises_pa,KT_rigid,KT_elastic,KQ_rigid,KQ_elastic\n";
  for (int s = 0; s < n; ++s) {
    csv << FormatNumber(r.unsteady.angle_deg[s]);
    for (int d = 0; d < 3; ++d) csv << ',' << FormatNumber(r.response.tip_displacement(s, d));
    csv << ',' << FormatNumber(r.response.max_principal.size() ? r.response.max_principal[s] : 0.0) << ','
        << FormatNumber(r.response.max_von_mises.size() ? r.response.max_von_mises[s] : 0.0) << ','
        << FormatNumber(-r.rigid_coefficients(s, 0)) << ',' << FormatNumber(-r.elastic_coefficients(s, 0)) << ',' << FormatNumber(r.rigid_coefficients(s, 3)) << ','
        << FormatNumber(r.elastic_coefficients(s, 3)) << "\n";
  }
  if (r.response.max_principal.size())
    td["max_principal_pa"] = {{"min", r.response.max_principal.minCoeff()}, {"max", r.response.max_principal.maxCoeff()}};
  td["seconds"] = {{"bem", r.timings.unsteady + r.timings.bem}, {"structure", r.timings.hydro_matrices + r.timings.structure + r.timings.modes + r.timings.time_domain}, {"harmonic_start", r.response.seconds_start},
                   {"stress_recovery", r.response.seconds_stress}, {"start_harmonics", r.response.start_harmonics}};
  ctx.summary["time_domain"] = td;
  WriteCsvAtomically(ctx.out_dir / "time_domain.csv", csv.str());
  WriteCsvAtomically(ctx.out_dir / "time_domain_harmonics.csv", hcsv.str());
  RunPlotScript("time_domain.py", {ctx.out_dir.string(), "--blades", std::to_string(r.unsteady.blades), "--title=" + c.name}, ctx.out_dir,
                "time_domain.png", ctx.out);
  ctx.out << "  time domain : " << r.unsteady.revolutions << " BEM and " << r.response.revolutions << " structural revolutions ("
          << StatusName(r.status.code) << "), wet f1 " << Fmt(r.wet.frequencies_hz[0], 5) << " Hz = "
          << Fmt(r.wet.frequencies_hz[0] / (c.flow.rpm / 60.0), 4) << " shaft orders; BEM " << Fmt(r.timings.unsteady + r.timings.bem, 3)
          << " s, structure " << Fmt(r.timings.hydro_matrices + r.timings.structure + r.timings.modes + r.timings.time_domain, 3) << " s\n"
          << "                K_T harmonics rigid / elastic:";
  for (int k = 1; k <= std::min(kmax, 6); ++k) ctx.out << "  " << k << ": " << Fmt(hr[0][k], 3) << " / " << Fmt(he[0][k], 3);
  ctx.out << "\n";
  return r.status;
}

}  // namespace

Status HydroelasticAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  if (c.geometry_kind != GeometryKind::kPropeller || !c.propeller)  // the loader rejects these cases
    return Status::Make(StatusCode::kInvalidInput, "hydroelastic needs a propeller");
  const auto t_start = std::chrono::steady_clock::now();
  const StructuralModel model(ctx, false);
  if (!model.status.ok()) return model.status;
  const PropellerEvaluationOptions o = Options(c, model.Modes(c));
  const PropellerEvaluation r = EvaluatePropeller(ctx.meshes.panels, ctx.meshes.solid, model.material, o);
  const bool usable = r.status.ok() || r.status.code == StatusCode::kNotConverged;
  if (!usable) return r.status;
  Json& s = ctx.summary;
  const double n = c.flow.rpm / 60.0, d = c.propeller->diameter;
  s["operating_point"] = {{"J", c.flow.advance_ratio}, {"rpm", c.flow.rpm}, {"V_A_m_per_s", c.flow.advance_ratio * n * d},
                          {"fluid_density", c.evaluation.bem.rho}, {"material_E_pa", c.material.youngs_modulus}};
  s["rigid"] = Coefficients(r.rigid);
  s["deformed"] = Coefficients(r.deformed);
  s["change"] = {{"KT", r.deformed.kt - r.rigid.kt},
                 {"KT_relative", r.deformed.kt / r.rigid.kt - 1},
                 {"KQ", r.deformed.kq - r.rigid.kq},
                 {"KQ_relative", r.deformed.kq / r.rigid.kq - 1},
                 {"pitch_over_D_0.7R", r.pitch_deformed.pitch_over_D - r.pitch_rigid.pitch_over_D},
                 {"pitch_angle_deg_0.7R", (r.pitch_deformed.pitch_angle_rad - r.pitch_rigid.pitch_angle_rad) * 180 / kPi}};
  s["pitch_0.7R"] = {{"rigid_P_over_D", r.pitch_rigid.pitch_over_D}, {"deformed_P_over_D", r.pitch_deformed.pitch_over_D},
                     {"definition", "helix through nose and tail of the section at r/R = 0.7 (same material section)"}};
  Json its = Json::array();
  std::ostringstream icsv;
  icsv << "# hydroflex " << HF_VERSION << ": deformed-blade iteration of case " << c.name << " (0 = rigid blade)\n"
       << "iteration,KT,KQ,max_displacement_m,delta_KT\n";
  for (std::size_t k = 0; k < r.iterations.size(); ++k) {
    const auto& it = r.iterations[k];
    its.push_back({{"iteration", k}, {"KT", it.kt}, {"KQ", it.kq}, {"max_displacement_m", it.max_displacement},
                   {"delta_KT", it.delta_kt}});
    icsv << k << ',' << Fmt(it.kt, 10) << ',' << Fmt(it.kq, 10) << ',' << Fmt(it.max_displacement, 8) << ','
         << Fmt(it.delta_kt, 4) << '\n';
  }
  s["iterations"] = its;
  s["iteration_status"] = std::string(StatusName(r.status.code));
  WriteCsvAtomically(ctx.out_dir / "iterations.csv", icsv.str());

  // Stresses and displacements of the final state.
  const StressSummary ss = SummariseStresses(c, ctx.meshes, *model.as, r.u_full);
  if (!ss.status.ok()) return Status::Make(ss.status.code, "hydroelastic: " + ss.status.message);
  for (const auto& [k, v] : ss.json.items()) s[k] = v;
  const int tip_te = ctx.meshes.panels.BladeNode(0, ctx.meshes.panels.spanwise_panels);
  const Vec3 u_tip = r.u_full.segment<3>(3 * tip_te);
  s["tip_trailing_edge_displacement_m"] = {{"node", tip_te}, {"u", u_tip[0]}, {"v", u_tip[1]}, {"w", u_tip[2]}};
  s["hydrodynamic_force_key_blade_n"] = {r.hydro_force[0], r.hydro_force[1], r.hydro_force[2]};

  // Modes.
  VtuFields fields;
  ReportModes(ctx, *model.as, c.flow.rpm, r.dry, &r.wet, o.stages.consistent_basis > 0 ? &r.wet_consistent : nullptr, &fields);
  s["added_mass"] = AddedMassJson(c, r.hydro, r.lumped, r.timings.hydro_matrices);
  s["timings_s"] = {{"bem", r.timings.bem}, {"coupling_matrices", r.timings.hydro_matrices}, {"static", r.timings.structure},
                    {"modes", r.timings.modes}, {"total", Seconds(t_start)}};

  if (c.output.vtu) {
    fields["displacement"] = {3, ss.displacement};
    fields["von_mises"] = {1, ss.von_mises};
    fields["principal_max"] = {1, ss.principal_max};
    fields["principal_min"] = {1, ss.principal_min};
    fields["added_mass"] = {3, std::vector<double>(r.lumped.added_mass.values.data(),
                                                   r.lumped.added_mass.values.data() + r.lumped.added_mass.values.size())};
    WriteSolidMeshVtu(ctx.out_dir / "solid.vtu", ctx.meshes.solid, fields);
    KeyBladeLayout layout;
    if (MakeKeyBladeLayout(r.deformed_panels, &layout).ok()) {
      const std::size_t np = r.deformed_panels.panels.size();
      VtuField cp{1, std::vector<double>(np, 0.0)};
      for (std::size_t k = 0; k < np; ++k) {
        const int u = layout.fold[k];
        if (u >= 0 && u < r.deformed.flow.cp.size() && std::isfinite(r.deformed.flow.cp[u])) cp.values[k] = r.deformed.flow.cp[u];
      }
      WritePanelMeshVtu(ctx.out_dir / "panels.vtu", r.deformed_panels, {}, {{"cp", cp}});
    }
  }

  ctx.out << "  hydroelastic: J " << c.flow.advance_ratio << ", " << c.flow.rpm << " rpm, E " << Fmt(c.material.youngs_modulus, 4)
          << " Pa; " << r.iterations.size() - 1 << " deformed-blade iterations (" << StatusName(r.status.code) << ")\n"
          << "                K_T rigid " << Fmt(r.rigid.kt, 6) << " -> deformed " << Fmt(r.deformed.kt, 6) << " ("
          << Signed(100 * (r.deformed.kt / r.rigid.kt - 1), 3) << " %), 10K_Q "
          << Fmt(10 * r.rigid.kq, 6) << " -> " << Fmt(10 * r.deformed.kq, 6) << ", P/D(0.7R) " << Fmt(r.pitch_rigid.pitch_over_D, 6)
          << " -> " << Fmt(r.pitch_deformed.pitch_over_D, 6) << "\n"
          << "                max von Mises " << Fmt(ss.max_von_mises) << " Pa, max principal " << Fmt(ss.max_principal)
          << " Pa, max displacement " << Fmt(ss.max_displacement) << " m\n"
          << "                added mass (x, y, z) " << Fmt(r.lumped.added_mass.total[0]) << ", "
          << Fmt(r.lumped.added_mass.total[1]) << ", " << Fmt(r.lumped.added_mass.total[2]) << " kg; times: BEM "
          << Fmt(r.timings.bem, 3) << " s, coupling " << Fmt(r.timings.hydro_matrices, 3) << " s, static "
          << Fmt(r.timings.structure, 3) << " s, modes " << Fmt(r.timings.modes, 3) << " s\n";
  if (c.coupling.time_domain) {
    const Status td = TimeDomainPart(ctx, model.material);
    if (!td.ok()) return td;
  }
  return r.status;
}

}  // namespace hf

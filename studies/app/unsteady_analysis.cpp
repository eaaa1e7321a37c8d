#include "studies/app/unsteady_analysis.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/bem/unsteady_solver.hpp"
#include "studies/app/plots.hpp"
#include "studies/app/structural_model.hpp"
#include "studies/config/schema.hpp"

namespace hf {

namespace {

using Json = nlohmann::ordered_json;

const char* const kNames[6] = {"K_Fx", "K_Fy", "K_Fz", "K_Mx", "K_My", "K_Mz"};

}  // namespace

Status UnsteadyAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  if (c.geometry_kind != GeometryKind::kPropeller || !c.propeller)
    return Status::Make(StatusCode::kInvalidInput, "unsteady needs a propeller");
  UnsteadyOptions o = c.evaluation.unsteady;
  o.keep_fields = c.output.vtu && c.output.vtu_every > 0;
  const double d = c.propeller->diameter, J = c.flow.advance_ratio;
  const UnsteadyPropellerSolver solver(ctx.meshes.panels, d, o);
  if (!solver.status().ok()) return solver.status();
  const UnsteadyResult r = solver.Solve(J, *c.flow.wake);
  if (!r.status.ok() && r.status.code != StatusCode::kNotConverged) return r.status;
  const int n = r.steps_per_revolution, kmax = std::min(c.output.harmonics, n / 2 - 1);

  Json& s = ctx.summary;
  const double eta = r.mean_kq != 0 ? J * r.mean_kt / (2 * kPi * r.mean_kq) : 0.0;
  s["points"] = Json::array({{{"J", J}, {"KT", r.mean_kt}, {"KQ", r.mean_kq}, {"eta", eta}}});
  s["unsteady"] = {{"step_deg", o.step_deg},
                   {"steps_per_revolution", n},
                   {"revolutions", r.revolutions},
                   {"periodic_change", r.revolution_change.empty() ? Json(nullptr) : Json(r.revolution_change.back())},
                   {"periodic_tolerance", o.periodic_tolerance},
                   {"status", std::string(StatusName(r.status.code))},
                   {"wake", c.flow.wake_file.empty() ? std::string("uniform") : c.flow.wake_file.string()},
                   {"setup_s", r.seconds_setup},
                   {"steps_s", r.seconds_steps},
                   {"seconds_per_step", r.seconds_steps / std::max(1, r.total_steps)}};
  Json harm;
  std::ostringstream hcsv;
  hcsv << "# hydroflex " << HF_VERSION << ": harmonic amplitudes of the force and moment coefficients of case " << c.name
       << " (k = 0: mean; ship-fixed frame; F / (rho n^2 D^4), M / (rho n^2 D^5))\norder";
  std::array<Eigen::VectorXd, 6> hb, ht;
  for (int q = 0; q < 6; ++q) {
    hb[q] = HarmonicAmplitudes(r.blade.col(q), kmax);
    ht[q] = HarmonicAmplitudes(r.total.col(q), kmax);
    harm["blade"][kNames[q]] = std::vector<double>(hb[q].data(), hb[q].data() + hb[q].size());
    harm["total"][kNames[q]] = std::vector<double>(ht[q].data(), ht[q].data() + ht[q].size());
    hcsv << ",blade_" << kNames[q];
  }
  for (int q = 0; q < 6; ++q) hcsv << ",total_" << kNames[q];
  hcsv << "\n";
  for (int k = 0; k <= kmax; ++k) {
    hcsv << k;
    for (int q = 0; q < 6; ++q) hcsv << ',' << FormatNumber(hb[q][k]);
    for (int q = 0; q < 6; ++q) hcsv << ',' << FormatNumber(ht[q][k]);
    hcsv << "\n";
  }
  s["harmonics"] = harm;
  WriteCsvAtomically(ctx.out_dir / "harmonics.csv", hcsv.str());

  std::ostringstream fcsv;
  fcsv << "# hydroflex " << HF_VERSION << ": unsteady forces of case " << c.name << " at J = " << J
       << ", one revolution of the periodic state; angle = key blade from top dead centre in the direction of rotation\n"
       << "angle_deg,KT_blade,KQ_blade,KT_total,KQ_total";
  for (int q = 0; q < 6; ++q) fcsv << ",blade_" << kNames[q];
  for (int q = 0; q < 6; ++q) fcsv << ",total_" << kNames[q];
  fcsv << ",kutta_residual,kutta_iterations\n";
  for (int i = 0; i < n; ++i) {
    fcsv << FormatNumber(r.angle_deg[i]) << ',' << FormatNumber(r.kt_blade[i]) << ',' << FormatNumber(r.kq_blade[i]) << ','
         << FormatNumber(r.kt_total[i]) << ',' << FormatNumber(r.kq_total[i]);
    for (int q = 0; q < 6; ++q) fcsv << ',' << FormatNumber(r.blade(i, q));
    for (int q = 0; q < 6; ++q) fcsv << ',' << FormatNumber(r.total(i, q));
    fcsv << ',' << FormatNumber(r.kutta_residual[i]) << ',' << r.kutta_iterations[i] << "\n";
  }
  WriteCsvAtomically(ctx.out_dir / "unsteady_forces.csv", fcsv.str());

  if (o.keep_fields) {
    const PanelMesh& mesh = ctx.meshes.panels;
    const KeyBladeLayout& layout = solver.layout();
    std::ostringstream pvd;
    pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (int i = 0; i < n; i += c.output.vtu_every) {
      VtuField cp{1, std::vector<double>(mesh.panels.size(), 0.0)}, phi{1, std::vector<double>(mesh.panels.size(), 0.0)};
      for (std::size_t p = 0; p < mesh.panels.size(); ++p) {
        if (mesh.panels[p].blade != 0 || layout.fold[p] < 0) continue;  // key blade only: the others lag
        cp.values[p] = r.cp[i][layout.fold[p]];
        phi.values[p] = r.phi[i][layout.fold[p]];
      }
      std::ostringstream name;
      name << "panels_" << std::setw(3) << std::setfill('0') << i << ".vtu";
      WritePanelMeshVtu(ctx.out_dir / name.str(), mesh, {}, {{"cp", cp}, {"phi", phi}});
      pvd << "<DataSet timestep=\"" << r.angle_deg[i] << "\" file=\"" << name.str() << "\"/>\n";
    }
    pvd << "</Collection>\n</VTKFile>\n";
    WriteFileAtomically(ctx.out_dir / "panels.pvd", pvd.str());
  }
  RunPlotScript("unsteady_forces.py", {ctx.out_dir.string(), "--blades", std::to_string(r.blades), "--title=" + c.name}, ctx.out_dir,
                "unsteady_forces.png", ctx.out);
  ctx.out << "  unsteady    : J " << J << ", step " << o.step_deg << " deg (" << n << " per revolution), "
          << r.revolutions << " revolutions (" << StatusName(r.status.code) << ", last change "
          << (r.revolution_change.empty() ? 0.0 : r.revolution_change.back()) << "), setup " << Fmt(r.seconds_setup, 3)
          << " s, " << Fmt(r.seconds_steps / std::max(1, r.total_steps), 3) << " s per step\n"
          << "                mean K_T " << Fmt(r.mean_kt, 6) << ", 10K_Q " << Fmt(10 * r.mean_kq, 6) << "; blade K_T "
          << Fmt(r.kt_blade.minCoeff(), 5) << " .. " << Fmt(r.kt_blade.maxCoeff(), 5) << "; blade-rate K_T amplitude "
          << Fmt(ht[0].size() > r.blades ? ht[0][r.blades] : 0.0, 4) << "\n";
  return r.status;
}

}  // namespace hf

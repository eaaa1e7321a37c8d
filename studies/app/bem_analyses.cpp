#include "studies/app/bem_analyses.hpp"

#include "studies/app/blade_tables.hpp"
#include "studies/app/cavity_json.hpp"
#include "studies/app/plots.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/core/format.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/bem/propeller_influence.hpp"
#include "solver/bem/shaft_speed.hpp"
#include "solver/bem/steady_cavity.hpp"
#include "solver/bem/steady_solver.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kDesignJ = 0.833;  ///< DTMB 4119 design advance ratio: the J of the field outputs

/// A finite value as JSON, else null.
Json Value(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
/// A finite value as a CSV cell, else empty.
std::string Cell(double v) { return std::isfinite(v) ? FormatNumber(v) : std::string(); }

/// Whether a point's coefficients were computed (ok, or the last iterate of a non-converged Kutta).
bool HasValues(const OpenWaterPoint& p) {
  return (p.status.ok() || p.status.code == StatusCode::kNotConverged) && std::isfinite(p.kt) &&
         std::isfinite(p.kq) && std::isfinite(p.kt_inviscid) && std::isfinite(p.kq_inviscid) &&
         std::isfinite(p.eta) && std::isfinite(p.eta_inviscid);
}

/// Index of the J closest to the design J.
std::size_t NearestDesign(const std::vector<double>& js) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < js.size(); ++i)
    if (std::abs(js[i] - kDesignJ) < std::abs(js[best] - kDesignJ)) best = i;
  return best;
}

}  // namespace

Status OpenWaterAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  if (c.geometry_kind != GeometryKind::kPropeller || !c.propeller)  // the loader rejects these cases
    return Status::Make(StatusCode::kInvalidInput, "open_water needs a propeller");
  const auto& surface = static_cast<const PropellerSurface&>(*ctx.meshes.surface);
  const double diameter = c.propeller->diameter;
  const auto t0 = std::chrono::steady_clock::now();

  // The mesh the BEM solves on: the case's panel mesh, its wake re-panelled (docs/theory.md 2.3).
  PanelMesh repanelled;
  const PanelMesh* mesh = nullptr;
  if (Status st = SolverPanelMesh(ctx.meshes.panels, c.evaluation.repanel_wake, &repanelled, &mesh); !st.ok()) return st;
  const SteadyPropellerSolver solver(*mesh, diameter);
  if (!solver.status().ok()) return solver.status();
  const KeyBladeLayout& layout = solver.lifting().layout();

  const SteadyOptions& opt = c.evaluation.bem;

  const std::vector<double>& js = c.flow.advance_ratios;
  std::vector<OpenWaterPoint> points(js.size());
  std::vector<double> seconds(js.size());
  // With flow.cavitation_number > 0 every J also gets the steady sheet cavity (steady_cavity.hpp).
  const double sigma_n = c.flow.cavitation_number;
  CavitatingPropellerSolver cavitating(solver);
  if (Status st = cavitating.host().set_wake_extent(c.cavitation.wake_extent); !st.ok()) return st;
  std::vector<OpenWaterPoint> cav_points(sigma_n > 0 ? js.size() : 0);
  std::vector<CavitatingFlow> cavities(cav_points.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    const auto ts = std::chrono::steady_clock::now();
    if (sigma_n > 0) {
      CavityOptions co = c.cavitation.options;
      co.sigma = sigma_n;
      OpenWaterPoint wet;
      cavitating.Solve(js[i], opt, co, &wet, &cav_points[i], &cavities[i]);
    }
    solver.Solve(js[i], opt, &points[i]);
    seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    if (HasValues(points[i]) || !points[i].status.ok()) continue;
    points[i].status = Status::Make(StatusCode::kNumericalError, "non-finite force coefficients");
  }
  // A status "ok" with non-finite values cannot come out of the loop above; a not_converged point
  // with non-finite values is reported as a numerical error.
  for (OpenWaterPoint& p : points)
    if (p.status.code == StatusCode::kNotConverged && !HasValues(p))
      p.status = Status::Make(StatusCode::kNumericalError, "pressure Kutta iteration diverged: " + p.status.message);

  // --- summary.json ----------------------------------------------------------------------------
  Json jpoints = Json::array();
  Status run = Status::Ok();
  std::string failures;
  for (std::size_t i = 0; i < js.size(); ++i) {
    const OpenWaterPoint& p = points[i];
    const bool v = HasValues(p);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Json jp;
    jp["J"] = js[i];
    jp["KT"] = Value(v ? p.kt : nan);
    jp["KQ"] = Value(v ? p.kq : nan);
    jp["eta"] = Value(v ? p.eta : nan);
    jp["KT_inviscid"] = Value(v ? p.kt_inviscid : nan);
    jp["KQ_inviscid"] = Value(v ? p.kq_inviscid : nan);
    jp["eta_inviscid"] = Value(v ? p.eta_inviscid : nan);
    jp["kutta_iterations"] = p.flow.kutta_iterations;
    jp["kutta_residual"] = Value(v ? p.flow.kutta_residual : nan);
    jp["status"] = std::string(StatusName(p.status.code));
    jp["message"] = p.status.message;
    jp["solve_s"] = seconds[i];
    // Wetted inception: sigma_n below -C_p,min of the blade (the tip strip left out) cavitates.
    jp["cp_min"] = Value(v ? BladeCpMin(*mesh, layout, p.flow.cp) : nan);
    if (sigma_n > 0) {
      const OpenWaterPoint& q = cav_points[i];
      const bool cv = HasValues(q);
      jp["cavitating"] = {{"sigma_n", sigma_n},
                          {"KT", Value(cv ? q.kt : nan)},
                          {"KQ", Value(cv ? q.kq : nan)},
                          {"eta", Value(cv ? q.eta : nan)},
                          {"volume_m3", Value(cv ? cavities[i].volume : nan)},
                          {"area_m2", Value(cv ? cavities[i].area : nan)},
                          {"wake_volume_m3", Value(cv ? cavities[i].wake_volume : nan)}};
      AddCavityIterationJson(q.status, cavities[i], &jp["cavitating"]);
      if (!q.status.ok()) {
        failures += (failures.empty() ? "" : "; ") + ("J = " + Fmt(js[i], 4) + " cavity: " + q.status.message);
        if (run.ok()) run.code = q.status.code;
      }
    }
    jpoints.push_back(jp);
    if (!p.status.ok()) {
      failures += (failures.empty() ? "" : "; ") + ("J = " + Fmt(js[i], 4) + ": " + p.status.message);
      // Any failure other than a non-converged Kutta iteration outranks it.
      if (run.ok() || (run.code == StatusCode::kNotConverged && p.status.code != StatusCode::kNotConverged))
        run.code = p.status.code;
    }
  }
  if (!run.ok()) {
    int bad = 0;
    for (std::size_t i = 0; i < js.size(); ++i)
      bad += !points[i].status.ok() || (sigma_n > 0 && !cav_points[i].status.ok());
    run.message = std::to_string(bad) + " of " + std::to_string(js.size()) + " advance ratios failed (" + failures + ")";
  }
  const std::size_t field_index = NearestDesign(js);
  const double n_rps = c.flow.rpm > 0 ? c.flow.rpm / 60.0 : 10.0;
  ctx.summary["points"] = jpoints;
  ctx.summary["open_water"] = {
      {"kutta", ToName(c.evaluation.bem.kutta)},
      {"kutta_tolerance", c.evaluation.bem.kutta_tolerance},
      {"kutta_max_iterations", c.evaluation.bem.kutta_max_iterations},
      {"friction_coefficient", c.evaluation.bem.friction_coefficient},
      {"density_kg_m3", c.evaluation.bem.rho},
      {"diameter_m", diameter},
      {"blades", mesh->blades},
      {"hub", c.mesh.hub.enabled},
      {"wake_repanelled", c.evaluation.repanel_wake},
      {"wake_panels_per_strip", mesh->wake_panels_per_strip},
      {"unknowns", solver.lifting().size()},
      {"wake_strips", layout.strips()},
      {"influence_evaluations", solver.lifting().matrices().evaluations},
      {"assembly_s", solver.lifting().assembly_seconds()},
      {"lu_s", solver.lifting().factor_seconds()},
      {"total_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()},
      {"field_J", js[field_index]},
      {"circulation_rpm", 60.0 * n_rps},
      {"coefficients", "KT = T/(rho n^2 D^4), KQ = Q/(rho n^2 D^5), eta = J KT/(2 pi KQ); KT, KQ, eta with "
                       "friction C_f, *_inviscid without"}};

  // --- open_water.csv ----------------------------------------------------------------------------
  {
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": open-water coefficients of case " << c.name << " ("
       << (opt.kutta == KuttaCondition::kMorino ? "Morino" : "pressure") << " Kutta, C_f = "
       << FormatNumber(c.evaluation.bem.friction_coefficient) << "); empty cells: not computed (see status)\n";
    os << "J,KT,10KQ,eta,KT_inviscid,10KQ_inviscid,eta_inviscid,kutta_iterations,status,cp_min"
       << (sigma_n > 0 ? ",KT_cavitating,10KQ_cavitating,eta_cavitating,cavity_volume_m3,cavity_status" : "") << '\n';
    for (std::size_t i = 0; i < js.size(); ++i) {
      const OpenWaterPoint& p = points[i];
      const bool v = HasValues(p);
      os << FormatNumber(js[i]) << ',' << (v ? Cell(p.kt) : "") << ',' << (v ? Cell(10 * p.kq) : "") << ','
         << (v ? Cell(p.eta) : "") << ',' << (v ? Cell(p.kt_inviscid) : "") << ','
         << (v ? Cell(10 * p.kq_inviscid) : "") << ',' << (v ? Cell(p.eta_inviscid) : "") << ','
         << p.flow.kutta_iterations << ',' << StatusName(p.status.code) << ','
         << (v ? Cell(BladeCpMin(*mesh, layout, p.flow.cp)) : "");
      if (sigma_n > 0) {
        const OpenWaterPoint& q = cav_points[i];
        const bool cv = HasValues(q);
        os << ',' << (cv ? Cell(q.kt) : "") << ',' << (cv ? Cell(10 * q.kq) : "") << ',' << (cv ? Cell(q.eta) : "") << ','
           << (cv ? Cell(cavities[i].volume) : "") << ',' << StatusName(q.status.code);
      }
      os << '\n';
    }
    WriteCsvAtomically(ctx.out_dir / "open_water.csv", os.str());
  }

  // --- circulation.csv -----------------------------------------------------------------------------
  const std::vector<double> strip_r = StripRadii(surface, *mesh);
  {
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": radial circulation of case " << c.name
       << ": Delta phi = phi(back TE) - phi(face TE) = Gamma per wake strip; delta_phi_m2_s at n = "
       << FormatNumber(n_rps) << " rev/s" << (c.flow.rpm > 0 ? " (flow.rpm)" : " (flow.rpm is 0)")
       << "; dphi_over_nD2 = Delta phi/(n D^2); G = Delta phi/(2 pi R V_A) = Gamma/(pi D V_A)\n";
    os << "J,strip,r_R,delta_phi_m2_s,dphi_over_nD2,G\n";
    for (std::size_t i = 0; i < js.size(); ++i) {
      const OpenWaterPoint& p = points[i];
      if (!HasValues(p) || p.flow.delta_phi.size() != layout.strips()) continue;
      const Eigen::VectorXd dphi_nd2 = CirculationOverND2(p.flow, diameter);  // Delta phi ~ n at fixed J
      for (int m = 0; m < layout.strips(); ++m) {
        const double nd2 = dphi_nd2[m];
        const double g = nd2 / (kPi * js[i]);
        os << FormatNumber(js[i]) << ',' << m << ',' << Fmt(strip_r[static_cast<std::size_t>(m)], 8) << ','
           << Cell(nd2 * n_rps * diameter * diameter) << ',' << Cell(nd2) << ',' << Cell(g) << '\n';
      }
    }
    WriteCsvAtomically(ctx.out_dir / "circulation.csv", os.str());
  }

  // --- cp_chordwise.csv ----------------------------------------------------------------------------
  {
    const int n_side = mesh->chord_stations - 1, ring = layout.ring;
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": chordwise pressure of case " << c.name
       << " at the strip nearest each output.cp_radii radius, every J; x_c at the panel centroids;"
          " cp_* = (p - p0)/(rho n^2 D^2 / 2) (the solver's), cp_*_local = (p - p0)/(rho (V_A^2 + (omega r)^2) / 2)\n";
    os << "J,r_R_requested,strip,r_R,x_c,cp_back,cp_face,cp_back_local,cp_face_local\n";
    const bool sharp = mesh->leading_edge_closed && mesh->trailing_edge_closed && ring == 2 * n_side &&
                       static_cast<int>(mesh->xc.size()) == n_side + 1;
    for (std::size_t i = 0; i < js.size() && sharp; ++i) {
      const OpenWaterPoint& p = points[i];
      if (!HasValues(p) || p.flow.cp.size() != layout.size()) continue;
      for (double rr : c.output.cp_radii) {
        const std::size_t j = NearestStrip(strip_r, rr);
        const double local = js[i] * js[i] + kPi * kPi * strip_r[j] * strip_r[j];  // (V_A^2 + (omega r)^2)/(n D)^2
        // Ring: face panels k = 0..N-1 run TE -> LE (stations N-1-k .. N-k), back panels k = N..2N-1
        // run LE -> TE (stations k-N .. k-N+1); sharp LE and TE (one shared node each).
        for (int st = 0; st < n_side; ++st) {
          const double xc = 0.5 * (mesh->xc[static_cast<std::size_t>(st)] + mesh->xc[static_cast<std::size_t>(st + 1)]);
          const int base = static_cast<int>(j) * ring;
          const double back = p.flow.cp[layout.grid[static_cast<std::size_t>(base + n_side + st)]];
          const double face = p.flow.cp[layout.grid[static_cast<std::size_t>(base + n_side - 1 - st)]];
          os << FormatNumber(js[i]) << ',' << FormatNumber(rr) << ',' << j << ',' << Fmt(strip_r[j], 8) << ','
             << Fmt(xc, 8) << ',' << Cell(back) << ',' << Cell(face) << ',' << Cell(back / local) << ','
             << Cell(face / local) << '\n';
        }
      }
    }
    WriteCsvAtomically(ctx.out_dir / "cp_chordwise.csv", os.str());
  }

  // --- panels.vtu at the design-like J ---------------------------------------------------------------
  if (c.output.vtu) {
    const OpenWaterPoint& p = points[field_index];
    const std::size_t np = mesh->panels.size();
    VtuField cp{1, std::vector<double>(np, 0.0)}, phi{1, std::vector<double>(np, 0.0)},
        dphi{1, std::vector<double>(np, 0.0)};
    if (HasValues(p) && p.flow.cp.size() == layout.size()) {
      for (std::size_t k = 0; k < np; ++k) {
        const Panel& panel = mesh->panels[k];
        const int u = layout.fold[k], m = layout.wake_strip[k];
        if (u >= 0) {
          cp.values[k] = p.flow.cp[u];
          phi.values[k] = p.flow.phi[u];
        }
        if (m >= 0) dphi.values[k] = p.flow.delta_phi[m];
        if (panel.kind == PanelKind::kBlade && panel.strip >= 0 && panel.strip < layout.strips())
          dphi.values[k] = p.flow.delta_phi[panel.strip];
      }
    }
    // A non-finite value is not replaced: the writer refuses it and the run ends as a numerical error.
    WritePanelMeshVtu(ctx.out_dir / "panels.vtu", *mesh, {}, {{"cp", cp}, {"phi", phi}, {"delta_phi", dphi}});
  }

  // --- plot and report --------------------------------------------------------------------------------
  std::vector<std::string> args = {(ctx.out_dir / "open_water.csv").string(), "--out", (ctx.out_dir / "open_water.png").string(),
                                   "--title=Open water: " + c.name};
  if (!c.output.reference_csv.empty()) args.insert(args.end(), {"--reference", c.output.reference_csv.string()});
  RunPlotScript("open_water.py", args, ctx.out_dir, "open_water.png and cavitation_bucket.png", ctx.out);
  RunPlotScript("blade_loading.py", {ctx.out_dir.string(), "--title=" + c.name}, ctx.out_dir, "circulation.png and cp_chordwise.png",
                ctx.out);

  ctx.out << "  open_water  : " << js.size() << " advance ratios, " << solver.lifting().size() << " unknowns, "
          << layout.strips() << " wake strips, " << (opt.kutta == KuttaCondition::kMorino ? "Morino" : "pressure")
          << " Kutta, C_f " << FormatNumber(c.evaluation.bem.friction_coefficient) << "; assembly "
          << Fmt(solver.lifting().assembly_seconds(), 3) << " s, LU " << Fmt(solver.lifting().factor_seconds(), 3)
          << " s\n";
  ctx.out << "                     J        KT     10KQ      eta   KT_inv  10KQ_inv  Kutta it  status\n";
  for (std::size_t i = 0; i < js.size(); ++i) {
    const OpenWaterPoint& p = points[i];
    ctx.out << "                " << std::setw(6) << Fmt(js[i], 4);
    if (HasValues(p)) {
      ctx.out << std::fixed << std::setprecision(4) << std::setw(10) << p.kt << std::setw(9) << 10 * p.kq
              << std::setw(9) << p.eta << std::setw(9) << p.kt_inviscid << std::setw(10) << 10 * p.kq_inviscid
              << std::defaultfloat;
    } else {
      ctx.out << std::setw(47) << "-";
    }
    ctx.out << std::setw(10) << p.flow.kutta_iterations << "  " << StatusName(p.status.code) << "\n";
  }
  return run;
}

}  // namespace hf

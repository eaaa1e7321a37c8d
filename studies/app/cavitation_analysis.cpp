#include "studies/app/cavitation_analysis.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/core/format.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/bem/steady_cavity.hpp"
#include "studies/app/blade_tables.hpp"
#include "studies/app/cavity_json.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/app/plots.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

/// One cavitation number of the sweep.
struct SigmaPoint {
  double sigma = 0;
  Status status;
  OpenWaterPoint wet, cav;
  CavitatingFlow cavity;
  double seconds = 0;
};

const char* SideName(Side s) { return s == Side::kBack ? "back" : "face"; }

/// Longest cavity (fraction of the side arclength) and thickest [m] on one side.
void SideExtent(const CavitatingFlow& f, Side side, double* length, double* thickness) {
  *length = 0;
  *thickness = 0;
  for (const CavityStripResult& s : f.strips)
    if (s.active && s.side == side) {
      *length = std::max(*length, s.length_ratio);
      *thickness = std::max(*thickness, s.max_thickness);
    }
}

/// The wall gap of every covered wake cell by (strip, age), signed: > 0 over a back supercavity,
/// < 0 over a face one.
using WakeCellGap = std::map<std::pair<int, int>, double>;

WakeCellGap WakeGaps(const PanelMesh& mesh, const SteadyCavityHost& host, const CavitatingFlow& f) {
  WakeCellGap out;
  const std::vector<int>& cells = host.cell_panels();
  if (f.wake_thickness.size() != static_cast<Eigen::Index>(cells.size())) return out;
  std::map<int, double> sign;  // per strip: the side of its supercavity
  for (const CavityStripResult& s : f.strips)
    if (s.active && s.supercavitating) sign[s.ring] = s.side == Side::kBack ? 1.0 : -1.0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Panel& p = mesh.panels[cells[c]];
    if (f.wake_fraction[c] > 0 && sign.count(p.strip)) out[{p.strip, p.chord_index}] = sign[p.strip] * f.wake_thickness[c];
  }
  return out;
}

/// The blade's surface with every node of a blade panel moved along the mean normal of its panels
/// by the mean cavity thickness of those panels (each blade carries the key blade's cavity).
/// Behind the TE the wake panels under a supercavity (every blade's copy of a cell) move their nodes
/// by the wall gap, towards the back for a back supercavity and the face for a face one: the other
/// wall is the wake sheet itself (linearised placement, docs/theory.md 4.6).
PanelMesh DisplacedByCavity(const PanelMesh& mesh, const KeyBladeLayout& layout, const Eigen::VectorXd& thickness,
                            const WakeCellGap& wake = {}) {
  PanelMesh out = mesh;
  std::vector<double> h(mesh.nodes.size(), 0.0);
  std::vector<Vec3> n(mesh.nodes.size(), Vec3::Zero());
  std::vector<int> count(mesh.nodes.size(), 0);
  for (std::size_t p = 0; p < mesh.panels.size(); ++p) {
    const Panel& panel = mesh.panels[p];
    const int u = layout.fold[p];
    if (panel.kind != PanelKind::kBlade || u < 0) continue;
    for (int node : panel.nodes) {
      h[node] += thickness[u];
      n[node] += panel.normal;
      ++count[node];
    }
  }
  for (std::size_t p = 0; p < mesh.panels.size(); ++p) {
    const Panel& panel = mesh.panels[p];
    if (panel.kind != PanelKind::kWake) continue;
    const auto it = wake.find({panel.strip, panel.chord_index});
    if (it == wake.end()) continue;
    for (int node : panel.nodes) {
      h[node] += std::abs(it->second);
      n[node] += (it->second < 0 ? -1.0 : 1.0) * panel.normal;
      ++count[node];
    }
  }
  for (std::size_t k = 0; k < mesh.nodes.size(); ++k)
    if (count[k] > 0 && n[k].norm() > 0) out.nodes[k] += (h[k] / count[k]) * n[k].normalized();
  UpdatePanelGeometry(out);
  return out;
}

}  // namespace

Status CavitationAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  if (c.geometry_kind != GeometryKind::kPropeller || !c.propeller)  // the loader rejects these cases
    return Status::Make(StatusCode::kInvalidInput, "cavitation needs a propeller");
  const auto& surface = static_cast<const PropellerSurface&>(*ctx.meshes.surface);
  const PropellerParams& prop = *c.propeller;
  const auto t0 = std::chrono::steady_clock::now();
  PanelMesh repanelled;
  const PanelMesh* mesh = nullptr;
  if (Status st = SolverPanelMesh(ctx.meshes.panels, c.evaluation.repanel_wake, &repanelled, &mesh); !st.ok()) return st;
  const SteadyPropellerSolver solver(*mesh, prop.diameter);
  if (!solver.status().ok()) return solver.status();
  const KeyBladeLayout& layout = solver.lifting().layout();
  CavitatingPropellerSolver cavitating(solver);
  if (Status st = cavitating.host().set_wake_extent(c.cavitation.wake_extent); !st.ok()) return st;
  const double J = c.flow.advance_ratio;

  std::vector<SigmaPoint> points(c.cavitation.sigma_values.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    SigmaPoint& p = points[i];
    p.sigma = c.cavitation.sigma_values[i];
    CavityOptions o = c.cavitation.options;
    o.sigma = p.sigma;
    const auto ts = std::chrono::steady_clock::now();
    p.status = cavitating.Solve(J, c.evaluation.bem, o, &p.wet, &p.cav, &p.cavity);
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    ctx.out << "  sigma_n " << std::setw(6) << Fmt(p.sigma, 4) << ": " << StatusName(p.status.code) << ", "
            << p.cavity.iterations << " iterations, V " << Fmt(p.cavity.volume, 4) << " m^3, K_T "
            << Fmt(p.cav.kt, 5) << " (wetted " << Fmt(p.wet.kt, 5) << ")" << std::endl;
    for (const std::string& w : p.cavity.warnings) ctx.out << "    warning: " << w << std::endl;
  }
  // Wetted inception: the lowest C_p of the blade surface, and where it is.
  int cp_min_unknown = -1;
  const double cp_min = points.empty() ? 0.0 : BladeCpMin(*mesh, layout, points[0].wet.flow.cp, &cp_min_unknown);
  const int cp_min_strip = cp_min_unknown >= 0 ? mesh->panels[layout.unknown_panel[cp_min_unknown]].strip : -1;
  const int cp_min_index = cp_min_unknown >= 0 ? mesh->panels[layout.unknown_panel[cp_min_unknown]].chord_index : -1;

  // --- summary.json ------------------------------------------------------------------------------
  Status run = Status::Ok();
  Json jp = Json::array();
  for (const SigmaPoint& p : points) {
    const bool v = p.status.ok() || p.status.code == StatusCode::kNotConverged;
    double lb, hb, lf, hf;
    SideExtent(p.cavity, Side::kBack, &lb, &hb);
    SideExtent(p.cavity, Side::kFace, &lf, &hf);
    Json j;
    j["sigma_n"] = p.sigma;
    AddCavityIterationJson(p.status, p.cavity, &j);
    j["KT"] = FiniteOrNull(v ? p.cav.kt : NAN);
    j["KQ"] = FiniteOrNull(v ? p.cav.kq : NAN);
    j["eta"] = FiniteOrNull(v ? p.cav.eta : NAN);
    j["KT_inviscid"] = FiniteOrNull(v ? p.cav.kt_inviscid : NAN);
    j["KQ_inviscid"] = FiniteOrNull(v ? p.cav.kq_inviscid : NAN);
    j["volume_m3"] = FiniteOrNull(v ? p.cavity.volume : NAN);
    j["area_m2"] = FiniteOrNull(v ? p.cavity.area : NAN);
    j["wake_volume_m3"] = FiniteOrNull(v ? p.cavity.wake_volume : NAN);
    j["back"] = {{"max_length_ratio", lb}, {"max_thickness_m", hb}};
    j["face"] = {{"max_length_ratio", lf}, {"max_thickness_m", hf}};
    j["solve_s"] = p.seconds;
    jp.push_back(j);
    if (!p.status.ok() && (run.ok() || (run.code == StatusCode::kNotConverged && p.status.code != StatusCode::kNotConverged))) {
      run.code = p.status.code;
      run.message = "sigma_n = " + Fmt(p.sigma, 4) + ": " + p.status.message;
    }
  }
  const SigmaPoint* first = points.empty() ? nullptr : &points[0];
  ctx.summary["points"] = jp;
  ctx.summary["cavitation"] = {
      {"J", J},
      {"sigma_basis", "sigma_n = (p0 - p_v)/(rho n^2 D^2 / 2)"},
      {"KT_wetted", FiniteOrNull(first ? first->wet.kt : NAN)},
      {"KQ_wetted", FiniteOrNull(first ? first->wet.kq : NAN)},
      {"cp_min_wetted", cp_min},
      {"inception_sigma_n", -cp_min},
      {"cp_min_strip", cp_min_strip},
      {"cp_min_chord_index", cp_min_index},
      {"length_method", ToName(c.cavitation.options.length_method)},
      {"back", c.cavitation.options.back},
      {"face", c.cavitation.options.face},
      {"detachment", ToName(c.cavitation.options.detachment)},
      {"unknowns", solver.lifting().size()},
      {"cached_cavity_columns", cavitating.cavity_solver().cached_columns()},
      {"assembly_s", solver.lifting().assembly_seconds()},
      {"lu_s", solver.lifting().factor_seconds()},
      {"total_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};

  // --- cavitation.csv, cavity_strips.csv, cavity_cp.csv ---------------------------------------------
  {
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": steady sheet cavitation of case " << c.name << " at J = " << FormatNumber(J)
       << "; sigma_n on n^2 D^2; KT, 10KQ friction-corrected (none under the cavity); wetted -Cp_min = "
       << FormatNumber(-cp_min) << " (inception sigma_n)\n";
    os << "sigma_n,KT,10KQ,eta,KT_wetted,10KQ_wetted,volume_m3,area_m2,back_max_length_ratio,back_max_thickness_m,"
          "face_max_length_ratio,iterations,status\n";
    for (const SigmaPoint& p : points) {
      const bool v = p.status.ok() || p.status.code == StatusCode::kNotConverged;
      double lb, hb, lf, hf;
      SideExtent(p.cavity, Side::kBack, &lb, &hb);
      SideExtent(p.cavity, Side::kFace, &lf, &hf);
      os << FormatNumber(p.sigma) << ',' << (v ? FiniteCell(p.cav.kt) : "") << ',' << (v ? FiniteCell(10 * p.cav.kq) : "")
         << ',' << (v ? FiniteCell(p.cav.eta) : "") << ',' << FiniteCell(p.wet.kt) << ',' << FiniteCell(10 * p.wet.kq)
         << ',' << (v ? FiniteCell(p.cavity.volume) : "") << ',' << (v ? FiniteCell(p.cavity.area) : "") << ','
         << FiniteCell(lb) << ',' << FiniteCell(hb) << ',' << FiniteCell(lf) << ',' << p.cavity.iterations << ','
         << StatusName(p.status.code) << '\n';
    }
    WriteCsvAtomically(ctx.out_dir / "cavitation.csv", os.str());
  }
  const std::vector<double> strip_r = StripRadii(surface, *mesh);
  {
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": cavity per strip and side of case " << c.name
       << "; detachment_ratio, length_ratio = LE-to-detachment arclength, cavity length (from the detachment) /"
          " LE-to-TE arclength of the side (above 1: a supercavity, closing wake_length_m behind the TE);"
          " expanded blade: x_le_over_D = r theta_s / cos(phi) / D - chord_over_D / 2 (skew along the pitch helix)\n";
    os << "sigma_n,strip,r_R,side,active,reaches_te,detachment_ratio,length_ratio,length_m,closure,max_thickness_m,"
          "x_le_over_D,chord_over_D,supercavitating,wake_length_m\n";
    for (const SigmaPoint& p : points)
      for (const CavityStripResult& s : p.cavity.strips) {
        const double r = strip_r[static_cast<std::size_t>(s.ring)];
        const double chord = prop.chord(r);
        const double x_mid = 0.5 * r * prop.skew_deg(r) * kDegToRad / std::cos(surface.PitchAngle(r));
        os << FormatNumber(p.sigma) << ',' << s.ring << ',' << Fmt(r, 8) << ',' << SideName(s.side) << ','
           << (s.active ? 1 : 0) << ',' << (s.reaches_te ? 1 : 0) << ',' << FiniteCell(s.detachment / s.side_length)
           << ',' << FiniteCell(s.length_ratio) << ','
           << FiniteCell(s.length) << ',' << FiniteCell(s.closure) << ',' << FiniteCell(s.max_thickness) << ','
           << Fmt(x_mid - 0.5 * chord, 8) << ',' << Fmt(chord, 8) << ',' << (s.supercavitating ? 1 : 0) << ','
           << FiniteCell(s.wake_length) << '\n';
      }
    WriteCsvAtomically(ctx.out_dir / "cavity_strips.csv", os.str());
  }
  {
    const int n_side = mesh->chord_stations - 1, ring = layout.ring;
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": chordwise pressure with the cavity, case " << c.name
       << ", at the strip nearest each output.cp_radii radius; cp on n^2 D^2 (= -sigma_n on the cavity)\n";
    os << "sigma_n,r_R_requested,strip,r_R,x_c,cp_back,cp_face,cavity_back,cavity_face\n";
    const bool sharp = ring == 2 * n_side && static_cast<int>(mesh->xc.size()) == n_side + 1;
    for (const SigmaPoint& p : points) {
      if (!sharp || p.cav.flow.cp.size() != layout.size()) continue;
      for (double rr : c.output.cp_radii) {
        const std::size_t j = NearestStrip(strip_r, rr);
        for (int st = 0; st < n_side; ++st) {
          const double xc = 0.5 * (mesh->xc[static_cast<std::size_t>(st)] + mesh->xc[static_cast<std::size_t>(st + 1)]);
          const int base = static_cast<int>(j) * ring;
          const int ub = layout.grid[static_cast<std::size_t>(base + n_side + st)];
          const int uf = layout.grid[static_cast<std::size_t>(base + n_side - 1 - st)];
          os << FormatNumber(p.sigma) << ',' << FormatNumber(rr) << ',' << j << ',' << Fmt(strip_r[j], 8) << ','
             << Fmt(xc, 8) << ',' << FiniteCell(p.cav.flow.cp[ub]) << ',' << FiniteCell(p.cav.flow.cp[uf]) << ','
             << FiniteCell(p.cavity.cavity_fraction[ub]) << ',' << FiniteCell(p.cavity.cavity_fraction[uf]) << '\n';
        }
      }
    }
    WriteCsvAtomically(ctx.out_dir / "cavity_cp.csv", os.str());
  }

  // --- VTU: C_p and thickness on the panels, the cavity surface ------------------------------------------
  if (c.output.vtu) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const SigmaPoint& p = points[i];
      if (p.cav.flow.cp.size() != layout.size() || p.cavity.thickness.size() != layout.size()) continue;
      const std::size_t np = mesh->panels.size();
      VtuField cp{1, std::vector<double>(np, 0.0)}, h{1, std::vector<double>(np, 0.0)}, fr{1, std::vector<double>(np, 0.0)};
      const WakeCellGap gaps = WakeGaps(*mesh, cavitating.host(), p.cavity);
      for (std::size_t k = 0; k < np; ++k) {
        const Panel& panel = mesh->panels[k];
        if (panel.kind == PanelKind::kWake) {
          const auto g = gaps.find({panel.strip, panel.chord_index});
          if (g != gaps.end()) h.values[k] = std::abs(g->second);  // the wall gap behind the TE
          continue;
        }
        const int u = layout.fold[k];
        if (u < 0) continue;
        cp.values[k] = p.cav.flow.cp[u];
        h.values[k] = p.cavity.thickness[u];
        fr.values[k] = p.cavity.cavity_fraction[u];
      }
      const std::string tag = std::to_string(i);
      WritePanelMeshVtu(ctx.out_dir / ("panels_sigma_" + tag + ".vtu"), *mesh, {},
                        {{"cp", cp}, {"cavity_thickness", h}, {"cavity_fraction", fr}});
      WritePanelMeshVtu(ctx.out_dir / ("cavity_surface_" + tag + ".vtu"), DisplacedByCavity(*mesh, layout, p.cavity.thickness, gaps),
                        {}, {{"cavity_thickness", h}});
    }
  }

  RunPlotScript("cavitation.py", {ctx.out_dir.string(), "--title=" + c.name}, ctx.out_dir,
                "cavitation.png, cavity_planform.png and cavity_cp.png", ctx.out);
  ctx.out << "  cavitation  : J " << FormatNumber(J) << ", " << points.size() << " cavitation numbers, wetted -C_p,min "
          << Fmt(-cp_min, 4) << " (inception sigma_n), " << solver.lifting().size() << " unknowns, "
          << cavitating.cavity_solver().cached_columns() << " cavity columns\n";
  return run;
}

}  // namespace hf

#include "studies/app/foil_cavitation_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/core/format.hpp"
#include "solver/bem/cavity_solver.hpp"
#include "solver/bem/eigen_threads.hpp"
#include "solver/bem/foil2d.hpp"
#include "solver/bem/linear_cavity_2d.hpp"
#include "studies/app/cavity_json.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/app/plots.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The smallest sigma / (2 alpha) of the linear partial-cavity branch, at l = 3/4 (linear_cavity_2d.hpp).
const double kPartialBranchMinimum = 3 * std::sqrt(3.0);

/// The cavity of one side, in chords.
struct SideCavity {
  bool active = false, reaches_te = false;
  bool supercavitating = false;  ///< the cavity closes on the wake behind the TE
  double wake_length = 0;    ///< cavity length behind the TE along the wake [c]
  double length = 0;         ///< along the surface from the detachment (and on along the wake) [c]
  double detachment_x = 0;   ///< x/c of the detachment (0: at the LE)
  double length_ratio = 0;   ///< over the side's LE-to-TE arclength [-]
  double end_x = 0;          ///< x/c of the cavity end (0 without a cavity; behind the TE for a supercavity)
  double max_thickness = 0;  ///< [c]
};

/// The linear-theory reference of one point (flat plate at |alpha|, sigma).
struct LinearReference {
  std::string status = "ok";  ///< ok, no_partial_solution, or the solver's status name
  std::string branch = "partial";  ///< partial or super: the branch of the panel method's cavity
  std::string message;
  double sigma_over_2alpha = NAN, length = NAN, cl = NAN, area = NAN, max_thickness = NAN;
};

/// One cavitation number of the sweep.
struct FoilPoint {
  double sigma = 0;
  Status status;
  CavitatingFlow cavity;
  double cl = NAN, cd = NAN;
  SideCavity back, face;
  LinearReference linear;
  double seconds = 0;
  /// Values are reported for converged points and, as their last iterate, for not_converged ones.
  bool has_values() const { return status.ok() || status.code == StatusCode::kNotConverged; }
};

/// The point at arclength xi downstream of the LE along `side`, and the outward normal of the panel
/// it lies on. Ring order: panels 0..le-1 on the face (TE -> LE), le..K-1 on the back (LE -> TE).
Vec2 SurfacePoint(const Foil2dSolver& foil, Side side, double xi, Vec2* normal) {
  const CavityRing& ring = foil.cavity_surface().rings[0];
  const std::vector<Vec2>& nodes = foil.nodes();
  const int le = ring.le_edge, k_total = foil.size();
  const double s = side == Side::kBack ? ring.edge[le] + xi : ring.edge[le] - xi;
  int k = side == Side::kBack ? le : 0;
  const int last = side == Side::kBack ? k_total - 1 : le - 1;
  while (k < last && ring.edge[k + 1] < s) ++k;
  const double len = ring.edge[k + 1] - ring.edge[k];
  const double t = std::clamp(len > 0 ? (s - ring.edge[k]) / len : 0.0, 0.0, 1.0);
  const Vec2 d = nodes[k + 1] - nodes[k];
  if (normal) *normal = Vec2(-d.y(), d.x()).normalized();  // the ring runs clockwise: +90 deg points out
  return nodes[k] + t * d;
}

Vec2 PanelNormal(const Foil2dSolver& foil, int k) {
  const Vec2 d = foil.nodes()[k + 1] - foil.nodes()[k];
  return Vec2(-d.y(), d.x()).normalized();
}

SideCavity SideOf(const Foil2dSolver& foil, const CavitatingFlow& f, Side side) {
  SideCavity c;
  for (const CavityStripResult& s : f.strips) {
    if (s.side != side || !s.active) continue;
    c.active = true;
    c.reaches_te = s.reaches_te;
    c.length = s.length;
    c.length_ratio = s.length_ratio;
    c.detachment_x = SurfacePoint(foil, side, s.detachment, nullptr).x();
    c.supercavitating = s.supercavitating;
    c.wake_length = s.wake_length;
    // a supercavity ends on the wake line, which leaves the TE along the inflow
    const Vec3& u = foil.inflow().front();
    c.end_x = s.supercavitating ? foil.nodes().front().x() + s.wake_length * u.x() / u.norm()
                                : SurfacePoint(foil, side, s.detachment + s.length, nullptr).x();
    c.max_thickness = s.max_thickness;
  }
  return c;
}

LinearReference Linear(double alpha, double sigma, bool super) {
  LinearReference r;
  if (super) r.branch = "super";
  const double a = std::abs(alpha);
  if (!(a > 0)) {
    r.status = "no_partial_solution";
    r.message = "alpha = 0: no lift, no linear partial cavity";
    return r;
  }
  r.sigma_over_2alpha = sigma / (2 * a);
  if (!super && r.sigma_over_2alpha < kPartialBranchMinimum) {
    r.status = "no_partial_solution";
    r.message = "sigma/(2 alpha) = " + Fmt(r.sigma_over_2alpha, 4) + " is below the partial branch's minimum 3 sqrt(3) = " +
                Fmt(kPartialBranchMinimum, 4) + ": linear theory has a supercavity only";
    return r;
  }
  LinearCavityResult res;
  const Status st =
      SolveLinearCavityForSigma(a, sigma, super ? CavityBranch::kSuper : CavityBranch::kPartial, LinearCavityOptions{}, &res);
  if (!st.ok()) {
    r.status = StatusName(st.code);
    r.message = st.message;
    return r;
  }
  const double sign = alpha < 0 ? -1.0 : 1.0;
  r.length = res.length;
  r.cl = sign * res.lift_coefficient;
  r.area = res.cavity_area;
  r.max_thickness = res.max_thickness;
  return r;
}

/// The suction side's length over linear theory's (the back for alpha >= 0); NaN (null) without a
/// linear solution or when cavitation.back / cavitation.face does not allow a cavity there.
double LengthOverLinear(const FoilPoint& p, double alpha, const CavityOptions& o) {
  if (!p.has_values() || p.linear.status != "ok" || !(p.linear.length > 0) || !(alpha < 0 ? o.face : o.back)) return NAN;
  return (alpha < 0 ? p.face : p.back).length / p.linear.length;
}

Json SideJson(const SideCavity& c) {
  return {{"active", c.active},
          {"reaches_te", c.reaches_te},
          {"supercavitating", c.supercavitating},
          {"wake_length_over_chord", c.wake_length},
          {"length_over_chord", c.length},
          {"length_over_side", c.length_ratio},
          {"end_x_over_c", c.end_x},
          {"max_thickness_over_chord", c.max_thickness}};
}

/// Column names per sigma, made unique when a value is repeated in the sweep.
std::vector<std::string> SigmaLabels(const std::vector<FoilPoint>& points) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::string s = FormatNumber(points[i].sigma);
    if (!used.insert(s).second) s += "_" + std::to_string(i);
    used.insert(s);
    out.push_back(s);
  }
  return out;
}

std::string Header(const RunConfig& c, const std::string& what) {
  const FoilSectionConfig& f = c.foil_section;
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": " << what << ", case " << c.name << ": " << ToName(f.thickness_form)
     << " t/c = " << FormatNumber(f.thickness_ratio) << ", mean line " << ToName(f.meanline) << " f/c = "
     << FormatNumber(f.camber_ratio) << ", alpha = " << FormatNumber(f.angle_of_attack_deg) << " deg, "
     << f.panels_per_side << " panels per side\n";
  os << "# units: lengths over the chord c (c = 1), areas over c^2; C_p on rho U^2 / 2; C_L, C_D per unit span on rho U^2 c / 2;"
        " sigma = (p_inf - p_v)/(rho U^2 / 2)\n";
  return os.str();
}

void WriteSweepCsv(const AnalysisContext& ctx, const std::vector<FoilPoint>& points, const Foil2dFlow& wet, double cp_min,
                   double alpha) {
  std::ostringstream os;
  os << Header(ctx.config, "2-D sheet cavitation") << "# wetted: C_L = " << FormatNumber(wet.cl) << ", -Cp_min = " << FormatNumber(-cp_min)
     << " (inception sigma); linear_*: flat plate at the same |alpha| and sigma (linear theory, on the branch of the panel method's cavity: partial, or super when it closes behind the TE);"
        " length_over_linear = suction-side length / linear length\n";
  os << "sigma,status,iterations,length_over_chord,length_over_side,end_x_over_c,area_over_c2,max_thickness_over_c,CL,CD,"
        "face_length_over_chord,face_max_thickness_over_c,linear_status,linear_length_over_chord,linear_CL,linear_area_over_c2,"
        "length_over_linear,CL_wetted,supercavitating,wake_length_over_chord,linear_branch\n";
  for (const FoilPoint& p : points) {
    const bool v = p.has_values();
    const auto cell = [&](double x) { return v ? FiniteCell(x) : std::string(); };
    os << FormatNumber(p.sigma) << ',' << StatusName(p.status.code) << ',' << p.cavity.iterations << ',' << cell(p.back.length)
       << ',' << cell(p.back.length_ratio) << ',' << cell(p.back.end_x) << ',' << cell(p.cavity.volume + p.cavity.wake_volume) << ','
       << cell(p.back.max_thickness) << ',' << cell(p.cl) << ',' << cell(p.cd) << ',' << cell(p.face.length) << ','
       << cell(p.face.max_thickness) << ',' << p.linear.status << ',' << FiniteCell(p.linear.length) << ','
       << FiniteCell(p.linear.cl) << ',' << FiniteCell(p.linear.area) << ',' << FiniteCell(LengthOverLinear(p, alpha, ctx.config.cavitation.options)) << ','
       << FiniteCell(wet.cl) << ',' << (p.back.supercavitating || p.face.supercavitating ? 1 : 0) << ','
       << cell(p.back.supercavitating ? p.back.wake_length : p.face.wake_length) << ',' << p.linear.branch << '\n';
  }
  WriteCsvAtomically(ctx.out_dir / "foil_cavitation.csv", os.str());
}

void WriteCpCsv(const AnalysisContext& ctx, const Foil2dSolver& foil, const std::vector<FoilPoint>& points, const Foil2dFlow& wet) {
  const int k_total = foil.size(), le = foil.cavity_surface().rings[0].le_edge;
  const std::vector<std::string> labels = SigmaLabels(points);
  std::ostringstream os;
  os << Header(ctx.config, "chordwise pressure and cavity thickness")
     << "# one row per panel in ring order (face TE -> LE -> back TE): control point (x_c, y_c), outward normal (nx, ny);"
        " cp = -sigma on the cavity; h_over_c = mean cavity thickness over the panel (0: wetted); empty: not computed\n";
  os << "panel,side,x_c,y_c,nx,ny,cp_wetted";
  for (const std::string& l : labels) os << ",cp_sigma_" << l;
  for (const std::string& l : labels) os << ",h_over_c_sigma_" << l;
  os << '\n';
  for (int k = 0; k < k_total; ++k) {
    const Vec3& x = foil.cavity_surface().point[static_cast<std::size_t>(k)];
    const Vec2 n = PanelNormal(foil, k);
    os << k << ',' << (k >= le ? "back" : "face") << ',' << Fmt(x.x(), 10) << ',' << Fmt(x.y(), 10) << ',' << Fmt(n.x(), 10)
       << ',' << Fmt(n.y(), 10) << ',' << FiniteCell(wet.cp[k]);
    for (const FoilPoint& p : points)
      os << ',' << (p.has_values() && p.cavity.cp.size() == static_cast<Eigen::Index>(k_total) ? FiniteCell(p.cavity.cp[k]) : std::string());
    for (const FoilPoint& p : points)
      os << ',' << (p.has_values() && p.cavity.thickness.size() == static_cast<Eigen::Index>(k_total) ? FiniteCell(p.cavity.thickness[k]) : std::string());
    os << '\n';
  }
  WriteCsvAtomically(ctx.out_dir / "cavity_cp.csv", os.str());
}

void WriteShapeCsv(const AnalysisContext& ctx, const Foil2dSolver& foil, const std::vector<FoilPoint>& points) {
  std::ostringstream os;
  os << Header(ctx.config, "cavity thickness along the surface")
     << "# per sigma and cavitating side, at the panel edges from the detachment (xi = 0) to the cavity end (the last row, where"
        " h is the closure residual): the surface point (x_c, y_c), the thickness h normal to it and the cavity surface"
        " (x_c, y_c) + h n\n";
  os << "sigma,side,xi_over_c,x_c,y_c,h_over_c,x_cavity_c,y_cavity_c\n";
  for (const FoilPoint& p : points) {
    if (!p.has_values()) continue;
    for (const CavityStripResult& s : p.cavity.strips) {
      if (!s.active) continue;
      for (std::size_t i = 0; i < s.xi.size() && i < s.thickness.size(); ++i) {
        Vec2 n;
        const Vec2 x = SurfacePoint(foil, s.side, s.detachment + s.xi[i], &n);
        const Vec2 c = x + s.thickness[i] * n;
        os << FormatNumber(p.sigma) << ',' << (s.side == Side::kBack ? "back" : "face") << ',' << FiniteCell(s.xi[i]) << ','
           << Fmt(x.x(), 10) << ',' << Fmt(x.y(), 10) << ',' << FiniteCell(s.thickness[i]) << ',' << FiniteCell(c.x()) << ','
           << FiniteCell(c.y()) << '\n';
      }
    }
  }
  WriteCsvAtomically(ctx.out_dir / "cavity_shape.csv", os.str());
}

}  // namespace

void PrintFoilSection(const RunConfig& c, std::ostream& out) {
  const FoilSectionConfig& f = c.foil_section;
  out << "case " << c.name << " (2-D section, analysis " << c.analysis << ") from " << c.source.string() << "\n";
  out << "  section     : " << ToName(f.thickness_form) << " t/c " << FormatNumber(f.thickness_ratio) << ", mean line "
      << ToName(f.meanline) << " f/c " << FormatNumber(f.camber_ratio) << ", unit chord at alpha "
      << FormatNumber(f.angle_of_attack_deg) << " deg; " << f.panels_per_side << " panels per side (" << 2 * f.panels_per_side
      << " unknowns); " << c.cavitation.sigma_values.size() << " cavitation numbers\n";
}

Status FoilCavitationAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const FoilSectionConfig& fs = c.foil_section;
  const auto t0 = Clock::now();
  // Dense LU, products and solves on one thread (docs/conventions.md 9.7): Eigen's own threads were
  // measured 4 times slower on two busy cores (flat_plate_cavity.yaml: 5.5 s against 1.3 s).
  ScopedEigenSingleThread one;
  const double alpha = fs.angle_of_attack_deg * kDegToRad;
  const SectionShape shape(fs.thickness_form, fs.meanline, true);
  Foil2dSolver foil(shape, fs.thickness_ratio, fs.camber_ratio, fs.panels_per_side, alpha);
  foil.set_wake_extent(ctx.config.cavitation.wake_extent);
  if (!foil.status().ok()) return foil.status();
  const Foil2dFlow wet = foil.SolveWetted();
  if (!wet.status.ok()) return wet.status;
  const double build_s = Since(t0);
  const int k_total = foil.size(), le = foil.cavity_surface().rings[0].le_edge;

  // Wetted inception: the lowest C_p of the section, and where it is.
  int k_min = 0;
  for (int k = 1; k < k_total; ++k)
    if (wet.cp[k] < wet.cp[k_min]) k_min = k;
  const double cp_min = wet.cp[k_min];

  CavityKuttaSolution start;
  start.phi = wet.phi;
  start.velocity = wet.velocity;
  start.delta_phi = Eigen::VectorXd::Constant(1, wet.delta_phi);
  CavitySolver cavity(foil);
  std::vector<FoilPoint> points(c.cavitation.sigma_values.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    FoilPoint& p = points[i];
    p.sigma = c.cavitation.sigma_values[i];
    CavityOptions o = c.cavitation.options;
    o.sigma = p.sigma;
    const auto ts = Clock::now();
    p.status = cavity.Solve(foil.inflow(), foil.speed(), foil.wetted_source(), foil.explicit_potential(), start, wet.cp, o,
                            &p.cavity);
    if (p.has_values() && p.cavity.cp.size() == static_cast<Eigen::Index>(k_total)) {
      foil.Forces(p.cavity.cp, &p.cl, &p.cd);
      p.back = SideOf(foil, p.cavity, Side::kBack);
      p.face = SideOf(foil, p.cavity, Side::kFace);
    }
    p.linear = Linear(alpha, p.sigma, (alpha < 0 ? p.face : p.back).supercavitating);
    p.seconds = Since(ts);
    ctx.out << "  sigma " << std::setw(7) << Fmt(p.sigma, 4) << ": " << StatusName(p.status.code) << ", "
            << p.cavity.iterations << " iterations, l/c " << Fmt(alpha < 0 ? p.face.length : p.back.length, 4)
            << (alpha < 0 ? " on the face" : "") << " (linear theory "
            << (p.linear.status == "ok" ? Fmt(p.linear.length, 4) : p.linear.status) << "), C_L " << Fmt(p.cl, 4) << std::endl;
  }

  // --- summary.json ------------------------------------------------------------------------------
  Status run = Status::Ok();
  Json jp = Json::array();
  for (const FoilPoint& p : points) {
    const bool v = p.has_values();
    const auto value = [&](double x) { return FiniteOrNull(v ? x : NAN); };
    Json j;
    j["sigma"] = p.sigma;
    AddCavityIterationJson(p.status, p.cavity, &j);
    j["length_over_chord"] = value(p.back.length);
    j["length_over_side"] = value(p.back.length_ratio);
    j["end_x_over_c"] = value(p.back.end_x);
    j["detachment_x_over_c"] = value(p.back.detachment_x);
    j["reaches_te"] = p.back.reaches_te;
    j["supercavitating"] = p.back.supercavitating;
    j["wake_length_over_chord"] = value(p.back.wake_length);
    j["area_over_chord2"] = value(p.cavity.volume + p.cavity.wake_volume);
    j["wake_area_over_chord2"] = value(p.cavity.wake_volume);
    j["max_thickness_over_chord"] = value(p.back.max_thickness);
    j["CL"] = value(p.cl);
    j["CD"] = value(p.cd);
    j["face"] = SideJson(p.face);
    j["linear_theory"] = {{"status", p.linear.status},
                          {"branch", p.linear.branch},
                          {"message", p.linear.message},
                          {"sigma_over_2alpha", FiniteOrNull(p.linear.sigma_over_2alpha)},
                          {"length_over_chord", FiniteOrNull(p.linear.length)},
                          {"CL", FiniteOrNull(p.linear.cl)},
                          {"area_over_chord2", FiniteOrNull(p.linear.area)},
                          {"max_thickness_over_chord", FiniteOrNull(p.linear.max_thickness)}};
    j["length_over_linear"] = FiniteOrNull(LengthOverLinear(p, alpha, c.cavitation.options));
    j["solve_s"] = p.seconds;
    jp.push_back(j);
    if (!p.status.ok() && (run.ok() || (run.code == StatusCode::kNotConverged && p.status.code != StatusCode::kNotConverged))) {
      run.code = p.status.code;
      run.message = "sigma = " + Fmt(p.sigma, 4) + ": " + p.status.message;
    }
  }
  const Vec3& x_min = foil.cavity_surface().point[static_cast<std::size_t>(k_min)];
  ctx.summary["foil"] = {{"thickness_form", ToName(fs.thickness_form)},
                         {"meanline", ToName(fs.meanline)},
                         {"thickness_ratio", fs.thickness_ratio},
                         {"camber_ratio", fs.camber_ratio},
                         {"angle_of_attack_deg", fs.angle_of_attack_deg},
                         {"panels_per_side", fs.panels_per_side},
                         {"panels", k_total},
                         {"chord", 1.0},
                         {"sigma_values", c.cavitation.sigma_values}};
  ctx.summary["wetted"] = {{"CL", wet.cl},
                           {"CD", wet.cd},
                           {"cp_min", cp_min},
                           {"inception_sigma", -cp_min},
                           {"cp_min_x_over_c", x_min.x()},
                           {"cp_min_side", k_min >= le ? "back" : "face"}};
  ctx.summary["points"] = jp;
  ctx.summary["foil_cavitation"] = {
      {"sigma_basis", "sigma = (p_inf - p_v)/(rho U^2 / 2)"},
      {"length_method", ToName(c.cavitation.options.length_method)},
      {"back", c.cavitation.options.back},
      {"face", c.cavitation.options.face},
      {"detachment", ToName(c.cavitation.options.detachment)},
      {"linear_theory",
       "flat plate at |alpha| and the same sigma, on the branch of the panel method's cavity (partial, or super for a cavity "
       "closing behind the TE; solver/bem/linear_cavity_2d.hpp); compared with the suction "
       "side's cavity (back for alpha >= 0). The panel method's cavity is longer: an O(alpha) nonlinear Bernoulli effect "
       "(cavity speed U sqrt(1 + sigma), not U (1 + sigma/2)), the thickness, and its grid error (about N^-0.75); see "
       "length_over_linear"},
      {"unknowns", k_total},
      {"cached_cavity_columns", cavity.cached_columns()},
      {"build_s", build_s},
      {"total_s", Since(t0)}};

  // --- tables and plots ------------------------------------------------------------------------------
  WriteSweepCsv(ctx, points, wet, cp_min, alpha);
  WriteCpCsv(ctx, foil, points, wet);
  WriteShapeCsv(ctx, foil, points);
  RunPlotScript("foil_cavitation.py", {ctx.out_dir.string(), "--title=" + c.name}, ctx.out_dir,
                "foil_cavitation.png, foil_cavity_cp.png and foil_cavity_shape.png", ctx.out);
  ctx.out << "  wetted      : C_L " << Fmt(wet.cl, 5) << ", -C_p,min " << Fmt(-cp_min, 4) << " at x/c " << Fmt(x_min.x(), 3)
          << " (" << (k_min >= le ? "back" : "face") << "; inception sigma), " << k_total << " unknowns, "
          << cavity.cached_columns() << " cavity columns, " << Fmt(Since(t0), 3) << " s\n";
  return run;
}

}  // namespace hf

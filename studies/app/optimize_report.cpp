#include "studies/app/optimize_report.hpp"

#include <algorithm>
#include <cmath>

#include "parametrization/core/finite_output.hpp"
#include "parametrization/geometry/blade_variable.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/app/optimize_history.hpp"
#include "studies/app/structural_model.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

/// Separation of every mode in range from every order (the final check of the optimisation).
/// A mode in the excitation range is clear when its separation is at least the margin (the
/// constraints carry a guard of the feasibility tolerance, so an accepted design meets it fully).
Json SeparationJson(const FrequencyWindowSetup& w, const Eigen::VectorXd& f, double margin, bool* all_clear) {
  const std::vector<int> orders = w.Orders();
  const double top = orders.empty() ? 0 : (1 + margin) * orders.back() * w.rpm_max / 60.0;
  Json j = Json::array();
  *all_clear = true;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const Separation s = WorstSeparation(w, f[i]);
    const bool in_range = f[i] <= top;
    const bool clear = !in_range || s.relative >= margin * (1 - 1e-12);
    if (!clear) *all_clear = false;
    j.push_back({{"mode", i + 1}, {"f_hz", f[i]}, {"f_over_shaft_rate", f[i] / (w.rpm / 60.0)}, {"nearest_order", s.order},
                 {"separation", s.relative}, {"in_excitation_range", in_range}, {"clear_of_margin", clear}});
  }
  return j;
}

Json PointJson(const PropellerProblem& pb, const DesignPoint& p, const Eigen::VectorXd& x) {
  std::vector<int> match;
  std::vector<double> mac;
  const Eigen::VectorXd ft = pb.TrackedFrequencies(p, &match, &mac);
  Json j;
  j["x"] = VectorJson(x);
  j["KT"] = p.kt;
  j["KQ"] = p.kq;
  j["eta0"] = p.eta;
  j["mass_kg"] = p.mass;
  j["ks_stress"] = pb.Functional(p, DesignFunctional::kKsStress);
  j["max_stress_pa"] = p.max_stress;
  if (pb.setup().design.force.enabled) j["force_harmonic"] = p.force_harmonic;
  j["youngs_modulus_pa"] = p.youngs_modulus;
  j["wet_frequencies_hz"] = VectorJson(p.frequencies_hz);
  j["tracked_frequencies_hz"] = VectorJson(ft);
  j["tracked_mac"] = VectorJson(Eigen::Map<const Eigen::VectorXd>(mac.data(), static_cast<Eigen::Index>(mac.size())));
  return j;
}

/// Each variable's change over its range, whether it ends at a bound, and its first-order share of
/// the objective change from the start's gradient `g0` (when recorded).
Json VariableChangesJson(const ProblemDefinition& def, const Eigen::VectorXd& x0, const Eigen::VectorXd& x_final,
                         const Eigen::VectorXd& g0) {
  Json vj = Json::array();
  double total = 0;
  if (g0.size() == x0.size())
    for (int k = 0; k < def.n(); ++k) total += g0[k] * (x_final[k] - x0[k]);
  for (int k = 0; k < def.n(); ++k) {
    Json e = {{"name", def.variables[k].name}, {"start", x0[k]}, {"final", x_final[k]},
              {"change_over_range", def.variables[k].fixed() ? 0.0 : (x_final[k] - x0[k]) / (def.variables[k].upper - def.variables[k].lower)},
              {"at_bound", x_final[k] <= def.variables[k].lower + 1e-9 ? "lower" : x_final[k] >= def.variables[k].upper - 1e-9 ? "upper" : ""}};
    if (g0.size() == x0.size()) {
      e["start_gradient"] = g0[k];
      e["linear_objective_change"] = g0[k] * (x_final[k] - x0[k]);
      e["share_of_linear_change"] = total != 0 ? g0[k] * (x_final[k] - x0[k]) / total : 0.0;
    }
    vj.push_back(e);
  }
  return vj;
}

}  // namespace

Json ProblemJson(const RunConfig& c, const PropellerProblem& problem, const ProblemDefinition& def) {
  const PropellerProblemSetup& setup = problem.setup();
  Json o;
  o["objective"] = ToName(c.optimize.problem.objective);
  o["objective_start_value"] = problem.objective_reference();
  o["model"] = "rigid-blade steady BEM loads (no deformed-blade iteration), mesher's wake panels (no re-panelling), lumped added mass "
               "(key blade, all blades in phase, frozen wake), prestress of centrifugal + mean hydrodynamic load, Coriolis neglected";
  o["stress_reference_pa"] = setup.design.stress_reference;
  o["constraint_guard"] = setup.constraint_guard;
  o["variables"] = Json::array();
  for (const PropellerVariable& v : setup.design.variables)
    o["variables"].push_back({{"name", v.name}, {"quantity", v.youngs_modulus ? "youngs_modulus" : ToString(v.blade.quantity)},
                              {"index", v.youngs_modulus ? -1 : v.blade.index},
                              {"mode", v.youngs_modulus ? ToName(BladeVariable::Mode::kScale) : ToName(v.blade.mode)},
                              {"lower", v.lower}, {"upper", v.upper}, {"start", v.initial()}});
  o["inequalities"] = def.inequality_names;
  o["equalities"] = def.equality_names;
  Json windows = Json::array();
  for (const FrequencyWindow& w : problem.windows())
    windows.push_back({{"mode", w.mode}, {"start_hz", w.start_hz}, {"order_below", w.order_below}, {"order_above", w.order_above},
                       {"lower_hz", w.lower_hz}, {"upper_hz", w.upper_hz}, {"start_inside", w.start_inside}});
  if (setup.frequencies) {
    o["frequency_windows"] = windows;
    o["excitation_orders"] = setup.windows.Orders();
    o["margin"] = setup.windows.margin;
    o["rpm_range"] = {setup.windows.rpm_min, setup.windows.rpm_max};
  }
  o["start"] = PointJson(problem, problem.start(), problem.StartX());
  return o;
}

void ReportStart(std::ostream& out, const RunConfig& c, const PropellerProblem& problem, const ProblemDefinition& def) {
  const DesignPoint& start = problem.start();
  out << "  optimize    : " << def.n() << " variables, " << def.m() << " inequality and " << def.p() << " equality constraints; objective "
      << ToName(c.optimize.problem.objective) << "\n                start: K_T " << Fmt(start.kt, 6) << ", mass " << Fmt(start.mass, 5) << " kg, max stress "
      << Fmt(start.max_stress, 4) << " Pa, wet f " << Fmt(start.frequencies_hz.size() ? start.frequencies_hz[0] : 0.0, 5) << " Hz ("
      << Fmt(start.frequencies_hz.size() ? start.frequencies_hz[0] / (c.flow.rpm / 60) : 0.0, 4) << " shaft orders); one evaluation "
      << Fmt(start.timings.Total(), 3) << " s\n";
  for (const FrequencyWindow& w : problem.windows())
    out << "                mode " << w.mode << ": " << Fmt(w.start_hz, 5) << " Hz "
        << (w.order_below && w.order_above ? "between orders " + std::to_string(w.order_below) + " and " + std::to_string(w.order_above)
            : w.order_below                ? "above order " + std::to_string(w.order_below)
                                           : "below order " + std::to_string(w.order_above))
        << " -> window [" << Fmt(w.lower_hz, 5) << ", " << (w.upper_hz > 0 ? Fmt(w.upper_hz, 5) : std::string("inf"))
        << "] Hz" << (w.start_inside ? "" : " (start outside)") << "\n";
}

Json RunJson(const std::string& driver, const DriverResult& r, const ReplayProblem& replay, double seconds) {
  Json rj;
  rj["driver"] = driver;
  rj["status"] = std::string(StatusName(r.status.code));
  rj["message"] = r.status.message;
  rj["f"] = FiniteOrNull(r.f);
  rj["x"] = VectorJson(r.x);
  rj["feasible"] = r.feasible;
  rj["best_feasible_f"] = r.has_best_feasible ? FiniteOrNull(r.best_feasible_f) : Json(nullptr);
  rj["best_feasible_x"] = r.has_best_feasible ? VectorJson(r.best_feasible_x) : Json::array();
  rj["max_violation"] = FiniteOrNull(r.max_violation);
  rj["worst_constraint"] = r.worst_constraint;
  rj["evaluations"] = r.evaluations;
  rj["gradient_evaluations"] = r.gradient_evaluations;
  rj["failed_evaluations"] = r.failed_evaluations;
  rj["iterations"] = r.iterations;
  rj["driver_code"] = r.driver_code;
  rj["warnings"] = r.warnings;
  rj["replayed_evaluations"] = replay.replayed();
  rj["replay_diverged"] = replay.diverged();
  rj["seconds"] = seconds;
  return rj;
}

Json DriverAgreementJson(const DriverResult& a, const DriverResult& b, const ProblemDefinition& def) {
  double dx = 0;
  for (int k = 0; k < def.n(); ++k)
    if (!def.variables[k].fixed())
      dx = std::max(dx, std::abs(a.best_feasible_x[k] - b.best_feasible_x[k]) / (def.variables[k].upper - def.variables[k].lower));
  return {{"compared", "best feasible point of each run"},
          {"objective", {a.best_feasible_f, b.best_feasible_f}},
          {"objective_relative_difference", std::abs(a.best_feasible_f - b.best_feasible_f) / std::abs(a.best_feasible_f)},
          {"x_max_difference_over_range", dx}};
}

void AddFinalJson(Json& o, const PropellerProblem& problem, const ProblemDefinition& def, const FinalDesign& final_design,
                  const std::filesystem::path& jsonl, const std::string& driver) {
  const PropellerProblemSetup& setup = problem.setup();
  const DesignPoint& start = problem.start();
  const DesignPoint& fin = final_design.point;
  o["final_design"] = final_design.which;
  o["final"] = PointJson(problem, fin, final_design.x);
  const double ks_start = problem.Functional(start, DesignFunctional::kKsStress), ks_final = problem.Functional(fin, DesignFunctional::kKsStress);
  o["change"] = {{"objective_relative", problem.Functional(fin, setup.objective) / problem.objective_reference() - 1},
                 {"KT_relative", fin.kt / start.kt - 1},
                 {"ks_stress_relative", ks_final / ks_start - 1},
                 {"max_stress_relative", fin.max_stress / start.max_stress - 1},
                 {"mass_relative", fin.mass / start.mass - 1}};
  // Which variables did it: change over the range, and the first-order share of the objective change
  // from the start's gradient.
  o["variable_changes"] = VariableChangesJson(def, problem.StartX(), final_design.x, FirstGradient(jsonl, driver));
  if (setup.frequencies) {
    bool clear_start = false, clear_final = false;
    o["separation_start"] = SeparationJson(setup.windows, start.frequencies_hz, setup.windows.margin, &clear_start);
    o["separation_final"] = SeparationJson(setup.windows, fin.frequencies_hz, setup.windows.margin, &clear_final);
    o["all_modes_clear_start"] = clear_start;
    o["all_modes_clear_final"] = clear_final;
  }
  // Time per stage over the base evaluations of the history.
  o["stage_share_of_design_evaluation"] = StageShareJson(jsonl);
  o["start_evaluation_seconds"] = {{"geometry_and_meshes", start.timings.geometry}, {"steady_bem", start.timings.bem},
                                   {"added_mass", start.timings.added_mass}, {"structure_static_stress", start.timings.structure},
                                   {"wet_modes", start.timings.modes}, {"unsteady_bem", start.timings.unsteady},
                                   {"total", start.timings.Total()}};
}

void ReportStages(std::ostream& out, const Json& o) {
  const Json& sh = o["stage_share_of_design_evaluation"];
  out << "  stages      : " << sh["base_evaluations"].get<int>() << " design evaluations of " << Fmt(sh["mean_seconds"].get<double>(), 3)
      << " s on average: geometry and meshes " << Fmt(100 * sh["geometry_and_meshes"].get<double>(), 2) << " %, steady BEM "
      << Fmt(100 * sh["steady_bem"].get<double>(), 3) << " %, added mass " << Fmt(100 * sh["added_mass"].get<double>(), 3)
      << " %, structure " << Fmt(100 * sh["structure_static_stress"].get<double>(), 3) << " %, wet modes "
      << Fmt(100 * sh["wet_modes"].get<double>(), 3) << " %, unsteady BEM " << Fmt(100 * sh["unsteady_bem"].get<double>(), 3) << " %\n";
}

void ReportResult(const AnalysisContext& ctx, const PropellerProblem& problem, const FinalDesign& final_design, const Json& o,
                  bool plotted, const Status& status) {
  const RunConfig& c = ctx.config;
  const PropellerProblemSetup& setup = problem.setup();
  const DesignPoint& start = problem.start();
  const DesignPoint& fin = final_design.point;
  const double ks_start = problem.Functional(start, DesignFunctional::kKsStress), ks_final = problem.Functional(fin, DesignFunctional::kKsStress);
  ctx.out << "  result      : " << final_design.which << ": objective " << ToName(c.optimize.problem.objective) << " x "
          << Fmt(problem.Functional(fin, setup.objective) / problem.objective_reference(), 6)
          << ", K_T " << Signed(100 * (fin.kt / start.kt - 1), 3) << " %, KS stress " << Signed(100 * (ks_final / ks_start - 1), 3)
          << " %, mass " << Signed(100 * (fin.mass / start.mass - 1), 3) << " %\n";
  if (setup.frequencies) {
    std::vector<int> match;
    const Eigen::VectorXd ft = problem.TrackedFrequencies(fin, &match, nullptr);
    for (std::size_t i = 0; i < problem.windows().size(); ++i) {
      const FrequencyWindow& w = problem.windows()[i];
      const Separation sep0 = WorstSeparation(setup.windows, w.start_hz), sep1 = WorstSeparation(setup.windows, ft[static_cast<Eigen::Index>(i)]);
      ctx.out << "                mode " << w.mode << ": " << Fmt(w.start_hz, 5) << " -> " << Fmt(ft[static_cast<Eigen::Index>(i)], 5)
              << " Hz; separation from order " << sep0.order << ": " << Fmt(100 * sep0.relative, 4) << " % -> from order " << sep1.order
              << ": " << Fmt(100 * sep1.relative, 5) << " % (margin " << Fmt(100 * setup.windows.margin, 3) << " %)\n";
    }
    if (o.contains("driver_agreement"))
      ctx.out << "                drivers agree on the objective to " << Fmt(100 * o["driver_agreement"]["objective_relative_difference"].get<double>(), 3)
              << " %\n";
  }
  if (plotted)
    for (const char* png : {"convergence.png", "campbell_before_after.png", "distributions.png", "stress_before_after.png"})
      ctx.out << "  plot        : " << (ctx.out_dir / png).string() << "\n";
  ctx.out << "  best design : " << (ctx.out_dir / "best_design.yaml").string() << "\n";
  if (status.code == StatusCode::kInterrupted)
    ctx.out << "  interrupted : (a second Ctrl-C stops at once) resume with  hydroflex run " << c.source.string() << " --out " << ctx.out_dir.string() << " --resume\n";
}

}  // namespace hf

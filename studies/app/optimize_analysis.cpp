#include "studies/app/optimize_analysis.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hf/config.hpp"
#include "optimizer/core/optimize.hpp"
#include "optimizer/propeller/propeller_problem.hpp"
#include "optimizer/core/replay_problem.hpp"
#include "parametrization/core/append_file.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "studies/app/solver_options.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/app/plots.hpp"
#include "studies/app/structural_model.hpp"
#include "studies/config/load.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

// --- Ctrl-C ---------------------------------------------------------------------------------------

std::atomic<bool> g_interrupt{false};
/// First Ctrl-C: stop after the evaluation under way and write what the run has (the flag). A second
/// one: the default action (terminate now). signal() and raise() are async-signal-safe.
extern "C" void OnInterrupt(int) {
  if (g_interrupt.exchange(true)) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}

/// Installs the SIGINT handler for the lifetime of the object (restores the previous one).
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupt.store(false);
    previous_ = std::signal(SIGINT, OnInterrupt);
  }
  ~InterruptGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
};

// --- setup from the case ----------------------------------------------------------------------------

int ComponentIndex(const std::string& c) {
  const char* const names[6] = {"K_Fx", "K_Fy", "K_Fz", "K_Mx", "K_My", "K_Mz"};
  for (int i = 0; i < 6; ++i)
    if (c == names[i]) return i;
  return 0;
}

PropellerProblemSetup MakeProblemSetup(const RunConfig& c) {
  const OptimizeConfig& o = c.optimize;
  PropellerProblemSetup s;
  PropellerDesignSetup& d = s.design;
  d.baseline = *c.propeller;
  d.mesh = c.mesh;
  for (std::size_t i = 0; i < o.variables.size(); ++i) {
    // The loader has checked the names, modes and bounds against the blade.
    const OptimizeVariableConfig& v = o.variables[i];
    if (v.quantity == "youngs_modulus") {
      d.variables.push_back(YoungsModulusVariable(v.name, v.lower, v.upper));
    } else {
      const BladeVariable::Mode mode = v.mode == "scale"    ? BladeVariable::Mode::kScale
                                       : v.mode == "linear" ? BladeVariable::Mode::kLinear
                                                            : BladeVariable::Mode::kOffset;
      d.variables.push_back(BladeDesignVariable(
          v.name, ParseBladeQuantity(v.quantity, "optimize.variables[" + std::to_string(i) + "].quantity"), v.index, mode, v.lower, v.upper));
    }
  }
  d.youngs_modulus = c.material.youngs_modulus;
  d.poisson_ratio = c.material.poisson_ratio;
  d.density = c.material.density;
  d.rpm = c.flow.rpm;
  d.advance_ratio = c.flow.advance_ratio;
  d.bem = SteadyBemOptions(c);
  d.spin_softening = c.fem.spin_softening;
  d.stress_stiffening = c.fem.stress_stiffening;
  d.modes = c.fem.modes;
  d.stress = o.stress == "max_principal" ? StressMeasure::kMaxPrincipal : StressMeasure::kVonMises;
  d.ks_rho = o.ks_rho;
  d.force.enabled = o.force_enabled;
  d.force.bearing = o.force_bearing;
  d.force.component = ComponentIndex(o.force_component);
  d.force.order = o.force_order;
  d.force.unsteady = UnsteadyBemOptions(c);
  d.force.wake = c.flow.wake;
  s.objective = ParseDesignFunctional(o.objective, "optimize.objective");
  using TM = ThrustConstraint::Mode;
  s.kt.mode = o.kt_mode == "band" ? TM::kBand : o.kt_mode == "minimum" ? TM::kMinimum : o.kt_mode == "equal" ? TM::kEqual : TM::kOff;
  s.kt.tolerance = o.kt_tolerance;
  s.kt.target = o.kt_target;
  s.ks_max_ratio = o.ks_max_ratio;
  s.mass_max_ratio = o.mass_max_ratio;
  s.force_max_ratio = o.force_max_ratio;
  s.frequencies = o.frequencies;
  s.windows.shaft_orders = o.shaft_orders;
  s.windows.blade_orders = o.blade_orders;
  s.windows.margin = o.margin;
  s.windows.rpm = c.flow.rpm;
  s.windows.rpm_min = o.rpm_min > 0 ? o.rpm_min : c.flow.rpm;
  s.windows.rpm_max = o.rpm_max > 0 ? o.rpm_max : c.flow.rpm;
  s.windows.tracked_modes = o.modes;
  s.windows.blades = c.propeller->blades;
  s.gradient.central = o.gradient_scheme == "central";
  s.gradient.step = o.gradient_step;
  s.gradient.analytic_frequencies = o.analytic_frequencies;
  s.gradient.threads = o.threads;
  s.constraint_guard = o.constraint_tolerance;
  return s;
}

// --- history ------------------------------------------------------------------------------------------

/// A vector as a JSON array; a value that was not computed (NaN: a failed evaluation, an untracked
/// mode) is null, so summary.json and evaluations.jsonl never hold a non-finite number.
Json VectorJson(const Eigen::VectorXd& v) {
  Json j = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(FiniteOrNull(v[i]));
  return j;
}
Eigen::VectorXd JsonVector(const Json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].is_number() ? j[i].get<double>() : NAN;
  return v;
}
Json MatrixJson(const Eigen::MatrixXd& m) {
  Json j = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) j.push_back(VectorJson(m.row(i).transpose()));
  return j;
}
Eigen::MatrixXd JsonMatrix(const Json& j, Eigen::Index cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), cols);
  for (std::size_t i = 0; i < j.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = JsonVector(j[i]).transpose();
  return m;
}

/// Text of a number for the CSV (empty cell for NaN, which the plot script skips).
std::string Cell(double v) { return std::isfinite(v) ? FormatNumber(v) : ""; }

struct HistoryFiles {
  std::filesystem::path csv, jsonl;
  std::vector<std::string> variables, inequalities, equalities;
  int tracked = 0;
  std::vector<int> tracked_modes;
  double tolerance = 1e-5;

  void WriteHeaderIfNew(const std::string& case_name) const {
    if (std::filesystem::exists(csv)) return;
    std::ostringstream os;
    os << "# hydroflex " << HF_VERSION << ": optimisation history of case " << case_name
       << " (one row per design evaluation, appended as it happens; f = objective / its start value; max_violation = max(0, g_i, |h_j|);"
          " grad_norm = |grad f| of the scaled problem's original variables)\n"
       << "# constraint_tolerance: " << FormatNumber(tolerance) << "\n"
       << "run,index,gradients,status,seconds";
    for (const std::string& v : variables) os << ',' << v;
    os << ",f,max_violation,grad_norm,KT,mass_kg,ks,max_stress_pa";
    for (int m : tracked_modes) os << ",f" << m << "_hz";
    os << "\n";
    AppendDurably(csv, os.str());
  }

  void Append(const RecordedEvaluation& r, const PropellerEvaluationRecord& p, const ProblemDefinition& def) const {
    Json j;
    j["run"] = r.run;
    j["index"] = r.index;
    j["gradients"] = r.with_gradients;
    j["status"] = std::string(StatusName(r.status.code));
    j["message"] = r.status.message;
    j["seconds"] = r.seconds;
    j["x"] = VectorJson(r.x);
    const bool ok = r.status.ok();
    j["f"] = ok ? FiniteOrNull(r.values.f) : Json(nullptr);
    j["g"] = VectorJson(r.values.g);
    j["h"] = VectorJson(r.values.h);
    if (r.with_gradients && ok) {
      j["grad_f"] = VectorJson(r.values.grad_f);
      j["jac_g"] = MatrixJson(r.values.jac_g);
      j["jac_h"] = MatrixJson(r.values.jac_h);
    }
    Eigen::VectorXd ft(p.tracked.size());
    for (std::size_t i = 0; i < p.tracked.size(); ++i)
      ft[static_cast<Eigen::Index>(i)] = p.tracked[i] >= 0 && p.tracked[i] < p.point.frequencies_hz.size() ? p.point.frequencies_hz[p.tracked[i]] : NAN;
    j["point"] = {{"KT", p.point.kt}, {"KQ", p.point.kq}, {"mass_kg", p.point.mass}, {"ks", p.point.ks},
                  {"max_stress_pa", p.point.max_stress}, {"force_harmonic", p.point.force_harmonic},
                  {"tracked_hz", VectorJson(ft)}, {"mac", p.mac},
                  {"timings", {{"geometry", p.point.timings.geometry}, {"bem", p.point.timings.bem},
                               {"added_mass", p.point.timings.added_mass}, {"structure", p.point.timings.structure},
                               {"modes", p.point.timings.modes}, {"unsteady", p.point.timings.unsteady}}}};
    AppendDurably(jsonl, j.dump() + "\n");  // one write and an fsync per record: a crash tears at most this line
    const Violation v = ok ? ConstraintViolation(r.values, def) : Violation{NAN, ""};
    std::ostringstream os;
    os << r.run << ',' << r.index << ',' << (r.with_gradients ? 1 : 0) << ',' << StatusName(r.status.code) << ',' << Cell(r.seconds);
    for (Eigen::Index i = 0; i < r.x.size(); ++i) os << ',' << Cell(r.x[i]);
    os << ',' << Cell(ok ? r.values.f : NAN) << ',' << Cell(v.max) << ','
       << Cell(ok && r.with_gradients ? r.values.grad_f.norm() : NAN) << ',' << Cell(ok ? p.point.kt : NAN) << ','
       << Cell(ok ? p.point.mass : NAN) << ',' << Cell(ok ? p.point.ks : NAN) << ',' << Cell(ok ? p.point.max_stress : NAN);
    for (Eigen::Index i = 0; i < ft.size(); ++i) os << ',' << Cell(ok ? ft[i] : NAN);
    os << "\n";
    AppendDurably(csv, os.str());
  }

  /// Before a resumed run appends: drops an incomplete last line of evaluations.jsonl (not a
  /// parseable JSON object, or no newline) and of history.csv (not a comment and not as many cells
  /// as its header, or no newline), and says so on `out`.
  void DropTornLines(std::ostream& out) const {
    const auto report = [&](const std::filesystem::path& p, const std::string& torn) {
      if (torn.empty()) return;
      std::string shown = torn.substr(0, 60);
      for (char& ch : shown)
        if (ch == '\n' || ch == '\r') ch = ' ';
      out << "  resume      : dropped the incomplete last line of " << p.string() << " (" << torn.size() << " bytes: \""
          << shown << (torn.size() > 60 ? "..." : "") << "\"); it is computed again\n";
    };
    report(jsonl, DropTornLastLine(jsonl, [](const std::string& line) {
             try {
               return Json::parse(line).is_object();
             } catch (const std::exception&) {
               return false;
             }
           }));
    std::size_t header_cells = 0;
    {
      std::ifstream in(csv);
      for (std::string line; std::getline(in, line);)
        if (line.empty() || line[0] != '#') {
          header_cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
          break;
        }
    }
    report(csv, DropTornLastLine(csv, [&](const std::string& line) {
             if (!line.empty() && line[0] == '#') return true;
             return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1 == header_cells;
           }));
  }
};

/// The objective gradient of the first evaluation with gradients of `run` (the start), or empty.
Eigen::VectorXd FirstGradient(const std::filesystem::path& jsonl, const std::string& run) {
  std::ifstream in(jsonl);
  std::string line;
  while (std::getline(in, line)) {
    try {
      const Json j = Json::parse(line);
      if (j.value("run", "") == run && j.value("gradients", false) && j.contains("grad_f")) return JsonVector(j["grad_f"]);
    } catch (const std::exception&) {
      // a torn line: skip
    }
  }
  return {};
}

/// Records of a previous run (evaluations.jsonl), by driver run. A torn last line is skipped.
std::map<std::string, std::vector<RecordedEvaluation>> ReadRecords(const std::filesystem::path& path, const ProblemDefinition& def,
                                                                   int* count) {
  std::map<std::string, std::vector<RecordedEvaluation>> out;
  std::ifstream in(path);
  std::string line;
  *count = 0;
  while (std::getline(in, line)) {
    Json j;
    try {
      j = Json::parse(line);
    } catch (const std::exception&) {
      continue;  // an interrupted write
    }
    RecordedEvaluation r;
    r.run = j.value("run", "");
    r.index = j.value("index", 0);
    r.with_gradients = j.value("gradients", false);
    const std::string st = j.value("status", "failure");
    StatusCode code = StatusCode::kFailure;
    for (StatusCode k : {StatusCode::kOk, StatusCode::kNotConverged, StatusCode::kNotPositiveDefinite, StatusCode::kSingular,
                         StatusCode::kInvalidInput, StatusCode::kNumericalError, StatusCode::kFailure, StatusCode::kInterrupted})
      if (StatusName(k) == st) code = k;
    r.status = Status::Make(code, j.value("message", ""));
    r.seconds = j.value("seconds", 0.0);
    r.x = JsonVector(j["x"]);
    r.values.f = j["f"].is_number() ? j["f"].get<double>() : NAN;
    r.values.g = JsonVector(j["g"]);
    r.values.h = JsonVector(j["h"]);
    r.values.has_gradients = r.with_gradients;
    if (r.with_gradients && j.contains("grad_f")) {
      r.values.grad_f = JsonVector(j["grad_f"]);
      r.values.jac_g = JsonMatrix(j["jac_g"], def.n());
      r.values.jac_h = JsonMatrix(j["jac_h"], def.n());
    } else if (r.with_gradients) {
      r.values.grad_f = Eigen::VectorXd::Zero(def.n());
      r.values.jac_g = Eigen::MatrixXd::Zero(def.m(), def.n());
      r.values.jac_h = Eigen::MatrixXd::Zero(def.p(), def.n());
    }
    auto& v = out[r.run];
    if (r.index != static_cast<int>(v.size())) continue;  // out of sequence: not replayable
    v.push_back(std::move(r));
    ++*count;
  }
  return out;
}

// --- results -------------------------------------------------------------------------------------------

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

std::string DistributionsCsv(const RunConfig& c, const PropellerParams& a, const PropellerParams& b) {
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": radial distributions of case " << c.name << ", start and optimised (thickness "
     << (a.thickness_over_diameter ? "t0/D" : "t0/c") << ")\n"
     << "r_over_R,chord_over_D_start,chord_over_D_final,pitch_over_D_start,pitch_over_D_final,skew_deg_start,skew_deg_final,"
        "rake_over_D_start,rake_over_D_final,camber_over_c_start,camber_over_c_final,thickness_start,thickness_final\n";
  const std::vector<double>& r = a.pitch.abscissae();
  const BladeQuantity qs[6] = {BladeQuantity::kChord, BladeQuantity::kPitch, BladeQuantity::kSkew,
                               BladeQuantity::kRake, BladeQuantity::kCamber, BladeQuantity::kThickness};
  for (std::size_t k = 0; k < r.size(); ++k) {
    os << FormatNumber(r[k]);
    for (BladeQuantity q : qs) os << ',' << FormatNumber(Distribution(a, q).values()[k]) << ',' << FormatNumber(Distribution(b, q).values()[k]);
    os << "\n";
  }
  return os.str();
}

std::string StressCsv(const RunConfig& c, const DesignPoint& p, const std::string& which) {
  const PropellerSurface surface(p.params);
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": nodal stress of the " << which << " design of case " << c.name
     << " under the steady centrifugal + hydrodynamic load (extrapolated from the Barlow points, averaged at shared nodes);"
        " side 0 face, 1 back, 2 leading edge, 3 trailing edge (outer nodes only)\n"
     << "# stress: " << c.optimize.stress << "\n"
     << "node,r_over_R,x_over_c,side,x_m,y_m,z_m,stress_pa\n";
  for (std::size_t a = 0; a < p.solid.nodes.size(); ++a) {
    const Eigen::Vector3d& q = p.solid.node_param[a];
    int side = -1;
    if (q[0] == 0.0) side = 2;
    else if (q[0] == 1.0) side = 3;
    else if (q[2] == 0.0) side = 0;
    else if (q[2] == 1.0) side = 1;
    if (side < 0) continue;
    const Vec3& x = p.solid.nodes[a];
    os << a << ',' << FormatNumber(surface.RadiusRatio(q[1])) << ',' << FormatNumber(q[0]) << ',' << side << ',' << FormatNumber(x[0])
       << ',' << FormatNumber(x[1]) << ',' << FormatNumber(x[2]) << ',' << FormatNumber(p.nodal_stress[a]) << "\n";
  }
  return os.str();
}

void WriteDesignVtu(const std::filesystem::path& path, const DesignPoint& p, const std::string& stress) {
  VtuFields fields;
  fields["displacement"] = {3, std::vector<double>(p.u_full.data(), p.u_full.data() + p.u_full.size())};
  fields[stress] = {1, p.nodal_stress};
  WriteSolidMeshVtu(path, p.solid, fields);
}

/// The optimised blade as a runnable case (analysis: hydroelastic).
std::string BestDesignYaml(const RunConfig& c, const DesignPoint& p, const Json& note) {
  YAML::Node y = YAML::Clone(c.resolved);
  // "<name>_optimised" must itself be a valid case name (at most 100 bytes): the base is cut at 90.
  y["case"]["name"] = c.name.substr(0, 90) + "_optimised";
  y["case"]["analysis"] = "hydroelastic";
  YAML::Node d = y["geometry"]["propeller"]["distributions"];
  auto list = [](const std::vector<double>& v) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (double x : v) n.push_back(FormatNumber(x));
    n.SetStyle(YAML::EmitterStyle::Flow);
    return n;
  };
  d["chord_over_D"] = list(p.params.chord.values());
  d["pitch_over_D"] = list(p.params.pitch.values());
  d["skew_deg"] = list(p.params.skew_deg.values());
  d["rake_over_D"] = list(p.params.rake.values());
  d["camber_over_c"] = list(p.params.camber.values());
  d["thickness"] = list(p.params.thickness.values());
  y["material"]["youngs_modulus"] = FormatNumber(p.youngs_modulus);
  YAML::Emitter em;
  em << y;
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": optimised design of case " << c.source.string() << " (" << note.dump() << ")\n"
     << "# Runnable: hydroflex run best_design.yaml (analysis hydroelastic); set case.analysis: optimize to optimise further.\n"
     << em.c_str() << "\n";
  return os.str();
}

std::string CampbellCsv(const RunConfig& c, const FrequencyWindowSetup& w, const std::vector<double>& rpm,
                        const std::vector<DesignPoint>& start, const std::vector<DesignPoint>& final_points, int modes) {
  std::ostringstream os;
  os << "# hydroflex " << HF_VERSION << ": wet (lumped added mass), rotating frequencies of the start and optimised designs of case "
     << c.name << " (prestress at each rpm, Coriolis neglected)\n# orders: ";
  const std::vector<int> orders = w.Orders();
  for (std::size_t i = 0; i < orders.size(); ++i) os << (i ? "," : "") << orders[i];
  os << "\n# margin: " << FormatNumber(w.margin) << "\n# rpm_design: " << FormatNumber(w.rpm) << "\n# rpm_min: " << FormatNumber(w.rpm_min)
     << "\n# rpm_max: " << FormatNumber(w.rpm_max) << "\n# blades: " << w.blades << "\nrpm";
  for (const char* which : {"start", "final"})
    for (int m = 1; m <= modes; ++m) os << ',' << which << "_f" << m << "_hz";
  os << "\n";
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    os << FormatNumber(rpm[i]);
    for (const auto* set : {&start, &final_points})
      for (int m = 0; m < modes; ++m)
        os << ',' << ((*set)[i].status.ok() && m < (*set)[i].frequencies_hz.size() ? FormatNumber((*set)[i].frequencies_hz[m]) : std::string());
    os << "\n";
  }
  return os.str();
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

}  // namespace

Status OptimizeAnalysis(AnalysisContext& ctx) {
  const RunConfig& c = ctx.config;
  const auto t_start = std::chrono::steady_clock::now();
  const bool tty = isatty(fileno(stdout)) != 0;
  std::unique_ptr<PropellerProblem> problem;
  try {
    problem = std::make_unique<PropellerProblem>(MakeProblemSetup(c));
  } catch (const InputError& e) {
    return Status::Make(StatusCode::kInvalidInput, LocateInputError(c, e).what());
  } catch (const Error& e) {
    return Status::Make(StatusCode::kFailure, e.what());
  }
  const PropellerProblemSetup& setup = problem->setup();
  const DesignPoint& start = problem->start();
  const ProblemDefinition def = ValidateProblem(*problem);
  Json& s = ctx.summary;
  Json o;
  o["objective"] = c.optimize.objective;
  o["objective_start_value"] = problem->objective_reference();
  o["model"] = "rigid-blade steady BEM loads (no deformed-blade iteration), mesher's wake panels (no re-panelling), lumped added mass "
               "(key blade, all blades in phase, frozen wake), prestress of centrifugal + mean hydrodynamic load, Coriolis neglected";
  o["stress_reference_pa"] = setup.design.stress_reference;
  o["constraint_guard"] = setup.constraint_guard;
  o["variables"] = Json::array();
  for (const PropellerVariable& v : setup.design.variables)
    o["variables"].push_back({{"name", v.name}, {"quantity", v.youngs_modulus ? "youngs_modulus" : ToString(v.blade.quantity)},
                              {"index", v.youngs_modulus ? -1 : v.blade.index},
                              {"mode", v.youngs_modulus || v.blade.mode == BladeVariable::Mode::kScale ? "scale"
                                       : v.blade.mode == BladeVariable::Mode::kLinear                 ? "linear"
                                                                                                      : "offset"},
                              {"lower", v.lower}, {"upper", v.upper}, {"start", v.initial()}});
  o["inequalities"] = def.inequality_names;
  o["equalities"] = def.equality_names;
  Json windows = Json::array();
  for (const FrequencyWindow& w : problem->windows())
    windows.push_back({{"mode", w.mode}, {"start_hz", w.start_hz}, {"order_below", w.order_below}, {"order_above", w.order_above},
                       {"lower_hz", w.lower_hz}, {"upper_hz", w.upper_hz}, {"start_inside", w.start_inside}});
  if (setup.frequencies) {
    o["frequency_windows"] = windows;
    o["excitation_orders"] = setup.windows.Orders();
    o["margin"] = setup.windows.margin;
    o["rpm_range"] = {setup.windows.rpm_min, setup.windows.rpm_max};
  }
  o["start"] = PointJson(*problem, start, problem->StartX());
  ctx.out << "  optimize    : " << def.n() << " variables, " << def.m() << " inequality and " << def.p() << " equality constraints; objective "
          << c.optimize.objective << "\n                start: K_T " << Fmt(start.kt, 6) << ", mass " << Fmt(start.mass, 5) << " kg, max stress "
          << Fmt(start.max_stress, 4) << " Pa, wet f " << Fmt(start.frequencies_hz.size() ? start.frequencies_hz[0] : 0.0, 5) << " Hz ("
          << Fmt(start.frequencies_hz.size() ? start.frequencies_hz[0] / (c.flow.rpm / 60) : 0.0, 4) << " shaft orders); one evaluation "
          << Fmt(start.timings.Total(), 3) << " s\n";
  for (const FrequencyWindow& w : problem->windows())
    ctx.out << "                mode " << w.mode << ": " << Fmt(w.start_hz, 5) << " Hz "
            << (w.order_below && w.order_above ? "between orders " + std::to_string(w.order_below) + " and " + std::to_string(w.order_above)
                : w.order_below                ? "above order " + std::to_string(w.order_below)
                                               : "below order " + std::to_string(w.order_above))
            << " -> window [" << Fmt(w.lower_hz, 5) << ", " << (w.upper_hz > 0 ? Fmt(w.upper_hz, 5) : std::string("inf"))
            << "] Hz" << (w.start_inside ? "" : " (start outside)") << "\n";

  // History files and resume.
  HistoryFiles hist;
  hist.csv = ctx.out_dir / "history.csv";
  hist.jsonl = ctx.out_dir / "evaluations.jsonl";
  for (const DesignVariable& v : def.variables) hist.variables.push_back(v.name);
  for (const FrequencyWindow& w : problem->windows()) hist.tracked_modes.push_back(w.mode);
  hist.tolerance = c.optimize.constraint_tolerance;
  std::map<std::string, std::vector<RecordedEvaluation>> recorded;
  int recorded_count = 0;
  if (ctx.resume) {
    if (!std::filesystem::exists(hist.jsonl))
      return Status::Make(StatusCode::kInvalidInput, "--resume: " + hist.jsonl.string() + " does not exist: nothing to resume");
    hist.DropTornLines(ctx.out);
    recorded = ReadRecords(hist.jsonl, def, &recorded_count);
    ctx.out << "  resume      : " << recorded_count << " recorded evaluations in " << hist.jsonl.string() << "\n";
  } else {
    std::filesystem::remove(hist.jsonl);
    std::filesystem::remove(hist.csv);
  }
  hist.WriteHeaderIfNew(c.name);

  PropellerEvaluationRecord last;
  problem->SetObserver([&](const PropellerEvaluationRecord& r) { last = r; });
  InterruptGuard guard;
  DriverOptions dopt;
  dopt.ftol_rel = c.optimize.ftol_rel;
  dopt.xtol_rel = c.optimize.xtol_rel;
  dopt.max_evaluations = c.optimize.max_evaluations;
  dopt.max_iterations = c.optimize.max_evaluations;
  dopt.ipopt_tol = c.optimize.ipopt_tol;
  dopt.constraint_tolerance = c.optimize.constraint_tolerance;
  dopt.interrupt = &g_interrupt;

  std::vector<std::string> drivers = {c.optimize.driver};
  if (!c.optimize.compare_driver.empty() && c.optimize.compare_driver != c.optimize.driver) drivers.push_back(c.optimize.compare_driver);
  std::vector<DriverResult> results;
  Json runs = Json::array();
  int replayed = 0, computed = 0;
  for (const std::string& name : drivers) {
    const auto t0 = std::chrono::steady_clock::now();
    int count = 0;
    ReplayProblem replay(*problem, name, recorded[name], [&](const RecordedEvaluation& r) {
      hist.Append(r, last, def);
      ++count;
      if (tty) {
        const Violation v = r.status.ok() ? ConstraintViolation(r.values, def) : Violation{NAN, ""};
        std::printf("  %-15s %3d%s f %.6f  violation %.2e  K_T %.5f  %s%.2f s\n", name.c_str(), r.index, r.with_gradients ? "g" : " ",
                    r.values.f, v.max, last.point.kt,
                    last.tracked.empty() || !r.status.ok() ? "" : ("f" + std::to_string(problem->windows()[0].mode) + " " +
                                                                    Fmt(last.point.frequencies_hz[last.tracked[0]], 5) + " Hz  ").c_str(),
                    r.seconds);
        std::fflush(stdout);
      }
    });
    DriverResult r;
    try {
      r = Optimize(replay, name, dopt);
    } catch (const InputError& e) {
      return Status::Make(StatusCode::kInvalidInput, LocateInputError(c, e).what());
    }
    replayed += replay.replayed();
    computed += replay.computed();
    ctx.out << "  " << r.BriefReport() << " (" << Fmt(Seconds(t0), 4) << " s"
            << (replay.replayed() ? ", " + std::to_string(replay.replayed()) + " replayed" : "") << ")\n";
    if (r.has_best_feasible && r.best_feasible_f < r.f)
      ctx.out << "                best feasible point of the run (hydroflex's tolerance " << Fmt(dopt.constraint_tolerance, 3)
              << "): f = " << Fmt(r.best_feasible_f, 10) << "\n";
    Json rj;
    rj["driver"] = name;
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
    rj["seconds"] = Seconds(t0);
    runs.push_back(rj);
    results.push_back(r);
    if (r.status.code == StatusCode::kInterrupted) break;
  }
  o["runs"] = runs;
  if (results.size() == 2 && results[0].has_best_feasible && results[1].has_best_feasible) {
    const DriverResult &a = results[0], &b = results[1];
    double dx = 0;
    for (int k = 0; k < def.n(); ++k)
      if (!def.variables[k].fixed())
        dx = std::max(dx, std::abs(a.best_feasible_x[k] - b.best_feasible_x[k]) / (def.variables[k].upper - def.variables[k].lower));
    o["driver_agreement"] = {{"compared", "best feasible point of each run"},
                             {"objective", {a.best_feasible_f, b.best_feasible_f}},
                             {"objective_relative_difference", std::abs(a.best_feasible_f - b.best_feasible_f) / std::abs(a.best_feasible_f)},
                             {"x_max_difference_over_range", dx}};
  }

  // The final design: the best feasible point of the first run (hydroflex's feasibility tolerance).
  // NLopt returns the best point feasible to its own, tighter tolerance, which can be an early
  // iterate when SLSQP converges with a violation of 1e-7.
  const DriverResult& main = results.front();
  Eigen::VectorXd x_final = main.x;
  std::string which = "final point of " + main.driver;
  if (main.has_best_feasible && (!main.feasible || main.best_feasible_f < main.f)) {
    x_final = main.best_feasible_x;
    which = "best feasible point of " + main.driver + (main.feasible ? " (below the driver's final f)" : " (its final point is infeasible)");
  }
  DesignRequest req;
  req.modes = true;
  req.keep_meshes = true;
  const DesignPoint fin = EvaluateDesign(setup.design, x_final, req);
  if (!fin.status.ok()) return Status::Make(fin.status.code, "optimised design: " + fin.status.message);
  o["final_design"] = which;
  o["final"] = PointJson(*problem, fin, x_final);
  const double ks_start = problem->Functional(start, DesignFunctional::kKsStress), ks_final = problem->Functional(fin, DesignFunctional::kKsStress);
  o["change"] = {{"objective_relative", problem->Functional(fin, setup.objective) / problem->objective_reference() - 1},
                 {"KT_relative", fin.kt / start.kt - 1},
                 {"ks_stress_relative", ks_final / ks_start - 1},
                 {"max_stress_relative", fin.max_stress / start.max_stress - 1},
                 {"mass_relative", fin.mass / start.mass - 1}};
  // Which variables did it: change over the range, and the first-order share of the objective change
  // from the start's gradient.
  {
    Json vj = Json::array();
    const Eigen::VectorXd g0 = FirstGradient(hist.jsonl, main.driver);
    const Eigen::VectorXd x0 = problem->StartX();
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
    o["variable_changes"] = vj;
  }
  if (setup.frequencies) {
    bool clear_start = false, clear_final = false;
    o["separation_start"] = SeparationJson(setup.windows, start.frequencies_hz, setup.windows.margin, &clear_start);
    o["separation_final"] = SeparationJson(setup.windows, fin.frequencies_hz, setup.windows.margin, &clear_final);
    o["all_modes_clear_start"] = clear_start;
    o["all_modes_clear_final"] = clear_final;
  }
  // Time per stage over the base evaluations of the history.
  {
    DesignTimings sum;
    int n = 0;
    std::ifstream in(hist.jsonl);
    std::string line;
    while (std::getline(in, line)) {
      try {
        const Json j = Json::parse(line);
        if (!j.contains("point")) continue;
        const Json& t = j["point"]["timings"];
        sum.geometry += t.value("geometry", 0.0);
        sum.bem += t.value("bem", 0.0);
        sum.added_mass += t.value("added_mass", 0.0);
        sum.structure += t.value("structure", 0.0);
        sum.modes += t.value("modes", 0.0);
        sum.unsteady += t.value("unsteady", 0.0);
        ++n;
      } catch (const std::exception&) {
      }
    }
    const double tot = sum.Total() > 0 ? sum.Total() : 1.0;
    o["stage_share_of_design_evaluation"] = {{"geometry_and_meshes", sum.geometry / tot}, {"steady_bem", sum.bem / tot},
                                             {"added_mass", sum.added_mass / tot}, {"structure_static_stress", sum.structure / tot},
                                             {"wet_modes", sum.modes / tot}, {"unsteady_bem", sum.unsteady / tot},
                                             {"base_evaluations", n}, {"mean_seconds", n ? sum.Total() / n : 0.0}};
    o["start_evaluation_seconds"] = {{"geometry_and_meshes", start.timings.geometry}, {"steady_bem", start.timings.bem},
                                     {"added_mass", start.timings.added_mass}, {"structure_static_stress", start.timings.structure},
                                     {"wet_modes", start.timings.modes}, {"unsteady_bem", start.timings.unsteady},
                                     {"total", start.timings.Total()}};
  }
  {
    const Json& sh = o["stage_share_of_design_evaluation"];
    ctx.out << "  stages      : " << sh["base_evaluations"].get<int>() << " design evaluations of " << Fmt(sh["mean_seconds"].get<double>(), 3)
            << " s on average: geometry and meshes " << Fmt(100 * sh["geometry_and_meshes"].get<double>(), 2) << " %, steady BEM "
            << Fmt(100 * sh["steady_bem"].get<double>(), 3) << " %, added mass " << Fmt(100 * sh["added_mass"].get<double>(), 3)
            << " %, structure " << Fmt(100 * sh["structure_static_stress"].get<double>(), 3) << " %, wet modes "
            << Fmt(100 * sh["wet_modes"].get<double>(), 3) << " %, unsteady BEM " << Fmt(100 * sh["unsteady_bem"].get<double>(), 3) << " %\n";
  }
  o["evaluations_computed"] = computed;
  o["evaluations_replayed"] = replayed;

  // Campbell diagram before and after (wet, rotating): 0.25 .. 1.2 x rpm_max and the design rpm.
  std::vector<double> rpm;
  for (int i = 0; i < 6; ++i) rpm.push_back(setup.windows.rpm_max * (0.25 + 0.19 * i));
  rpm.push_back(c.flow.rpm);
  std::sort(rpm.begin(), rpm.end());
  std::vector<PropellerDesignSetup> at_rpm(rpm.size(), setup.design);
  for (std::size_t i = 0; i < rpm.size(); ++i) at_rpm[i].rpm = rpm[i];
  std::vector<const PropellerDesignSetup*> ptrs;
  std::vector<Eigen::VectorXd> xs;
  for (PropellerDesignSetup& d : at_rpm) d.force.enabled = false;
  const Eigen::VectorXd x_start = problem->StartX();
  for (const Eigen::VectorXd* x : std::initializer_list<const Eigen::VectorXd*>{&x_start, &x_final})
    for (const PropellerDesignSetup& d : at_rpm) {
      ptrs.push_back(&d);
      xs.push_back(*x);
    }
  DesignRequest creq;
  creq.modes = true;
  const std::vector<DesignPoint> cp = EvaluateDesigns(ptrs, xs, creq, setup.gradient.threads);
  const std::vector<DesignPoint> cp_start(cp.begin(), cp.begin() + static_cast<long>(rpm.size()));
  const std::vector<DesignPoint> cp_final(cp.begin() + static_cast<long>(rpm.size()), cp.end());
  const int campbell_modes = static_cast<int>(std::min(start.frequencies_hz.size(), fin.frequencies_hz.size()));
  WriteCsvAtomically(ctx.out_dir / "campbell.csv", CampbellCsv(c, setup.windows, rpm, cp_start, cp_final, campbell_modes));

  WriteCsvAtomically(ctx.out_dir / "distributions.csv", DistributionsCsv(c, start.params, fin.params));
  WriteCsvAtomically(ctx.out_dir / "stress_start.csv", StressCsv(c, start, "start"));
  WriteCsvAtomically(ctx.out_dir / "stress_final.csv", StressCsv(c, fin, "optimised"));
  if (c.output.vtu) {
    WriteDesignVtu(ctx.out_dir / "solid_start.vtu", start, c.optimize.stress);
    WriteDesignVtu(ctx.out_dir / "solid_final.vtu", fin, c.optimize.stress);
  }
  const Json note = {{"objective", c.optimize.objective}, {"objective_ratio", problem->Functional(fin, setup.objective) / problem->objective_reference()},
                     {"x", VectorJson(x_final)}};
  WriteFileAtomically(ctx.out_dir / "best_design.yaml", BestDesignYaml(c, fin, note));
  const bool plotted = RunPlotScript("optimization.py", {ctx.out_dir.string(), "--title=" + c.name}, ctx.out_dir,
                                     "the optimisation plots", ctx.out);
  o["seconds"] = Seconds(t_start);
  s["optimize"] = o;

  ctx.out << "  result      : " << which << ": objective " << c.optimize.objective << " x " << Fmt(note["objective_ratio"].get<double>(), 6)
          << ", K_T " << Signed(100 * (fin.kt / start.kt - 1), 3) << " %, KS stress " << Signed(100 * (ks_final / ks_start - 1), 3)
          << " %, mass " << Signed(100 * (fin.mass / start.mass - 1), 3) << " %\n";
  if (setup.frequencies) {
    std::vector<int> match;
    const Eigen::VectorXd ft = problem->TrackedFrequencies(fin, &match, nullptr);
    for (std::size_t i = 0; i < problem->windows().size(); ++i) {
      const FrequencyWindow& w = problem->windows()[i];
      const Separation sep0 = WorstSeparation(setup.windows, w.start_hz), sep1 = WorstSeparation(setup.windows, ft[static_cast<Eigen::Index>(i)]);
      ctx.out << "                mode " << w.mode << ": " << Fmt(w.start_hz, 5) << " -> " << Fmt(ft[static_cast<Eigen::Index>(i)], 5)
              << " Hz; separation from order " << sep0.order << ": " << Fmt(100 * sep0.relative, 4) << " % -> from order " << sep1.order
              << ": " << Fmt(100 * sep1.relative, 5) << " % (margin " << Fmt(100 * setup.windows.margin, 3) << " %)\n";
    }
    if (results.size() == 2 && o.contains("driver_agreement"))
      ctx.out << "                drivers agree on the objective to " << Fmt(100 * o["driver_agreement"]["objective_relative_difference"].get<double>(), 3)
              << " %\n";
  }
  if (plotted)
    for (const char* png : {"convergence.png", "campbell_before_after.png", "distributions.png", "stress_before_after.png"})
      ctx.out << "  plot        : " << (ctx.out_dir / png).string() << "\n";
  ctx.out << "  best design : " << (ctx.out_dir / "best_design.yaml").string() << "\n";
  if (main.status.code == StatusCode::kInterrupted)
    ctx.out << "  interrupted : (a second Ctrl-C stops at once) resume with  hydroflex run " << c.source.string() << " --out " << ctx.out_dir.string() << " --resume\n";
  return main.status;
}

}  // namespace hf

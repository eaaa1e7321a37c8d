#include "studies/app/optimize_history.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/append_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "studies/app/finite_json.hpp"
#include "studies/config/schema.hpp"

namespace hf {

using Json = nlohmann::ordered_json;

namespace {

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

}  // namespace

Json VectorJson(const Eigen::VectorXd& v) {
  Json j = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(FiniteOrNull(v[i]));
  return j;
}

void HistoryFiles::WriteHeaderIfNew(const std::string& case_name) const {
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

void HistoryFiles::Append(const RecordedEvaluation& r, const PropellerEvaluationRecord& p, const ProblemDefinition& def) const {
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

void HistoryFiles::DropTornLines(std::ostream& out) const {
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

Json StageShareJson(const std::filesystem::path& jsonl) {
  DesignTimings sum;
  int n = 0;
  std::ifstream in(jsonl);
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
  return {{"geometry_and_meshes", sum.geometry / tot}, {"steady_bem", sum.bem / tot},
          {"added_mass", sum.added_mass / tot}, {"structure_static_stress", sum.structure / tot},
          {"wet_modes", sum.modes / tot}, {"unsteady_bem", sum.unsteady / tot},
          {"base_evaluations", n}, {"mean_seconds", n ? sum.Total() / n : 0.0}};
}

}  // namespace hf

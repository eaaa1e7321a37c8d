#include "studies/app/optimize_outputs.hpp"

#include <algorithm>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "studies/app/plots.hpp"
#include "studies/config/schema.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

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
     << "# stress: " << ToName(c.optimize.problem.design.stress) << "\n"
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

/// campbell.csv: the start and final designs, wet and rotating, at 0.25 .. 1.2 x rpm_max and the design rpm.
void WriteCampbell(const AnalysisContext& ctx, const PropellerProblem& problem, const DesignPoint& fin,
                   const Eigen::VectorXd& x_final) {
  const RunConfig& c = ctx.config;
  const PropellerProblemSetup& setup = problem.setup();
  const DesignPoint& start = problem.start();
  std::vector<double> rpm;
  for (int i = 0; i < 6; ++i) rpm.push_back(setup.windows.rpm_max * (0.25 + 0.19 * i));
  rpm.push_back(c.flow.rpm);
  std::sort(rpm.begin(), rpm.end());
  std::vector<PropellerDesignSetup> at_rpm(rpm.size(), setup.design);
  for (std::size_t i = 0; i < rpm.size(); ++i) at_rpm[i].rpm = rpm[i];
  std::vector<const PropellerDesignSetup*> ptrs;
  std::vector<Eigen::VectorXd> xs;
  for (PropellerDesignSetup& d : at_rpm) d.force.enabled = false;
  const Eigen::VectorXd x_start = problem.StartX();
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
}

}  // namespace

bool WriteOptimizationFiles(const AnalysisContext& ctx, const PropellerProblem& problem, const DesignPoint& fin,
                            const Eigen::VectorXd& x_final, const Json& note) {
  const RunConfig& c = ctx.config;
  const DesignPoint& start = problem.start();
  WriteCampbell(ctx, problem, fin, x_final);
  WriteCsvAtomically(ctx.out_dir / "distributions.csv", DistributionsCsv(c, start.params, fin.params));
  WriteCsvAtomically(ctx.out_dir / "stress_start.csv", StressCsv(c, start, "start"));
  WriteCsvAtomically(ctx.out_dir / "stress_final.csv", StressCsv(c, fin, "optimised"));
  if (c.output.vtu) {
    WriteDesignVtu(ctx.out_dir / "solid_start.vtu", start, ToName(c.optimize.problem.design.stress));
    WriteDesignVtu(ctx.out_dir / "solid_final.vtu", fin, ToName(c.optimize.problem.design.stress));
  }
  WriteFileAtomically(ctx.out_dir / "best_design.yaml", BestDesignYaml(c, fin, note));
  return RunPlotScript("optimization.py", {ctx.out_dir.string(), "--title=" + c.name}, ctx.out_dir,
                       "the optimisation plots", ctx.out);
}

}  // namespace hf

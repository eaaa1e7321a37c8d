#include "studies/app/fem_analyses.hpp"

#include "studies/app/plots.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/error.hpp"
#include "parametrization/meshing/vtu_writer.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/modal.hpp"
#include "solver/fem/rotation.hpp"
#include "solver/fem/static_solver.hpp"
#include "solver/fem/stress.hpp"

namespace hf {
namespace {

using Json = nlohmann::ordered_json;

IsotropicMaterial MakeMaterial(const RunConfig& c) {
  return IsotropicMaterial(c.material.youngs_modulus, c.material.poisson_ratio, c.material.density);
}

RotationOptions Rotation(const RunConfig& c, double rpm) {
  RotationOptions r;
  r.rpm = rpm;
  r.axis = Eigen::Vector3d::UnitX();  // the shaft (propellers); for a foil: rotation about x through the root
  r.spin_softening = c.fem.spin_softening;
  r.stress_stiffening = c.fem.stress_stiffening;
  return r;
}

/// Where a solid node lies, in the designer's terms: r/R (propeller) or y/span (foil), x/c, side.
Json Location(const RunConfig& c, const CaseMeshes& m, int node) {
  const Eigen::Vector3d& q = m.solid.node_param[node];
  Json j;
  j["node"] = node;
  if (c.geometry_kind == GeometryKind::kPropeller) {
    j["r_over_R"] = static_cast<const PropellerSurface&>(*m.surface).RadiusRatio(q[1]);
  } else {
    const auto& f = static_cast<const FoilSurface&>(*m.surface);
    j["y_over_span"] = f.SpanCoordinate(q[1]) / f.params().span;
  }
  j["x_over_c"] = q[0];
  j["side"] = q[2] == 0.0 ? "face" : q[2] == 1.0 ? "back" : (q[0] == 0.0 ? "leading_edge" : q[0] == 1.0 ? "trailing_edge" : "interior");
  const Vec3& x = m.solid.nodes[node];
  j["xyz_m"] = {x[0], x[1], x[2]};
  return j;
}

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

/// Unit vectors of the blade used to label modes: span (+y, the key blade's reference line) and the
/// area-weighted mean normal of the back panels (thickness direction).
void BladeAxes(const CaseMeshes& m, Eigen::Vector3d& span, Eigen::Vector3d& thickness) {
  span = Eigen::Vector3d::UnitY();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const Panel& p : m.panels.panels)
    if (p.kind == PanelKind::kBlade && p.blade == 0 && p.side == PanelSide::kBack) n += p.area * p.normal;
  thickness = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

std::string Fmt(double v, int digits = 5) {
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

/// The case's structural model: material, assembler and the matrices every analysis needs.
/// Built in place (the assembler references the material); a bad element (negative Jacobian,
/// named) is a status, not an exception.
struct StructuralModel {
  explicit StructuralModel(const AnalysisContext& ctx, bool with_mass)
      : material(MakeMaterial(ctx.config)) {
    try {
      as = std::make_unique<Assembler>(ctx.meshes.solid, material);
    } catch (const InputError& e) {
      status = Status::Make(StatusCode::kInvalidInput, e.what());
      return;
    }
    K = as->Stiffness();
    if (with_mass) M = as->Mass();
  }
  StructuralModel(const StructuralModel&) = delete;
  StructuralModel& operator=(const StructuralModel&) = delete;
  /// fem.modes, capped below the number of free DOFs.
  ModalOptions Modes(const RunConfig& c) const {
    ModalOptions mo;
    mo.num_modes = std::min<int>(c.fem.modes, static_cast<int>(K.rows()) - 1);
    return mo;
  }

  IsotropicMaterial material;
  std::unique_ptr<Assembler> as;
  SparseMatrix K, M;
  Status status;
};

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
  const Eigen::MatrixXd sn = NodalStresses(*as, u_full);
  const int n = static_cast<int>(ctx.meshes.solid.nodes.size());
  VtuField disp{3, {}}, vm{1, {}}, s1{1, {}}, s3{1, {}};
  int i_vm = 0, i_s1 = 0, i_u = 0;
  double max_vm = -1, max_s1 = -1e300, max_u = -1;
  for (int v = 0; v < n; ++v) {
    Vector6d s = sn.row(v).transpose();
    const double vmv = VonMises(s);
    const Eigen::Vector3d ps = PrincipalStresses(s);
    const double du = u_full.segment<3>(3 * v).norm();
    disp.values.insert(disp.values.end(), {u_full[3 * v], u_full[3 * v + 1], u_full[3 * v + 2]});
    vm.values.push_back(vmv);
    s1.values.push_back(ps[0]);
    s3.values.push_back(ps[2]);
    if (vmv > max_vm) { max_vm = vmv; i_vm = v; }
    if (ps[0] > max_s1) { max_s1 = ps[0]; i_s1 = v; }
    if (du > max_u) { max_u = du; i_u = v; }
  }
  if (!std::isfinite(max_vm)) return Status::Make(StatusCode::kNumericalError, "static: NaN in the stresses");
  Json& s = ctx.summary;
  s["rpm"] = c.flow.rpm;
  s["face_pressure_pa"] = c.loads.face_pressure;
  s["dofs"] = static_cast<int>(K.rows());
  s["max_von_mises_pa"] = Location(c, ctx.meshes, i_vm);
  s["max_von_mises_pa"]["value"] = max_vm;
  s["max_principal_pa"] = Location(c, ctx.meshes, i_s1);
  s["max_principal_pa"]["value"] = max_s1;
  s["max_displacement_m"] = Location(c, ctx.meshes, i_u);
  s["max_displacement_m"]["value"] = max_u;
  if (c.output.vtu)
    WriteSolidMeshVtu(ctx.out_dir / "solid.vtu", ctx.meshes.solid,
                      {{"displacement", disp}, {"von_mises", vm}, {"principal_max", s1}, {"principal_min", s3}});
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
  Eigen::Vector3d span, thick;
  BladeAxes(ctx.meshes, span, thick);
  Json modes = Json::array();
  VtuFields fields;
  std::ostringstream csv;
  csv << "# hydroflex " << HF_VERSION << ": dry natural modes of case " << c.name << " at " << c.flow.rpm
      << " rpm (Coriolis neglected); residual = ||K x - lambda M x|| / ||K x||\n";
  csv << "index,frequency_hz,type,residual,bending_share,torsion_share,edgewise_share,axial_share\n";
  ctx.out << "  modal       : " << r.frequencies_hz.size() << " modes at " << c.flow.rpm << " rpm, " << K.rows()
          << " dofs\n";
  for (int k = 0; k < r.frequencies_hz.size(); ++k) {
    const Eigen::VectorXd u_full = as->dofs().Expand(r.modes.col(k));
    ModeShapeShares sh;
    const ModeType type = ClassifyMode(ctx.meshes.solid, u_full, span, thick, &sh);
    const double tot = std::max(1e-300, sh.bending + sh.torsion + sh.edgewise + sh.axial);
    modes.push_back({{"index", k + 1}, {"frequency_hz", r.frequencies_hz[k]}, {"wet", false}, {"rpm", c.flow.rpm},
                     {"type", ToString(type)}, {"residual", r.residuals[k]}});
    csv << k + 1 << ',' << Fmt(r.frequencies_hz[k], 10) << ',' << ToString(type) << ',' << Fmt(r.residuals[k], 3) << ','
        << Fmt(sh.bending / tot, 3) << ',' << Fmt(sh.torsion / tot, 3) << ',' << Fmt(sh.edgewise / tot, 3) << ','
        << Fmt(sh.axial / tot, 3) << '\n';
    fields["mode_" + std::to_string(k + 1)] = VtuField{3, std::vector<double>(u_full.data(), u_full.data() + u_full.size())};
    ctx.out << "                mode " << std::setw(2) << k + 1 << ": " << std::setw(10) << Fmt(r.frequencies_hz[k], 6)
            << " Hz  " << std::setw(9) << ToString(type) << "  residual " << Fmt(r.residuals[k], 2) << "\n";
  }
  ctx.summary["dofs"] = static_cast<int>(K.rows());
  ctx.summary["rpm"] = c.flow.rpm;
  ctx.summary["modes"] = modes;
  WriteFileAtomically(ctx.out_dir / "modes.csv", csv.str());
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
  const int nm = static_cast<int>(r.frequencies_hz.cols());
  std::ostringstream csv;
  csv << "rpm";
  for (int j = 0; j < nm; ++j) csv << ",mode_" << j + 1 << "_hz";
  csv << "\n";
  Json modes = Json::array();
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    csv << Fmt(rpm[i], 10);
    for (int j = 0; j < nm; ++j) {
      csv << ',' << Fmt(r.frequencies_hz(i, j), 10);
      modes.push_back({{"index", j + 1}, {"frequency_hz", r.frequencies_hz(i, j)}, {"wet", false}, {"rpm", rpm[i]}});
    }
    csv << "\n";
  }
  WriteFileAtomically(ctx.out_dir / "campbell.csv", csv.str());
  const int z = ctx.meshes.surface->blades();
  ctx.summary["dofs"] = static_cast<int>(K.rows());
  ctx.summary["modes"] = modes;
  ctx.summary["campbell"] = {{"rpm_max", c.campbell.rpm_max}, {"points", c.campbell.points}, {"blades", z},
                             {"orders", c.campbell.orders}, {"margin", c.campbell.margin},
                             {"tracking", "MAC against the previous speed"}};
  RunPlotScript("campbell.py", "'" + (ctx.out_dir / "campbell.csv").string() + "' --blades " + std::to_string(z) + " --out '" +
                (ctx.out_dir / "campbell.png").string() + "' --orders " + std::to_string(c.campbell.orders) +
                " --margin " + Fmt(c.campbell.margin) + " --title 'Campbell diagram: " + c.name + " (dry)'",
                "campbell.png", ctx.out);
  ctx.out << "  campbell    : " << nm << " modes at " << rpm.size() << " speeds up to " << c.campbell.rpm_max
          << " rpm (campbell.csv, campbell.png)\n";
  for (int j = 0; j < nm; ++j)
    ctx.out << "                mode " << std::setw(2) << j + 1 << ": " << Fmt(r.frequencies_hz(0, j), 6) << " Hz at 0 rpm -> "
            << Fmt(r.frequencies_hz(rpm.size() - 1, j), 6) << " Hz at " << c.campbell.rpm_max << " rpm\n";
  return Status::Ok();
}

}  // namespace hf

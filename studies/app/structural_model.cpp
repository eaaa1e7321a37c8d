#include "studies/app/structural_model.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "hf/config.hpp"
#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/finite_output.hpp"
#include "parametrization/core/error.hpp"
#include "solver/coupling/added_mass.hpp"
#include "solver/fem/stress.hpp"
#include "studies/config/case_keys.hpp"

namespace hf {

using Json = nlohmann::ordered_json;

IsotropicMaterial MakeMaterial(const RunConfig& c) {
  // IsotropicMaterial keys its errors by its parameters, the keys of the section material.
  return WithCaseKeys(CaseKeys{"material", {}}, [&] {
    return IsotropicMaterial(c.material.youngs_modulus, c.material.poisson_ratio, c.material.density);
  });
}

RotationOptions Rotation(const RunConfig& c, double rpm) {
  RotationOptions r;
  r.rpm = rpm;
  r.axis = Eigen::Vector3d::UnitX();  // the shaft (propellers); for a foil: rotation about x through the root
  r.spin_softening = c.evaluation.spin_softening;
  r.stress_stiffening = c.evaluation.stress_stiffening;
  return r;
}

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

void BladeAxes(const CaseMeshes& m, Eigen::Vector3d& span, Eigen::Vector3d& thickness) {
  span = Eigen::Vector3d::UnitY();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const Panel& p : m.panels.panels)
    if (p.kind == PanelKind::kBlade && p.blade == 0 && p.side == PanelSide::kBack) n += p.area * p.normal;
  thickness = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
}

Json AddedMassJson(const RunConfig& c, const HydroelasticMatrices& h, const LumpedHydro& lh, double seconds) {
  auto vec = [](const Eigen::Vector3d& v) { return Json::array({v[0], v[1], v[2]}); };
  Json j;
  j["model"] = c.geometry_kind == GeometryKind::kFoil
                   ? (c.coupling.root_wall ? "still water, rigid wall at the root plane y = 0 (images)" : "still water, free root")
                   : "key blade, all blades vibrating in phase, frozen wake (apparent mass)";
  j["panels"] = h.surface.size();
  j["elastic_panels"] = h.surface.elastic_count();
  j["wetted_nodes"] = static_cast<int>(h.surface.WettedNodes().size());
  j["total_kg"] = vec(lh.added_mass.total);
  j["lumped_total_kg"] = vec(lh.added_mass.LumpedTotals());
  j["negative_diagonal_entries_removed"] = lh.added_mass.negative_entries;
  j["negative_diagonal_share"] = lh.added_mass.negative_share;
  j["asymmetry_SC"] = lh.asymmetry;
  if (lh.damping.values.size()) {
    j["damping_total_ns_per_m"] = vec(lh.damping.total);
    j["damping_negative_entries_removed"] = lh.damping.negative_entries;
  }
  j["seconds"] = seconds;
  return j;
}

StructuralModel::StructuralModel(const AnalysisContext& ctx, bool with_mass) : material(MakeMaterial(ctx.config)) {
  try {
    as = std::make_unique<Assembler>(ctx.meshes.solid, material);
  } catch (const InputError& e) {
    status = Status::Make(StatusCode::kInvalidInput, e.what());
    return;
  }
  K = as->Stiffness();
  if (with_mass) M = as->Mass();
}

ModalOptions StructuralModel::Modes(const RunConfig& c) const {
  ModalOptions mo;
  mo.num_modes = std::min<int>(c.evaluation.modal.num_modes, static_cast<int>(K.rows()) - 1);
  return mo;
}

StressSummary SummariseStresses(const RunConfig& c, const CaseMeshes& m, const Assembler& as, const Eigen::VectorXd& u_full) {
  StressSummary r;
  const Eigen::MatrixXd sn = NodalStresses(as, u_full);
  const int n = static_cast<int>(m.solid.nodes.size());
  r.max_von_mises = -1;
  r.max_principal = -1e300;
  r.max_displacement = -1;
  for (int v = 0; v < n; ++v) {
    const Vector6d s = sn.row(v).transpose();
    const double vm = VonMises(s);
    const Eigen::Vector3d ps = PrincipalStresses(s);
    const double du = u_full.segment<3>(3 * v).norm();
    r.displacement.insert(r.displacement.end(), {u_full[3 * v], u_full[3 * v + 1], u_full[3 * v + 2]});
    r.von_mises.push_back(vm);
    r.principal_max.push_back(ps[0]);
    r.principal_min.push_back(ps[2]);
    if (vm > r.max_von_mises) { r.max_von_mises = vm; r.node_von_mises = v; }
    if (ps[0] > r.max_principal) { r.max_principal = ps[0]; r.node_principal = v; }
    if (du > r.max_displacement) { r.max_displacement = du; r.node_displacement = v; }
  }
  if (!std::isfinite(r.max_von_mises) || !std::isfinite(r.max_displacement)) {
    r.status = Status::Make(StatusCode::kNumericalError, "NaN in the displacements or stresses");
    return r;
  }
  r.json["max_von_mises_pa"] = Location(c, m, r.node_von_mises);
  r.json["max_von_mises_pa"]["value"] = r.max_von_mises;
  r.json["max_principal_pa"] = Location(c, m, r.node_principal);
  r.json["max_principal_pa"]["value"] = r.max_principal;
  r.json["max_displacement_m"] = Location(c, m, r.node_displacement);
  r.json["max_displacement_m"]["value"] = r.max_displacement;
  return r;
}

Status CaseAddedMass(const RunConfig& c, const CaseMeshes& m, HydroelasticMatrices* out) {
  if (c.geometry_kind == GeometryKind::kFoil)
    return FoilAddedMass(m.panels, m.solid, c.evaluation.bem.rho, c.coupling.root_wall, out);
  return PropellerAddedMass(m.panels, m.solid, c.evaluation.bem.rho, c.evaluation.repanel_wake, out);
}

namespace {

/// Column of `b` with the largest MAC against column j of `a`, and that MAC.
int BestMatch(const Eigen::MatrixXd& mac, int j, double* value) {
  Eigen::Index best = 0;
  *value = mac.row(j).maxCoeff(&best);
  return static_cast<int>(best);
}

}  // namespace

void ReportModes(AnalysisContext& ctx, const Assembler& as, double rpm, const ModalResult& dry, const ModalResult* wet,
                 const ReducedWetModes* consistent, VtuFields* fields) {
  const RunConfig& c = ctx.config;
  Eigen::Vector3d span, thick;
  BladeAxes(ctx.meshes, span, thick);
  const int nd = static_cast<int>(dry.frequencies_hz.size());
  Eigen::MatrixXd mac_wet, mac_cons;
  if (wet) mac_wet = Mac(dry.modes, wet->modes);
  if (wet && consistent && consistent->modes.cols() > 0) mac_cons = Mac(wet->modes, consistent->modes);
  Json modes = Json::array();
  std::ostringstream csv;
  csv << "# hydroflex " << HF_VERSION << ": natural modes of case " << c.name << " at " << rpm
      << " rpm (Coriolis neglected); residual = ||K x - lambda M x|| / ||K x||";
  if (wet) csv << "; wet = lumped BEM added mass (paper eq. 43), matched to the dry mode by MAC";
  if (mac_cons.size()) csv << "; consistent = non-lumped added mass in a basis of " << consistent->basis << " dry modes";
  csv << "\nindex,frequency_hz,type,residual,bending_share,torsion_share,edgewise_share,axial_share";
  if (wet) csv << ",wet_frequency_hz,wet_index,wet_over_dry,wet_mac";
  if (mac_cons.size()) csv << ",consistent_frequency_hz,lumped_over_consistent_minus_1";
  csv << "\n";
  ctx.out << "  modes       : " << nd << " at " << rpm << " rpm, " << as.dofs().num_free() << " dofs"
          << (wet ? " (dry | wet, lumped added mass" : "") << (mac_cons.size() ? " | consistent" : "") << (wet ? ")" : "")
          << "\n";
  for (int k = 0; k < nd; ++k) {
    const Eigen::VectorXd u_full = as.dofs().Expand(dry.modes.col(k));
    ModeShapeShares sh;
    const ModeType type = ClassifyMode(ctx.meshes.solid, u_full, span, thick, &sh);
    const double tot = std::max(1e-300, sh.bending + sh.torsion + sh.edgewise + sh.axial);
    Json j = {{"index", k + 1}, {"frequency_hz", dry.frequencies_hz[k]}, {"wet", false}, {"rpm", rpm},
              {"type", ToString(type)}, {"residual", dry.residuals[k]}};
    csv << k + 1 << ',' << Fmt(dry.frequencies_hz[k], 10) << ',' << ToString(type) << ',' << Fmt(dry.residuals[k], 3) << ','
        << Fmt(sh.bending / tot, 3) << ',' << Fmt(sh.torsion / tot, 3) << ',' << Fmt(sh.edgewise / tot, 3) << ','
        << Fmt(sh.axial / tot, 3);
    if (fields) (*fields)["mode_" + std::to_string(k + 1)] = VtuField{3, std::vector<double>(u_full.data(), u_full.data() + u_full.size())};
    ctx.out << "                mode " << std::setw(2) << k + 1 << ": " << std::setw(10) << Fmt(dry.frequencies_hz[k], 6)
            << " Hz  " << std::setw(9) << ToString(type);
    double mac = 0;
    const int w = wet && k < mac_wet.rows() ? BestMatch(mac_wet, k, &mac) : -1;
    // A wet partner only when the shapes agree (MAC >= 0.5); otherwise the dry mode's wet
    // counterpart lies beyond the computed wet modes or the wet shapes mix several dry ones.
    if (wet && w >= 0 && mac < 0.5) {
      j["wet_mac"] = mac;
      csv << ",,," << Fmt(mac, 4);
      if (mac_cons.size()) csv << ",,";
      ctx.out << " | no wet partner among the computed wet modes (best MAC " << Fmt(mac, 2) << ")";
    } else if (wet && w >= 0) {
      const double fw = wet->frequencies_hz[w];
      j["wet_frequency_hz"] = fw;
      j["wet_index"] = w + 1;
      j["wet_over_dry"] = fw / dry.frequencies_hz[k];
      j["wet_mac"] = mac;
      csv << ',' << Fmt(fw, 10) << ',' << w + 1 << ',' << Fmt(fw / dry.frequencies_hz[k], 6) << ',' << Fmt(mac, 4);
      ctx.out << " | " << std::setw(10) << Fmt(fw, 6) << " Hz (wet/dry " << Fmt(fw / dry.frequencies_hz[k], 4) << ", MAC "
              << Fmt(mac, 3) << ")";
      if (mac_cons.size() && w < mac_cons.rows()) {
        double mc = 0;
        const int q = BestMatch(mac_cons, w, &mc);
        const double fc = consistent->frequencies_hz[q];
        j["consistent_wet_frequency_hz"] = fc;
        j["lumped_over_consistent_minus_1"] = fw / fc - 1;
        csv << ',' << Fmt(fc, 10) << ',' << Fmt(fw / fc - 1, 4);
        ctx.out << " | " << std::setw(10) << Fmt(fc, 6) << " Hz (lumped " << Signed(100 * (fw / fc - 1), 3) << " %)";
      } else if (mac_cons.size()) {
        csv << ",,";
      }
    } else if (wet) {
      csv << ",,,,";
      if (mac_cons.size()) csv << ",,";
    }
    csv << '\n';
    ctx.out << "\n";
    modes.push_back(j);
  }
  if (wet && fields)
    for (int k = 0; k < wet->frequencies_hz.size(); ++k) {
      const Eigen::VectorXd u_full = as.dofs().Expand(wet->modes.col(k));
      (*fields)["wet_mode_" + std::to_string(k + 1)] = VtuField{3, std::vector<double>(u_full.data(), u_full.data() + u_full.size())};
    }
  ctx.summary["dofs"] = as.dofs().num_free();
  ctx.summary["rpm"] = rpm;
  ctx.summary["modes"] = modes;
  if (wet) {
    Json w = Json::array();
    for (int k = 0; k < wet->frequencies_hz.size(); ++k)
      w.push_back({{"index", k + 1}, {"frequency_hz", wet->frequencies_hz[k]}, {"wet", true}, {"rpm", rpm},
                   {"residual", wet->residuals[k]}});
    ctx.summary["wet_modes"] = w;
  }
  if (mac_cons.size()) {
    Json w = Json::array();
    for (int k = 0; k < consistent->frequencies_hz.size(); ++k)
      w.push_back({{"index", k + 1}, {"frequency_hz", consistent->frequencies_hz[k]}, {"wet", true}, {"rpm", rpm},
                   {"added_mass", "consistent"}, {"basis", consistent->basis}});
    ctx.summary["wet_modes_consistent"] = w;
  }
  WriteCsvAtomically(ctx.out_dir / "modes.csv", csv.str());
}

}  // namespace hf

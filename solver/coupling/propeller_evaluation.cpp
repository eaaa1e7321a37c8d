#include "solver/coupling/propeller_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "parametrization/core/timing.hpp"
#include "solver/bem/propeller_influence.hpp"
#include "solver/bem/shaft_speed.hpp"
#include "solver/coupling/load_transfer.hpp"
#include "solver/coupling/wetted_surface.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/cholmod_llt.hpp"
#include "solver/fem/element.hpp"
#include "solver/fem/rotation.hpp"
#include "solver/fem/stress.hpp"

namespace hf {

namespace {

/// Largest nodal displacement magnitude max_a |u_a| [m] of a full-DOF vector.
double MaxNodalDisplacement(const Eigen::VectorXd& u_full) {
  double m = 0;
  for (Eigen::Index a = 0; a + 2 < u_full.size(); a += 3) m = std::max(m, u_full.segment<3>(a).norm());
  return m;
}

/// The stages actually run: the asked-for ones and those they need.
EvaluationStages Closure(EvaluationStages s) {
  s.unsteady_bem = s.unsteady_bem || s.time_domain;
  s.dry_modes = s.dry_modes || s.consistent_basis > 0;
  s.wet_modes = s.wet_modes || s.time_domain;  // reported with the time-domain response
  const bool modes = s.dry_modes || s.wet_modes;
  s.static_response = s.static_response || modes || s.stresses || s.deformed_iteration || s.time_domain;
  s.hydro_matrices = s.hydro_matrices || s.wet_modes || s.consistent_basis > 0 || s.time_domain;
  s.steady_bem = s.steady_bem || (s.static_response && !s.time_domain) || s.deformed_iteration ||
                 (s.hydro_matrices && s.time_domain);
  return s;
}

/// The state shared by the stages of one evaluation.
class Evaluation {
 public:
  Evaluation(const PanelMesh& panels, const SolidMesh& solid, const Material& material,
             const PropellerEvaluationOptions& o)
      : panels_(panels), solid_(solid), material_(material), o_(o), s_(Closure(o.stages)),
        n_(o.rpm / 60.0), omega_(2 * kPi * n_) {}

  PropellerEvaluation Run() {
    const bool flow = s_.steady_bem || s_.static_response || s_.unsteady_bem;
    if (flow && (!(o_.diameter > 0) || !(o_.rpm > 0) || !std::isfinite(o_.rpm)))
      return Fail(Status::Make(StatusCode::kInvalidInput, "propeller evaluation: the diameter and the shaft speed must be positive"));
    if (s_.deformed_iteration && !(o_.iteration.relaxation > 0 && o_.iteration.relaxation <= 1))
      return Fail(Status::Make(StatusCode::kInvalidInput, "hydroelastic: relaxation must lie in (0, 1]"));
    if ((s_.unsteady_bem || (o_.steady_in_mean_wake && s_.steady_bem)) && o_.wake == nullptr)
      return Fail(Status::Make(StatusCode::kInvalidInput,
                               "propeller evaluation: the unsteady BEM and the steady flow in the mean wake need a wake"));
    Status st;
    if (s_.unsteady_bem && !(st = UnsteadyBem()).ok()) return Fail(st);
    if ((s_.steady_bem || s_.hydro_matrices) && !(st = SteadyBem()).ok()) return Fail(st);
    if (s_.hydro_matrices && !(st = HydroMatrices()).ok()) return Fail(st);
    if (s_.static_response && !(st = Structure()).ok()) return Fail(st);
    if (s_.stresses && !(st = Stresses()).ok()) return Fail(st);
    if ((s_.dry_modes || s_.wet_modes || o_.shapes) && !(st = Modes()).ok()) return Fail(st);
    if (s_.time_domain && !(st = TimeDomain()).ok()) return Fail(st);
    r_.status = kept_;
    return std::move(r_);
  }

 private:
  PropellerEvaluation Fail(Status s) {
    r_.status = std::move(s);
    return std::move(r_);
  }

  /// A BEM status that may be kept (accept_unconverged_bem) or ends the evaluation.
  bool Keep(const Status& st) {
    if (st.ok()) return true;
    if (o_.accept_unconverged_bem && st.code == StatusCode::kNotConverged) {
      if (kept_.ok()) kept_ = st;
      return true;
    }
    return false;
  }

  Status UnsteadyBem() {
    const StopWatch clock;
    UnsteadyOptions uo = o_.unsteady;
    uo.keep_fields = uo.keep_fields || s_.time_domain;
    const UnsteadyPropellerSolver bem(panels_, o_.diameter, uo);
    if (!bem.status().ok()) return bem.status();
    r_.unsteady = bem.Solve(o_.advance_ratio, *o_.wake);
    r_.timings.unsteady = clock.Seconds();
    return Keep(r_.unsteady.status) ? Status::Ok() : r_.unsteady.status;
  }

  /// The steady solution on the rigid blade (and the factored key-blade system of the matrices).
  Status SteadyBem() {
    const StopWatch clock;
    if (o_.repanel_wake) {
      if (Status st = RepanelWake(panels_, WakeRepanelOptions{}, &mesh_); !st.ok()) return st;
    } else {
      mesh_ = panels_;
    }
    if (!s_.steady_bem) {  // the frozen-wake added mass needs only the factored system
      lifting_only_ = std::make_unique<SteadyLiftingSolver>(mesh_);
      return lifting_only_->status();
    }
    solver_ = std::make_unique<SteadyPropellerSolver>(mesh_, o_.diameter);
    if (!solver_->status().ok()) return solver_->status();
    j_steady_ = o_.steady_in_mean_wake ? o_.advance_ratio * o_.wake->DiscMeanAxial(o_.hub_ratio) : o_.advance_ratio;
    const Status st = solver_->Solve(j_steady_, o_.bem, &r_.rigid);
    if (!Keep(st)) return st;
    r_.timings.bem += clock.Seconds();
    if (o_.measure_pitch) {
      try {
        r_.pitch_rigid = MeasureSectionPitch(mesh_, 0.5 * o_.diameter, o_.diameter, o_.pitch_r_over_R);
      } catch (const InputError& e) {
        return Status::Make(StatusCode::kInvalidInput, e.what());
      }
      r_.pitch_deformed = r_.pitch_rigid;
    }
    r_.deformed = r_.rigid;
    r_.deformed_panels = mesh_;
    return Status::Ok();
  }

  const SteadyLiftingSolver& Lifting() const { return solver_ ? solver_->lifting() : *lifting_only_; }

  /// C = A^-1 B, M^h (and D^h) of the undeformed blade; the damping convects with the steady flow
  /// at the real shaft speed.
  Status HydroMatrices() {
    const StopWatch clock;
    const SteadyLiftingSolver& lifting = Lifting();
    Status st = MakeWettedSurface(mesh_, lifting.layout().unknown_panel, solid_, WettedSurfaceOptions{}, &ws_);
    if (!st.ok()) return st;
    std::vector<Vec3> v_in;
    SteadyFlow flow;
    if (s_.steady_bem) {
      const double va = j_steady_ * n_ * o_.diameter;
      const auto& points = lifting.matrices().points;
      v_in.resize(points.size());
      for (std::size_t i = 0; i < v_in.size(); ++i) v_in[i] = Vec3(va, 0, 0) - Vec3(-omega_, 0, 0).cross(points[i]);
      flow = SteadyFlowAtShaftSpeed(r_.rigid.flow, n_);
    }
    LiftingHydroOptions ho = o_.hydro;
    ho.damping = ho.damping && s_.steady_bem;
    st = MakeLiftingMatrices(lifting, ws_, o_.bem.rho, flow, v_in, ho, &r_.hydro);
    if (!st.ok()) return st;
    r_.lumped = LumpHydroMatrices(r_.hydro);
    r_.timings.hydro_matrices = clock.Seconds();
    return Status::Ok();
  }

  /// Nodal hydrodynamic load (free DOFs) of per-unknown panel forces.
  Eigen::VectorXd NodalLoad(const std::vector<Vec3>& f) const {
    const DofMap& dofs = as_->dofs();
    return dofs.Restrict(o_.consistent_load_transfer ? TransferPanelForces(ws_, weights_, f) : TransferPanelForces(ws_, f));
  }

  RotationOptions Rotation() const {
    RotationOptions rot;
    rot.rpm = o_.rpm;
    rot.spin_softening = o_.spin_softening;
    rot.stress_stiffening = o_.stress_stiffening;
    return rot;
  }

  /// The static response and the prestressed stiffness (stages 3-4).
  Status Structure() {
    const StopWatch clock;
    try {
      as_ = std::make_unique<Assembler>(solid_, material_);
    } catch (const InputError& e) {
      return Status::Make(StatusCode::kInvalidInput, std::string("structural model: ") + e.what());
    }
    K_ = as_->Stiffness();
    if (o_.consistent_load_transfer)
      if (Status st = MakePanelLoadWeights(ws_, *as_, &weights_); !st.ok()) return st;
    if (s_.time_domain) {
      UnsteadyLoads();
      r_.hydro_load = unsteady_mean_;
    } else {
      r_.hydro_load = NodalLoad(SteadyPanelForces(r_.rigid.flow, n_));
    }
    Eigen::VectorXd u;
    if (s_.deformed_iteration) {
      if (Status st = DeformedIteration(&u); !st.ok()) return st;
    }
    rs_ = RotatingStiffness(*as_, K_, Rotation(), &r_.hydro_load);
    if (!rs_.status.ok()) return Status::Make(rs_.status.code, "static response: " + rs_.status.message);
    if (!s_.deformed_iteration) {
      u = rs_.u0;
      r_.iterations.push_back({r_.rigid.kt, r_.rigid.kq, MaxNodalDisplacement(as_->dofs().Expand(u)), 0.0});
    }
    r_.u_full = as_->dofs().Expand(u);
    if (!r_.u_full.allFinite()) return Status::Make(StatusCode::kNumericalError, "the static displacement is not finite");
    if (s_.steady_bem)
      for (const Vec3& f : SteadyPanelForces(r_.deformed.flow, n_)) r_.hydro_force += f;
    r_.timings.structure += clock.Seconds() - iteration_bem_seconds_;
    return Status::Ok();
  }

  /// Stage 4: (K - Omega^2 M_P) u = f_c + f_h(u) with the BEM on the deformed blade.
  Status DeformedIteration(Eigen::VectorXd* u) {
    SparseMatrix A = K_;
    if (o_.spin_softening) A = K_ - omega_ * omega_ * as_->ProjectedMass(Eigen::Vector3d::UnitX());
    CholmodLlt llt;
    Status st = llt.Compute(A);
    if (!st.ok()) return Status::Make(st.code, "hydroelastic: K - Omega^2 M_P: " + st.message);
    const Eigen::VectorXd f_c = as_->CentrifugalLoad(omega_, Eigen::Vector3d::UnitX());
    const DofMap& dofs = as_->dofs();
    *u = llt.Solve(Eigen::VectorXd(f_c + r_.hydro_load));
    r_.iterations.push_back({r_.rigid.kt, r_.rigid.kq, MaxNodalDisplacement(dofs.Expand(*u)), 0.0});
    const DeformedIterationOptions& it = o_.iteration;
    bool converged = false;
    for (int k = 1; k <= it.max_iterations && !converged; ++k) {
      const StopWatch bem_clock;
      const Eigen::VectorXd uf = dofs.Expand(*u);
      std::vector<Vec3> disp(mesh_.nodes_per_blade);
      for (int a = 0; a < mesh_.nodes_per_blade; ++a) disp[a] = uf.segment<3>(3 * a);
      try {
        r_.deformed_panels = DeformPanelMesh(mesh_, disp, true);
      } catch (const InputError& e) {
        return Status::Make(StatusCode::kInvalidInput, e.what());
      }
      const SteadyPropellerSolver solver(r_.deformed_panels, o_.diameter);
      if (!solver.status().ok()) return solver.status();
      OpenWaterPoint p;
      st = solver.Solve(o_.advance_ratio, o_.bem, &p);
      if (!st.ok()) return st;
      const double bem_seconds = bem_clock.Seconds();
      r_.timings.bem += bem_seconds;
      iteration_bem_seconds_ += bem_seconds;
      const double dkt = std::abs(p.kt - r_.deformed.kt);
      r_.deformed = std::move(p);
      r_.hydro_load = NodalLoad(SteadyPanelForces(r_.deformed.flow, n_));
      const Eigen::VectorXd u_new = llt.Solve(Eigen::VectorXd(f_c + r_.hydro_load));
      *u += it.relaxation * (u_new - *u);
      r_.iterations.push_back({r_.deformed.kt, r_.deformed.kq, MaxNodalDisplacement(dofs.Expand(*u)), dkt});
      converged = dkt < it.kt_tolerance;
    }
    if (!converged) {
      std::ostringstream os;
      os << "hydroelastic: deformed-blade iteration did not settle: |Delta K_T| = " << r_.iterations.back().delta_kt
         << " after " << it.max_iterations << " iterations (tolerance " << it.kt_tolerance << ")";
      if (kept_.ok()) kept_ = Status::Make(StatusCode::kNotConverged, os.str());
    }
    if (!o_.measure_pitch) return Status::Ok();
    try {
      r_.pitch_deformed = MeasureSectionPitch(r_.deformed_panels, mesh_, 0.5 * o_.diameter, o_.diameter, o_.pitch_r_over_R);
    } catch (const InputError& e) {
      return Status::Make(StatusCode::kInvalidInput, e.what());
    }
    return Status::Ok();
  }

  /// The nodal loads of every unsteady step and their revolution mean (free DOFs).
  void UnsteadyLoads() {
    const int steps = r_.unsteady.steps_per_revolution;
    step_loads_.resize(steps);
    unsteady_mean_ = Eigen::VectorXd::Zero(as_->dofs().num_free());
    for (int s = 0; s < steps; ++s) {
      step_loads_[s] = NodalLoad(UnsteadyPanelForces(r_.unsteady, s, n_));
      unsteady_mean_ += step_loads_[s] / steps;
    }
  }

  /// Stage 5: nodal von Mises and largest principal stress of u, and the solid volume.
  Status Stresses() {
    const StopWatch clock;
    const Eigen::MatrixXd ns = NodalStresses(*as_, r_.u_full);
    r_.von_mises.resize(ns.rows());
    r_.max_principal.resize(ns.rows());
    for (Eigen::Index a = 0; a < ns.rows(); ++a) {
      const Vector6d s = ns.row(a).transpose();
      r_.von_mises[a] = VonMises(s);
      r_.max_principal[a] = PrincipalStresses(s)[0];
    }
    r_.volume = 0;
    for (int e = 0; e < as_->num_elements(); ++e) r_.volume += ElementVolume(as_->formulation(e), as_->ElementCoords(e));
    r_.timings.structure += clock.Seconds();
    return Status::Ok();
  }

  /// Stage 6: dry modes (and the basis of the consistent problem), lumped wet modes, quadratic forms.
  Status Modes() {
    const StopWatch clock;
    M_ = as_->Mass();
    const DofMap& dofs = as_->dofs();
    const int n_free = static_cast<int>(K_.rows());
    ModalOptions mo = o_.modal;
    mo.num_modes = std::min(mo.num_modes, n_free - 1);
    if (o_.shapes) {
      if (Status st = QuadraticForms(*o_.shapes); !st.ok()) return st;
    }
    ModalResult basis;
    if (s_.dry_modes) {
      ModalOptions dry = mo;
      dry.num_modes = std::min(std::max(mo.num_modes, s_.consistent_basis), n_free - 1);
      basis = SolveModal(rs_.K_eff, M_, dry);
      if (!basis.status.ok()) return basis.status;
    }
    if (s_.wet_modes) {
      r_.wet = SolveWetModesLumped(rs_.K_eff, M_, dofs, r_.lumped.added_mass.values, mo);
      if (!r_.wet.status.ok()) return Status::Make(r_.wet.status.code, "wet modes: " + r_.wet.status.message);
    }
    if (s_.consistent_basis > 0) {
      r_.wet_consistent = SolveWetModesConsistent(rs_.K_eff, M_, dofs, r_.hydro, basis.modes,
                                                  std::min<int>(mo.num_modes, static_cast<int>(basis.modes.cols())));
      if (!r_.wet_consistent.status.ok()) return r_.wet_consistent.status;
    }
    if (s_.dry_modes) {
      const int keep = std::min<int>(mo.num_modes, static_cast<int>(basis.eigenvalues.size()));
      r_.dry = std::move(basis);
      r_.dry.eigenvalues.conservativeResize(keep);
      r_.dry.frequencies_hz.conservativeResize(keep);
      r_.dry.residuals.conservativeResize(keep);
      r_.dry.modes.conservativeResize(Eigen::NoChange, keep);
    }
    r_.timings.modes = clock.Seconds();
    return Status::Ok();
  }

  /// a_j = p_j^T K_eff p_j, b_j = p_j^T (M + M^Lh) p_j.
  Status QuadraticForms(const Eigen::MatrixXd& P) {
    if (P.rows() != K_.rows())
      return Status::Make(StatusCode::kInvalidInput,
                          "the structural mesh changed size (" + std::to_string(K_.rows()) + " free DOFs, " +
                              std::to_string(P.rows()) + " expected): mesh options must not change between designs");
    const Eigen::VectorXd lumped_free = as_->dofs().Restrict(r_.lumped.added_mass.values);
    r_.shape_stiffness.resize(P.cols());
    r_.shape_mass.resize(P.cols());
    for (Eigen::Index j = 0; j < P.cols(); ++j) {
      const Eigen::VectorXd p = P.col(j);
      r_.shape_stiffness[j] = p.dot(rs_.K_eff * p);
      r_.shape_mass[j] = p.dot(M_ * p) + p.cwiseProduct(lumped_free).dot(p);
    }
    return Status::Ok();
  }

  /// Stage 8: HHT-alpha response to F(t) + f_c with the hydroelastic force, and the coefficients.
  Status TimeDomain() {
    const StopWatch clock;
    const int steps = r_.unsteady.steps_per_revolution;
    const Eigen::VectorXd fc = as_->CentrifugalLoad(omega_, Eigen::Vector3d::UnitX());
    std::vector<Eigen::VectorXd> loads(steps);
    for (int s = 0; s < steps; ++s) loads[s] = step_loads_[s] + fc;
    r_.tip_node = panels_.BladeNode(0, panels_.spanwise_panels);
    const double dt = o_.unsteady.step_deg * kPi / 180.0 / omega_;
    r_.response = RunTimeDomain(*as_, rs_.K_eff, M_, r_.lumped.added_mass.values,
                                o_.hydro.damping ? r_.lumped.damping.values : Eigen::VectorXd(), loads, dt, r_.tip_node,
                                o_.time);
    if (!r_.response.status.ok() && r_.response.status.code != StatusCode::kNotConverged) return r_.response.status;
    if (!r_.response.status.ok() && kept_.ok()) kept_ = r_.response.status;
    // Rigid and elastic key-blade coefficients (ship frame): the hydroelastic resultant is
    // dimensional at the real shaft speed; the coefficients do not depend on it.
    const double f_scale = 1.0 / (o_.unsteady.bem.rho * n_ * n_ * std::pow(o_.diameter, 4));
    r_.rigid_coefficients = r_.unsteady.blade;
    r_.elastic_coefficients = r_.unsteady.blade;
    for (int s = 0; s < steps; ++s) {
      const double psi = r_.unsteady.angle_deg[s] * kPi / 180.0;
      const Eigen::Vector3d fh = ToShipFrame(r_.response.hydroelastic_load.row(s).transpose(), psi);
      const Eigen::Vector3d mh = ToShipFrame(r_.response.hydroelastic_moment.row(s).transpose(), psi);
      for (int c = 0; c < 3; ++c) {
        r_.elastic_coefficients(s, c) += fh[c] * f_scale;
        r_.elastic_coefficients(s, 3 + c) += mh[c] * f_scale / o_.diameter;
      }
    }
    r_.timings.time_domain = clock.Seconds();
    return Status::Ok();
  }

  const PanelMesh& panels_;
  const SolidMesh& solid_;
  const Material& material_;
  const PropellerEvaluationOptions& o_;
  const EvaluationStages s_;
  const double n_, omega_;  ///< shaft speed [rev/s], [rad/s]
  PropellerEvaluation r_;
  Status kept_;             ///< a kNotConverged that did not end the evaluation
  PanelMesh mesh_;          ///< the BEM mesh (re-panelled wake)
  double j_steady_ = 0;
  double iteration_bem_seconds_ = 0;  ///< BEM time inside the structural stage [s]
  std::unique_ptr<SteadyPropellerSolver> solver_;
  std::unique_ptr<SteadyLiftingSolver> lifting_only_;
  WettedSurface ws_;
  std::unique_ptr<Assembler> as_;
  PanelLoadWeights weights_;
  SparseMatrix K_, M_;
  RotatingState rs_;
  std::vector<Eigen::VectorXd> step_loads_;
  Eigen::VectorXd unsteady_mean_;
};

}  // namespace

PropellerEvaluation EvaluatePropeller(const PanelMesh& panels, const SolidMesh& solid, const Material& material,
                                      const PropellerEvaluationOptions& options) {
  return Evaluation(panels, solid, material, options).Run();
}

}  // namespace hf

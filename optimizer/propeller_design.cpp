#include "optimizer/propeller_design.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/load_transfer.hpp"
#include "solver/coupling/wet_modes.hpp"
#include "solver/coupling/wetted_surface.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/rotation.hpp"
#include "solver/fem/stress.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hf {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Shaft speed at which SteadyPropellerSolver::Solve returns its panel forces [rev/s].
constexpr double kSolverRps = 10.0;

std::string FormatX(const Eigen::VectorXd& x) {
  std::ostringstream os;
  os.precision(8);
  os << "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
  os << "]";
  return os.str();
}

double StressOf(const Vector6d& s, StressMeasure m) {
  return m == StressMeasure::kVonMises ? VonMises(s) : PrincipalStresses(s)[0];
}

}  // namespace

double KsAggregate(const std::vector<double>& stress, double reference, double rho) {
  HF_VERIFY(!stress.empty() && reference > 0 && rho > 0, "KS aggregate of " << stress.size() << " values");
  double gmax = -std::numeric_limits<double>::infinity();
  for (double s : stress) gmax = std::max(gmax, s / reference);
  double sum = 0;
  for (double s : stress) sum += std::exp(rho * (s / reference - gmax));
  return gmax + std::log(sum) / rho;
}

void PropellerDesignSetup::Validate() const {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const PropellerVariable& v = variables[i];
    const std::string key = "optimize.variables[" + std::to_string(i) + "]";
    HF_INPUT_CHECK(!v.name.empty(), key + ".name", "design variable " << i << " has no name");
    for (std::size_t j = 0; j < i; ++j)
      HF_INPUT_CHECK(variables[j].name != v.name, key + ".name", "design variable name '" << v.name << "' is used twice");
    if (v.youngs_modulus) {
      CheckVariableBounds(v.name, v.lower, v.upper, true, key);
      HF_INPUT_CHECK(v.lower > 0, key + ".lower", "the Young's modulus scale of '" << v.name << "' must stay above 0");
    } else {
      BladeVariable b = v.blade;
      b.name = v.name;
      b.lower = v.lower;
      b.upper = v.upper;
      CheckBladeVariable(b, baseline, key);
    }
  }
  HF_INPUT_CHECK(rpm > 0 && std::isfinite(rpm), "flow.rpm", "an optimisation needs a shaft speed flow.rpm > 0");
  HF_INPUT_CHECK(modes >= 1, "optimize.frequencies.modes", "at least one mode");
  HF_INPUT_CHECK(ks_rho > 0, "optimize.ks_rho", "the KS parameter must be positive");
  HF_INPUT_CHECK(stress_reference > 0, "optimize.stress_reference", "the stress reference must be positive");
}

PropellerVariable BladeDesignVariable(std::string name, BladeQuantity quantity, int index, BladeVariable::Mode mode,
                                      double lower, double upper) {
  PropellerVariable v;
  v.name = std::move(name);
  v.blade.name = v.name;
  v.blade.quantity = quantity;
  v.blade.index = index;
  v.blade.mode = mode;
  v.blade.lower = v.lower = lower;
  v.blade.upper = v.upper = upper;
  return v;
}

PropellerVariable YoungsModulusVariable(std::string name, double lower, double upper) {
  PropellerVariable v;
  v.name = std::move(name);
  v.youngs_modulus = true;
  v.lower = lower;
  v.upper = upper;
  return v;
}

PropellerParams DesignParams(const PropellerDesignSetup& setup, const Eigen::VectorXd& x, double* youngs_modulus) {
  HF_VERIFY(x.size() == static_cast<Eigen::Index>(setup.variables.size()),
            "design vector has " << x.size() << " entries, expected " << setup.variables.size());
  PropellerParams p = setup.baseline;
  double e = setup.youngs_modulus;
  for (std::size_t i = 0; i < setup.variables.size(); ++i) {
    const PropellerVariable& v = setup.variables[i];
    if (v.youngs_modulus)
      e *= x[i];
    else
      ApplyBladeVariable(v.blade, x[i], &p);
  }
  p.Validate();
  if (youngs_modulus) *youngs_modulus = e;
  return p;
}

DesignPoint EvaluateDesign(const PropellerDesignSetup& setup, const Eigen::VectorXd& x, const DesignRequest& request) {
  DesignPoint d;
  auto fail = [&](StatusCode code, const std::string& what) {
    d.status = Status::Make(code, "design " + FormatX(x) + ": " + what);
    return std::move(d);
  };
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) return fail(StatusCode::kInvalidInput, "a design variable is not a finite number");

  // Geometry and meshes.
  auto t0 = Clock::now();
  std::unique_ptr<PropellerSurface> surface;
  PanelMesh panels;
  SolidMesh solid;
  try {
    d.params = DesignParams(setup, x, &d.youngs_modulus);
    surface = std::make_unique<PropellerSurface>(d.params);
    panels = BuildPanelMesh(*surface, setup.mesh);
    solid = BuildSolidMesh(*surface, panels, setup.mesh);
  } catch (const InputError& e) {
    return fail(StatusCode::kInvalidInput, std::string("the blade generator refuses this design: ") + e.what());
  }
  d.timings.geometry = Since(t0);

  // Steady BEM on the rigid blade.
  t0 = Clock::now();
  const double n = setup.rpm / 60.0, diameter = d.params.diameter;
  SteadyOptions bem = setup.bem;
  bem.kutta_tolerance = std::min(bem.kutta_tolerance, 1e-8);
  bem.kutta_max_iterations = std::max(bem.kutta_max_iterations, 30);
  const auto solver = std::make_unique<SteadyPropellerSolver>(panels, diameter);
  if (!solver->status().ok()) return fail(solver->status().code, solver->status().message);
  OpenWaterPoint ow;
  Status st = solver->Solve(setup.advance_ratio, bem, &ow);
  if (!st.ok()) return fail(st.code, "steady BEM: " + st.message);
  d.kt = ow.kt;
  d.kq = ow.kq;
  d.eta = ow.eta;
  d.timings.bem = Since(t0);

  // Lumped added mass (frozen wake, key blade, all blades in phase).
  t0 = Clock::now();
  const SteadyLiftingSolver& lifting = solver->lifting();
  WettedSurface ws;
  st = MakeWettedSurface(panels, lifting.layout().unknown_panel, solid, WettedSurfaceOptions{}, &ws);
  if (!st.ok()) return fail(st.code, st.message);
  HydroelasticMatrices hm;
  LiftingHydroOptions ho;
  ho.damping = false;
  st = MakeLiftingMatrices(lifting, ws, bem.rho, SteadyFlow{}, {}, ho, &hm);
  if (!st.ok()) return fail(st.code, "added mass: " + st.message);
  const Eigen::VectorXd lumped = LumpHydroMatrices(hm).added_mass.values;
  d.timings.added_mass = Since(t0);

  // Structure: static response to centrifugal + hydrodynamic load, prestress, stresses, mass.
  t0 = Clock::now();
  std::unique_ptr<IsotropicMaterial> material;
  std::unique_ptr<Assembler> as;
  try {
    material = std::make_unique<IsotropicMaterial>(d.youngs_modulus, setup.poisson_ratio, setup.density);
    as = std::make_unique<Assembler>(solid, *material);
  } catch (const InputError& e) {
    return fail(StatusCode::kInvalidInput, std::string("structural model: ") + e.what());
  }
  const DofMap& dofs = as->dofs();
  PanelLoadWeights weights;
  st = MakePanelLoadWeights(ws, *as, &weights);
  if (!st.ok()) return fail(st.code, st.message);
  std::vector<Vec3> forces(ow.flow.panel_force_pressure.size());
  const double scale = (n / kSolverRps) * (n / kSolverRps);
  for (std::size_t i = 0; i < forces.size(); ++i)
    forces[i] = scale * (ow.flow.panel_force_pressure[i] + ow.flow.panel_force_friction[i]);
  const Eigen::VectorXd f_h = dofs.Restrict(TransferPanelForces(ws, weights, forces));
  const SparseMatrix K = as->Stiffness();
  RotationOptions rot;
  rot.rpm = setup.rpm;
  rot.spin_softening = setup.spin_softening;
  rot.stress_stiffening = setup.stress_stiffening;
  const RotatingState rs = RotatingStiffness(*as, K, rot, &f_h);
  if (!rs.status.ok()) return fail(rs.status.code, "static response: " + rs.status.message);
  d.u_full = dofs.Expand(rs.u0);
  if (!d.u_full.allFinite()) return fail(StatusCode::kNumericalError, "the static displacement is not finite");
  const Eigen::MatrixXd ns = NodalStresses(*as, d.u_full);
  d.nodal_stress.resize(ns.rows());
  for (Eigen::Index a = 0; a < ns.rows(); ++a) d.nodal_stress[a] = StressOf(Vector6d(ns.row(a).transpose()), setup.stress);
  d.max_stress = *std::max_element(d.nodal_stress.begin(), d.nodal_stress.end());
  d.ks = KsAggregate(d.nodal_stress, setup.stress_reference, setup.ks_rho);
  double volume = 0;
  for (int e = 0; e < as->num_elements(); ++e) volume += ElementVolume(as->formulation(e), as->ElementCoords(e));
  d.mass = setup.density * volume;
  d.timings.structure = Since(t0);

  // Wet modes and the quadratic forms of given shapes.
  t0 = Clock::now();
  const SparseMatrix M = as->Mass();
  const Eigen::VectorXd lumped_free = dofs.Restrict(lumped);
  if (request.shapes) {
    const Eigen::MatrixXd& P = *request.shapes;
    if (P.rows() != K.rows())
      return fail(StatusCode::kInvalidInput, "the structural mesh changed size (" + std::to_string(K.rows()) + " free DOFs, " +
                                                 std::to_string(P.rows()) + " expected): mesh options must not change between designs");
    d.shape_stiffness.resize(P.cols());
    d.shape_mass.resize(P.cols());
    for (Eigen::Index j = 0; j < P.cols(); ++j) {
      const Eigen::VectorXd p = P.col(j);
      d.shape_stiffness[j] = p.dot(rs.K_eff * p);
      d.shape_mass[j] = p.dot(M * p) + p.cwiseProduct(lumped_free).dot(p);
    }
  }
  if (request.modes) {
    ModalOptions mo;
    mo.num_modes = std::min<int>(setup.modes, static_cast<int>(K.rows()) - 1);
    mo.tolerance = 1e-12;
    ModalResult wet = SolveWetModesLumped(rs.K_eff, M, dofs, lumped, mo);
    if (!wet.status.ok()) return fail(wet.status.code, "wet modes: " + wet.status.message);
    d.eigenvalues = std::move(wet.eigenvalues);
    d.frequencies_hz = std::move(wet.frequencies_hz);
    d.modes = std::move(wet.modes);
  }
  d.timings.modes = Since(t0);

  // Unsteady force harmonic in the wake.
  if (setup.force.enabled) {
    t0 = Clock::now();
    if (!setup.force.wake) return fail(StatusCode::kInvalidInput, "the force-harmonic functional needs a wake (flow.wake_file)");
    UnsteadyOptions uo = setup.force.unsteady;
    uo.bem = bem;
    const UnsteadyPropellerSolver us(panels, diameter, uo);
    if (!us.status().ok()) return fail(us.status().code, "unsteady BEM: " + us.status().message);
    const UnsteadyResult ur = us.Solve(setup.advance_ratio, *setup.force.wake);
    if (!ur.status.ok()) return fail(ur.status.code, "unsteady BEM: " + ur.status.message);
    const Eigen::MatrixXd& F = setup.force.bearing ? ur.total : ur.blade;
    const int kmax = std::min(setup.force.order, ur.steps_per_revolution / 2 - 1);
    if (kmax < setup.force.order)
      return fail(StatusCode::kInvalidInput, "harmonic " + std::to_string(setup.force.order) + " needs a finer unsteady step");
    d.force_harmonic = HarmonicAmplitudes(F.col(setup.force.component), kmax)[setup.force.order];
    d.timings.unsteady = Since(t0);
  }
  if (request.keep_meshes) {
    d.panels = std::move(panels);
    d.solid = std::move(solid);
  }
  d.status = Status::Ok();
  return d;
}

std::vector<DesignPoint> EvaluateDesigns(const std::vector<const PropellerDesignSetup*>& setups,
                                         const std::vector<Eigen::VectorXd>& xs, const DesignRequest& request, int threads) {
  HF_VERIFY(setups.size() == xs.size(), "EvaluateDesigns: " << setups.size() << " setups for " << xs.size() << " points");
  std::vector<DesignPoint> out(xs.size());
  const int count = static_cast<int>(xs.size());
  int nt = 1;
#ifdef _OPENMP
  nt = std::max(1, std::min(count, threads > 0 ? threads : omp_get_max_threads()));
#endif
  // One thread: a plain loop (inside even a one-thread OpenMP region the solvers' own parallel
  // loops and BLAS were measured 3.5 x slower in wall time, waiting).
#pragma omp parallel for schedule(dynamic) num_threads(nt) if (nt > 1)
  for (int i = 0; i < count; ++i) {
    try {
      out[i] = EvaluateDesign(*setups[i], xs[i], request);
    } catch (const std::exception& e) {
      out[i].status = Status::Make(StatusCode::kFailure, e.what());
    }
  }
  return out;
}

}  // namespace hf

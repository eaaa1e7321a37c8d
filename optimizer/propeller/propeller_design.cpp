#include "optimizer/propeller/propeller_design.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "parametrization/core/error.hpp"
#include "parametrization/core/timing.hpp"
#include "solver/coupling/propeller_evaluation.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace hf {
namespace {

std::string FormatX(const Eigen::VectorXd& x) {
  std::ostringstream os;
  os.precision(8);
  os << "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
  os << "]";
  return os.str();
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
    const std::string key = "variables[" + std::to_string(i) + "]";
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
  HF_INPUT_CHECK(rpm > 0 && std::isfinite(rpm), "rpm", "an optimisation needs a shaft speed rpm > 0");
  HF_INPUT_CHECK(modes >= 1, "modes", "at least one mode");
  HF_INPUT_CHECK(ks_rho > 0, "ks_rho", "the KS parameter must be positive");
  HF_INPUT_CHECK(stress_reference > 0, "stress_reference", "the stress reference must be positive");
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
  const StopWatch geometry_clock;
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
  d.timings.geometry = geometry_clock.Seconds();

  // The coupled chain on the rigid blade (PropellerEvaluation): steady BEM, lumped added mass,
  // static response and prestress, nodal stresses, wet modes, the unsteady BEM.
  const double diameter = d.params.diameter;
  std::unique_ptr<IsotropicMaterial> material;
  try {
    material = std::make_unique<IsotropicMaterial>(d.youngs_modulus, setup.poisson_ratio, setup.density);
  } catch (const InputError& e) {
    return fail(StatusCode::kInvalidInput, std::string("structural model: ") + e.what());
  }
  PropellerEvaluationOptions o;
  o.stages.stresses = true;
  o.stages.wet_modes = request.modes;
  o.stages.unsteady_bem = setup.force.enabled;
  o.advance_ratio = setup.advance_ratio;
  o.rpm = setup.rpm;
  o.diameter = diameter;
  o.bem = setup.bem;
  o.bem.kutta_tolerance = std::min(o.bem.kutta_tolerance, 1e-8);
  o.bem.kutta_max_iterations = std::max(o.bem.kutta_max_iterations, 30);
  o.repanel_wake = false;
  o.hydro.damping = false;
  o.spin_softening = setup.spin_softening;
  o.stress_stiffening = setup.stress_stiffening;
  o.modal.num_modes = setup.modes;
  o.modal.tolerance = 1e-12;
  o.shapes = request.shapes;
  if (setup.force.enabled) {
    if (!setup.force.wake) return fail(StatusCode::kInvalidInput, "the force-harmonic functional needs a wake field (force.wake)");
    o.unsteady = setup.force.unsteady;
    o.unsteady.bem = o.bem;
    o.wake = setup.force.wake.get();
  }
  PropellerEvaluation e = EvaluatePropeller(panels, solid, *material, o);
  if (!e.status.ok()) return fail(e.status.code, e.status.message);
  d.kt = e.rigid.kt;
  d.kq = e.rigid.kq;
  d.eta = e.rigid.eta;
  d.u_full = std::move(e.u_full);
  d.nodal_stress = setup.stress == StressMeasure::kVonMises ? std::move(e.von_mises) : std::move(e.max_principal);
  d.max_stress = *std::max_element(d.nodal_stress.begin(), d.nodal_stress.end());
  d.ks = KsAggregate(d.nodal_stress, setup.stress_reference, setup.ks_rho);
  d.mass = setup.density * e.volume;
  d.shape_stiffness = std::move(e.shape_stiffness);
  d.shape_mass = std::move(e.shape_mass);
  if (request.modes) {
    d.eigenvalues = std::move(e.wet.eigenvalues);
    d.frequencies_hz = std::move(e.wet.frequencies_hz);
    d.modes = std::move(e.wet.modes);
  }
  if (setup.force.enabled) {
    const UnsteadyResult& ur = e.unsteady;
    const Eigen::MatrixXd& F = setup.force.bearing ? ur.total : ur.blade;
    const int kmax = std::min(setup.force.order, ur.steps_per_revolution / 2 - 1);
    if (kmax < setup.force.order)
      return fail(StatusCode::kInvalidInput, "harmonic " + std::to_string(setup.force.order) + " needs a finer unsteady step");
    d.force_harmonic = HarmonicAmplitudes(F.col(setup.force.component), kmax)[setup.force.order];
  }
  d.timings.bem = e.timings.bem;
  d.timings.added_mass = e.timings.hydro_matrices;
  d.timings.structure = e.timings.structure;
  d.timings.modes = e.timings.modes;
  d.timings.unsteady = e.timings.unsteady;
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

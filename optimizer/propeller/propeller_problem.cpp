#include "optimizer/propeller/propeller_problem.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

using Clock = std::chrono::steady_clock;

/// The perturbed design points of a gradient: x + s_j h_k e_k for the signs of the scheme.
struct Perturbation {
  int variable = 0;
  double delta = 0;
};

std::vector<Perturbation> Perturbations(const PropellerProblemSetup& s, bool central) {
  std::vector<Perturbation> p;
  for (std::size_t k = 0; k < s.design.variables.size(); ++k) {
    const PropellerVariable& v = s.design.variables[k];
    const double h = s.gradient.step * (v.upper - v.lower);
    if (!(h > 0)) continue;  // fixed variable: the reduced problem never asks for it
    p.push_back({static_cast<int>(k), h});
    if (central) p.push_back({static_cast<int>(k), -h});
  }
  return p;
}

/// Evaluates the points x + delta e_k in parallel.
std::vector<DesignPoint> EvaluatePoints(const PropellerDesignSetup& design, const Eigen::VectorXd& x,
                                        const std::vector<Perturbation>& pts, const DesignRequest& request, int threads) {
  std::vector<const PropellerDesignSetup*> setups(pts.size(), &design);
  std::vector<Eigen::VectorXd> xs(pts.size(), x);
  for (std::size_t i = 0; i < pts.size(); ++i) xs[i][pts[i].variable] += pts[i].delta;
  return EvaluateDesigns(setups, xs, request, threads);
}

}  // namespace

DesignFunctional ParseDesignFunctional(const std::string& n, const std::string& key) {
  return ParseName<DesignFunctional>(n, key, "functional");
}

std::string ToString(DesignFunctional f) { return ToName(f); }

PropellerProblem::PropellerProblem(PropellerProblemSetup setup) : setup_(std::move(setup)) {
  try {
    setup_.design.Validate();
  } catch (const InputError& e) {
    throw e.Within("design");
  }
  HF_INPUT_CHECK(!setup_.design.variables.empty(), "design.variables", "an optimisation needs at least one design variable");
  HF_INPUT_CHECK(setup_.constraint_guard >= 0 && setup_.constraint_guard < 0.1, "constraint_guard",
                 "the constraint guard " << setup_.constraint_guard << " is outside [0, 0.1)");
  HF_INPUT_CHECK(setup_.gradient.step > 0 && setup_.gradient.step <= 0.1, "gradient.step",
                 "the finite-difference step " << setup_.gradient.step << " (fraction of the bound range) is outside (0, 0.1]");
  const bool needs_force = setup_.objective == DesignFunctional::kForceHarmonic || setup_.force_max_ratio > 0;
  HF_INPUT_CHECK(!needs_force || setup_.design.force.enabled, "design.force.enabled",
                 "the force-harmonic functional needs the force harmonic (design.force) and a wake field");
  if (setup_.frequencies) {
    setup_.windows.rpm = setup_.design.rpm;
    setup_.windows.blades = setup_.design.baseline.blades;
    try {
      setup_.windows.Validate();
    } catch (const InputError& e) {
      throw e.Within("windows");
    }
    int highest = 0;
    for (int m : setup_.windows.tracked_modes) highest = std::max(highest, m);
    setup_.design.modes = std::max(setup_.design.modes, highest + 2);
  }
  DesignRequest req;
  req.modes = true;
  req.keep_meshes = true;
  start_ = EvaluateDesign(setup_.design, StartX(), req);
  if (!start_.status.ok()) throw Error("the starting design cannot be evaluated: " + start_.status.message);
  setup_.design.stress_reference = start_.max_stress;
  start_.ks = KsAggregate(start_.nodal_stress, start_.max_stress, setup_.design.ks_rho);
  ks0_ = start_.ks;
  mass0_ = start_.mass;
  force0_ = start_.force_harmonic;
  kt_target_ = setup_.kt.target > 0 ? setup_.kt.target : start_.kt;
  if (needs_force && !(force0_ > 0)) throw Error("the force harmonic of the start is zero: nothing to normalise by");
  f0_ = Functional(start_, setup_.objective);
  HF_INPUT_CHECK(f0_ > 0, "objective", "the objective is zero at the start: nothing to normalise by");

  using TM = ThrustConstraint::Mode;
  if (setup_.kt.mode == TM::kBand) ineq_names_.insert(ineq_names_.end(), {"kt_upper", "kt_lower"});
  if (setup_.kt.mode == TM::kMinimum) ineq_names_.push_back("kt_minimum");
  if (setup_.kt.mode == TM::kEqual) eq_names_.push_back("kt");
  if (setup_.ks_max_ratio > 0) ineq_names_.push_back("ks_stress");
  if (setup_.mass_max_ratio > 0) ineq_names_.push_back("mass");
  if (setup_.force_max_ratio > 0) ineq_names_.push_back("force_harmonic");
  if (setup_.frequencies) {
    try {
      windows_ = ChooseWindows(setup_.windows, start_.frequencies_hz);
    } catch (const InputError& e) {
      throw e.Within("windows");
    }
    reference_.resize(start_.modes.rows(), static_cast<Eigen::Index>(windows_.size()));
    for (std::size_t i = 0; i < windows_.size(); ++i) {
      reference_.col(i) = start_.modes.col(windows_[i].mode - 1);
      if (windows_[i].order_below) ineq_names_.push_back("f" + std::to_string(windows_[i].mode) + "_lower");
      if (windows_[i].order_above) ineq_names_.push_back("f" + std::to_string(windows_[i].mode) + "_upper");
    }
  }
}

Eigen::VectorXd PropellerProblem::StartX() const {
  Eigen::VectorXd x(setup_.design.variables.size());
  for (std::size_t i = 0; i < setup_.design.variables.size(); ++i) x[i] = setup_.design.variables[i].initial();
  return x;
}

std::vector<DesignVariable> PropellerProblem::Variables() const {
  std::vector<DesignVariable> v;
  for (const PropellerVariable& p : setup_.design.variables) v.push_back({p.name, p.lower, p.upper, p.initial(), 0.0});
  return v;
}

double PropellerProblem::Functional(const DesignPoint& p, DesignFunctional which) const {
  switch (which) {
    case DesignFunctional::kMass: return p.mass;
    case DesignFunctional::kKsStress: return KsAggregate(p.nodal_stress, setup_.design.stress_reference, setup_.design.ks_rho);
    case DesignFunctional::kThrust: return p.kt;
    case DesignFunctional::kForceHarmonic: return p.force_harmonic;
  }
  return 0;
}

Eigen::VectorXd PropellerProblem::TrackedFrequencies(const DesignPoint& p, std::vector<int>* match, std::vector<double>* mac) const {
  Eigen::VectorXd f(windows_.size());
  if (windows_.empty()) return f;
  HF_VERIFY(p.modes.rows() == reference_.rows(), "mode shapes of " << p.modes.rows() << " DOFs, the start has " << reference_.rows());
  const std::vector<int> m = TrackModes(reference_, p.modes, mac);
  for (std::size_t i = 0; i < m.size(); ++i) f[i] = m[i] >= 0 ? p.frequencies_hz[m[i]] : 0.0;
  if (match) *match = m;
  return f;
}

void PropellerProblem::Values(const DesignPoint& p, const Eigen::VectorXd& ft, Evaluation* out) const {
  out->f = Functional(p, setup_.objective) / f0_;
  int gi = 0;
  const double r = p.kt / kt_target_;
  using TM = ThrustConstraint::Mode;
  if (setup_.kt.mode == TM::kBand) {
    out->g[gi++] = r - 1 - setup_.kt.tolerance;
    out->g[gi++] = 1 - setup_.kt.tolerance - r;
  }
  if (setup_.kt.mode == TM::kMinimum) out->g[gi++] = 1 - r;
  if (setup_.kt.mode == TM::kEqual) out->h[0] = r - 1;
  if (setup_.ks_max_ratio > 0) out->g[gi++] = Functional(p, DesignFunctional::kKsStress) / (setup_.ks_max_ratio * ks0_) - 1;
  if (setup_.mass_max_ratio > 0) out->g[gi++] = p.mass / (setup_.mass_max_ratio * mass0_) - 1;
  if (setup_.force_max_ratio > 0) out->g[gi++] = p.force_harmonic / (setup_.force_max_ratio * force0_) - 1;
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    if (windows_[i].order_below) out->g[gi++] = 1 - ft[i] / windows_[i].lower_hz;
    if (windows_[i].order_above) out->g[gi++] = ft[i] / windows_[i].upper_hz - 1;
  }
  out->g.array() += setup_.constraint_guard;
}

Status PropellerProblem::Evaluate(const Eigen::VectorXd& x, bool with_gradients, Evaluation* out) {
  const auto t0 = Clock::now();
  PropellerEvaluationRecord rec;
  rec.x = x;
  // Semi-analytic frequency rows with the central scheme only (propeller_problem.hpp).
  const bool analytic = setup_.gradient.analytic_frequencies && setup_.gradient.central && !windows_.empty();
  DesignRequest req;
  req.modes = !windows_.empty();
  DesignPoint base = EvaluateDesign(setup_.design, x, req);
  auto finish = [&](Status s) {
    rec.status = s;
    rec.values = *out;
    rec.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    base.modes.resize(0, 0);
    base.u_full.resize(0);
    base.nodal_stress.clear();
    rec.point = std::move(base);
    if (observer_) observer_(rec);
    return s;
  };
  if (!base.status.ok()) return finish(base.status);
  Eigen::VectorXd ft = TrackedFrequencies(base, &rec.tracked, &rec.mac);
  for (std::size_t i = 0; i < rec.tracked.size(); ++i)
    if (rec.tracked[i] < 0)
      return finish(Status::Make(StatusCode::kFailure, "tracked mode " + std::to_string(windows_[i].mode) + " was not found"));
  Values(base, ft, out);
  if (!with_gradients) return finish(Status::Ok());

  // Finite differences over the perturbed points, evaluated in parallel.
  const bool central = setup_.gradient.central;
  const std::vector<Perturbation> pts = Perturbations(setup_, central);
  Eigen::MatrixXd shapes(base.modes.rows(), static_cast<Eigen::Index>(windows_.size()));
  for (std::size_t i = 0; i < windows_.size(); ++i) shapes.col(i) = base.modes.col(rec.tracked[i]);
  DesignRequest preq;
  preq.modes = !windows_.empty() && !analytic;
  if (analytic) preq.shapes = &shapes;
  const std::vector<DesignPoint> pp = EvaluatePoints(setup_.design, x, pts, preq, setup_.gradient.threads);
  for (std::size_t i = 0; i < pp.size(); ++i)
    if (!pp[i].status.ok())
      return finish(Status::Make(pp[i].status.code, "finite-difference point of '" + setup_.design.variables[pts[i].variable].name +
                                                        "': " + pp[i].status.message));
  const int m = static_cast<int>(out->g.size()), p = static_cast<int>(out->h.size());
  Evaluation e_plus, e_minus;
  PrepareEvaluation(static_cast<int>(x.size()), m, p, false, &e_plus);
  PrepareEvaluation(static_cast<int>(x.size()), m, p, false, &e_minus);
  const std::size_t step = central ? 2 : 1;
  for (std::size_t i = 0; i < pp.size(); i += step) {
    const int k = pts[i].variable;
    const double h = pts[i].delta;
    auto freq = [&](const DesignPoint& d, std::vector<int>* match) {
      return analytic ? ft : TrackedFrequencies(d, match, nullptr);
    };
    Values(pp[i], freq(pp[i], nullptr), &e_plus);
    if (central) {
      Values(pp[i + 1], freq(pp[i + 1], nullptr), &e_minus);
    } else {
      e_minus.f = out->f;
      e_minus.g = out->g;
      e_minus.h = out->h;
    }
    const double denom = central ? 2 * h : h;
    out->grad_f[k] = (e_plus.f - e_minus.f) / denom;
    if (m) out->jac_g.col(k) = (e_plus.g - e_minus.g) / denom;
    if (p) out->jac_h.col(k) = (e_plus.h - e_minus.h) / denom;
    if (analytic) {
      // Replace the frequency rows by the semi-analytic sensitivities.
      int gi = m;
      for (int w = static_cast<int>(windows_.size()) - 1; w >= 0; --w) {
        const double lambda = base.eigenvalues[rec.tracked[w]];
        const double da = pp[i].shape_stiffness[w] - pp[i + 1].shape_stiffness[w];
        const double db = pp[i].shape_mass[w] - pp[i + 1].shape_mass[w];
        const double mass = 0.5 * (pp[i].shape_mass[w] + pp[i + 1].shape_mass[w]);
        const double dlambda = (da - lambda * db) / (denom * mass);
        const double df = dlambda / (8 * kPi * kPi * ft[w]);
        if (windows_[w].order_above) out->jac_g(--gi, k) = df / windows_[w].upper_hz;
        if (windows_[w].order_below) out->jac_g(--gi, k) = -df / windows_[w].lower_hz;
      }
    }
  }
  return finish(Status::Ok());
}

FrequencyGradient WetFrequencyGradient(const PropellerProblem& problem, const Eigen::VectorXd& x, double step,
                                       bool with_finite_difference) {
  FrequencyGradient r;
  const PropellerProblemSetup& s = problem.setup();
  DesignRequest req;
  req.modes = true;
  const DesignPoint base = EvaluateDesign(s.design, x, req);
  if (!base.status.ok()) {
    r.status = base.status;
    return r;
  }
  std::vector<int> match;
  r.frequencies_hz = problem.TrackedFrequencies(base, &match, nullptr);
  const int nt = static_cast<int>(match.size()), nv = static_cast<int>(x.size());
  Eigen::MatrixXd shapes(base.modes.rows(), nt);
  for (int i = 0; i < nt; ++i) shapes.col(i) = base.modes.col(match[i]);
  std::vector<Perturbation> pts;
  for (int k = 0; k < nv; ++k) {
    const double h = step * (s.design.variables[k].upper - s.design.variables[k].lower);
    pts.push_back({k, h});
    pts.push_back({k, -h});
  }
  DesignRequest preq;
  preq.modes = with_finite_difference;
  preq.shapes = &shapes;
  const std::vector<DesignPoint> pp = EvaluatePoints(s.design, x, pts, preq, s.gradient.threads);
  r.analytic.resize(nt, nv);
  if (with_finite_difference) r.finite_difference.resize(nt, nv);
  for (int k = 0; k < nv; ++k) {
    const DesignPoint& a = pp[2 * k];
    const DesignPoint& b = pp[2 * k + 1];
    if (!a.status.ok() || !b.status.ok()) {
      r.status = a.status.ok() ? b.status : a.status;
      return r;
    }
    const double h = pts[2 * k].delta;
    for (int i = 0; i < nt; ++i) {
      const double lambda = base.eigenvalues[match[i]];
      const double mass = 0.5 * (a.shape_mass[i] + b.shape_mass[i]);
      const double dlambda = ((a.shape_stiffness[i] - b.shape_stiffness[i]) - lambda * (a.shape_mass[i] - b.shape_mass[i])) / (2 * h * mass);
      r.analytic(i, k) = dlambda / (8 * kPi * kPi * r.frequencies_hz[i]);
    }
    if (with_finite_difference) {
      const Eigen::VectorXd fa = problem.TrackedFrequencies(a, nullptr, nullptr);
      const Eigen::VectorXd fb = problem.TrackedFrequencies(b, nullptr, nullptr);
      r.finite_difference.col(k) = (fa - fb) / (2 * h);
    }
  }
  r.status = Status::Ok();
  return r;
}

}  // namespace hf

/// \file driver_options.hpp
/// \brief The stopping tolerances and safeguards of a driver run (driver.hpp), apart from the drivers
/// so that a configuration can hold them without the drivers' headers.
#pragma once

#include <atomic>
#include <string>

namespace hf {

/// Stopping tolerances and safeguards of a driver run.
struct DriverOptions {
  /// NLopt: stop when a step changes f by less than ftol_rel |f| (0 = off).
  double ftol_rel = 1e-10;
  /// NLopt: stop when a step changes f by less than ftol_abs (0 = off).
  double ftol_abs = 0.0;
  /// NLopt: stop when every scaled variable moves by less than xtol_rel (max(|z_k|, 1)): applied as
  /// relative and as absolute tolerance on z, which is O(1) (0 = off).
  double xtol_rel = 1e-8;
  /// COBYLA, BOBYQA: first step in the scaled variables z (a fraction of the bound range, or of
  /// the typical magnitude). NLopt's own default shrinks to 0.75 x the distance to a bound when the
  /// start lies near one: measured, COBYLA fails on HS71 from starts 1e-7 off its bounds with it.
  /// 0 < initial_step <= 0.5 (BOBYQA needs 2 steps within the range).
  double initial_step = 0.1;
  /// Largest number of objective calls (NLopt maxeval; for Ipopt, distinct points, checked once
  /// per iteration). > 0.
  int max_evaluations = 2000;
  /// Ipopt max_iter (NLopt has no iteration limit). > 0.
  int max_iterations = 3000;
  /// Ipopt's tolerance on its scaled NLP error (option `tol`). > 0.
  double ipopt_tol = 1e-10;
  /// Feasibility tolerance of hydroflex's final check and of the best-feasible-point record
  /// (absolute, on g_i, |h_j| and the bounds in original units; the problem scales its constraints
  /// to O(1)). > 0.
  double constraint_tolerance = 1e-6;
  /// NLopt's per-constraint tol: which points NLopt counts as feasible (its best-point bookkeeping,
  /// and SLSQP's stopping tests, which wait for a point feasible to tol). >= 0; 0 = automatic:
  /// 1e-8 for SLSQP and COBYLA (1e-6 lets SLSQP stop early, measured |dx| 1e-5 instead of 1e-8 on
  /// HS71; 1e-10 makes it end ROUNDOFF_LIMITED at the same, accurate point), 1e-6 for MMA and CCSAQ
  /// (CCSA ends ~1e-6 outside active constraints: with 1e-8 MMA did not stop on HS71 within 2000
  /// evaluations; with 1e-5 CCSAQ stopped 4e-6 from f*).
  double nlopt_constraint_tol = 0.0;
  /// Ipopt's constr_viol_tol and acceptable_constr_viol_tol: a convergence target, tighter than
  /// constraint_tolerance so that Ipopt stopping at the edge of its own tolerance still passes the
  /// final check. > 0.
  double ipopt_constr_viol_tol = 1e-8;
  /// Stop after this many failed evaluations in a row. >= 1.
  int max_consecutive_failures = 20;
  /// Let the library print its iteration log (Ipopt print_level 5; NLopt prints nothing).
  bool verbose = false;
  /// Set (e.g. by a SIGINT handler) to stop the run cleanly: the evaluation under way finishes, the
  /// next one is refused and the run ends with kInterrupted. Not owned; null = never.
  const std::atomic<bool>* interrupt = nullptr;

  /// False with the field, its value and the violated range in `why`.
  bool Validate(std::string* why) const;
};

}  // namespace hf

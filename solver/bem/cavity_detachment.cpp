// The detachment of the sheet cavity: at the leading edge, or found by a search of the
// smooth-detachment conditions around the fixed-detachment solve (CavitySolver::SolveAt,
// cavity_solver.cpp), with its restart from the wetted low-pressure runs. docs/theory.md 4.4.
//
// Smooth detachment (Villat-Brillouin; in the discrete form of Young & Kinnas 2001 and PROPCAV): the
// free streamline leaves the surface tangentially, so (a) the cavity thickness just aft of the
// detachment is not negative (else the cavity surface would cut into the blade: the detachment
// belongs further aft), and (b) the pressure on the wetted surface just ahead of the detachment is
// not below the vapour pressure (else the cavity would start further forward). Per side, the search
// starts at the first panel from the LE where the wetted -C_p >= sigma, and after each solve moves
// the detachment aft past the leading run of negative thickness (a; one panel aft where the cavity
// vanished, closing with h < 0 however short, while the wetted pressure there is still below
// vapour pressure), or one panel forward where (b) fails by more than detachment_tolerance x sigma. A side that would return to a detachment it has already had stays at the aft one of
// the two and is frozen there (the discrete conditions can leave no panel edge meeting both).
#include <algorithm>
#include <set>

#include "solver/bem/cavity_sides.hpp"
#include "solver/bem/cavity_solver.hpp"

namespace hf {

namespace {

/// Edges past the detachment where the cavity thickness first recovers from a leading negative run
/// (below -0.1 % of the largest thickness: a detachment a panel too far forward leaves a dip of a
/// few percent; the round-off dip after an LE detachment is below 1e-5), 0 if none.
int NegativeLeadingRun(const CavityStripResult& r) {
  const std::size_t n = r.thickness.size();
  if (n < 3) return 0;
  // the last value is the closure residual h_end, not a thickness of the cavity
  const auto top = std::max_element(r.thickness.begin(), r.thickness.end() - 1);
  const double limit = -1e-3 * std::max(*top, 0.0);
  int last = 0;
  for (auto it = r.thickness.begin() + 1; it < top; ++it)
    if (*it < limit) last = static_cast<int>(it - r.thickness.begin());
  return last;
}

}  // namespace

Status CavitySolver::Solve(const std::vector<Vec3>& v_in, double v_ref, const Eigen::VectorXd& sigma_wet,
                           const Eigen::VectorXd& phi_explicit, const CavityKuttaSolution& wetted,
                           const Eigen::VectorXd& wetted_cp, const CavityOptions& o, CavitatingFlow* out) {
  const CavitySurface& surf = host_->cavity_surface();
  const int ns = 2 * static_cast<int>(surf.rings.size());
  std::vector<int> offset(ns, std::max(0, o.detachment_offset));
  // The fixed-detachment solve from the extended first lengths (first_length_factor), and where
  // that does not end ok, once more from the wetted low-pressure runs themselves: the extended
  // start saves iterations on most points, but near the longest partial cavities it can lead the
  // iteration to a planform it cannot close. The iterations of both attempts are counted.
  // Inside the search every pass after the first starts from the cavity ends of the pass before
  // (warm), and where that does not end ok, from the plain start.
  std::vector<double> warm;
  auto solve_at = [&](const std::vector<int>& off) {
    Status st = SolveAt(v_in, v_ref, sigma_wet, phi_explicit, wetted, wetted_cp, o, off, warm, out);
    if (st.code == StatusCode::kNotConverged && !warm.empty()) {
      CavitatingFlow cold;
      const int it = out->iterations, solves = out->planform_solves;
      const Status again = SolveAt(v_in, v_ref, sigma_wet, phi_explicit, wetted, wetted_cp, o, off, {}, &cold);
      cold.iterations += it;
      cold.planform_solves += solves;
      *out = std::move(cold);
      st = again;
    }
    if (st.code != StatusCode::kNotConverged || o.first_length_factor == 1.0 || o.initial_length > 0) return st;
    CavityOptions plain = o;
    plain.first_length_factor = 1.0;
    CavitatingFlow retry;
    const Status again = SolveAt(v_in, v_ref, sigma_wet, phi_explicit, wetted, wetted_cp, plain, off, {}, &retry);
    retry.iterations += out->iterations;
    retry.planform_solves += out->planform_solves;
    if (again.ok()) {
      *out = std::move(retry);
      return again;
    }
    return st;
  };
  if (o.detachment != CavityDetachment::kSearch || wetted_cp.size() != host_->size()) {
    const Status st = solve_at(offset);
    out->detachment_passes = 1;
    return st;
  }
  // Start: the first panel of each side (from the first three quarters) where the wetted flow is below the
  // vapour pressure.
  const std::vector<SideGeometry> le_sides = BuildSides(surf, std::vector<int>(ns, 0));
  std::vector<int> limit(ns);
  for (int s = 0; s < ns; ++s) {
    const SideGeometry& g = le_sides[s];
    // the detachment stays in the first three quarters of the side (half was too short on the
    // skewed DTMB 4382 at sigma_n 0.8: a strip near r/R 0.9 needed its detachment at 55 % chord)
    limit[s] = 3 * static_cast<int>(g.panel.size()) / 4;
    for (int i = offset[s]; i < limit[s]; ++i)
      if (-wetted_cp[g.panel[i]] >= o.sigma - o.inception_margin) {
        offset[s] = i;
        break;
      }
  }
  std::vector<std::set<int>> tried(ns);
  std::vector<bool> frozen(ns, false);
  Status st;
  int passes = 0;
  for (;;) {
    for (int s = 0; s < ns; ++s) tried[s].insert(offset[s]);
    st = solve_at(offset);
    ++passes;
    if ((!st.ok() && st.code != StatusCode::kNotConverged) || passes >= o.max_detachment_passes) break;
    warm.assign(ns, 0.0);
    for (int s = 0; s < ns; ++s)
      if (out->strips[s].active) warm[s] = out->strips[s].detachment + out->strips[s].length;
    const std::vector<SideGeometry> sides = BuildSides(surf, offset);
    bool changed = false;
    for (int s = 0; s < ns; ++s) {
      const CavityStripResult& r = out->strips[s];
      if (frozen[s] || !(r.active || r.vanished)) continue;
      int target = offset[s];
      if (r.vanished) {
        // (a) in the limit: the cavity closed with h < 0 however short; one panel aft while the
        // wetted pressure there is still below vapour pressure.
        const int next = offset[s] + 1;
        if (next >= limit[s] || -wetted_cp[le_sides[s].panel[next]] < o.sigma - o.inception_margin) continue;
        target = next;
      } else if (const int run = NegativeLeadingRun(r); run > 0) {
        target = offset[s] + run;  // (a): aft, past the negative run
      } else if (offset[s] > 0 && -out->cp[sides[s].up[0]] > o.sigma * (1 + o.detachment_tolerance)) {
        target = offset[s] - 1;    // (b): one panel forward
      }
      if (target == offset[s] || target >= limit[s]) continue;
      if (tried[s].count(target)) {
        frozen[s] = true;
        if (target < offset[s]) continue;  // stay at the aft one
      }
      offset[s] = target;
      changed = true;
    }
    if (!changed) break;
  }
  out->detachment_passes = passes;
  return st;
}

}  // namespace hf

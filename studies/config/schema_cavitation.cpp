// The schema's keys of the sheet-cavitation analyses (schema_builder.hpp): cavitation.*, the sweep
// and the options of the cavity solver (analyses cavitation and foil_cavitation), and foil.*, the
// 2-D section of analysis foil_cavitation. Ranges as in the rationale table of schema.cpp; the foil
// section's own:
//
//   key                    range          real span                                         margin
//   thickness_ratio t0/c   (0, 0.3]       0.02-0.2 for hydrofoil and propeller sections       1.5
//                                         (thin-foil limit down to 1e-4 stands for the flat plate)
//   camber_ratio f0/c      [0, 0.1]       f0/c <= 0.05 (propeller sections, cambered foils)   2
//   angle_of_attack_deg    (-15, 15)      sheet-cavitation tests at |alpha| <= 8 deg; the
//                                         potential flow means nothing near stall beyond that
//   panels_per_side        [8, 2000]      50-800 (grid studies of docs/validation.md L3);
//                                         2000: 4000 unknowns, a dense LU of about 10 s
#include <algorithm>

#include "parametrization/geometry/section.hpp"
#include "studies/config/schema_builder.hpp"

namespace hf::config_detail {

/// The accessor of a RunConfig field for K::Field: F(cavitation.options.back).
#define F(member) [](auto& c) -> auto& { return c.member; }

std::vector<KeySpec> CavitationKeys() {
  using T = KeyType;
  // The 2-D panel method's Morino Kutta condition needs a sharp TE, its cavity a closed LE: every
  // thickness form but the rectangular plate (open at both edges).
  std::vector<std::string> sharp = EnumNames<ThicknessForm>();
  sharp.erase(std::remove(sharp.begin(), sharp.end(), ToName(ThicknessForm::kRectangular)), sharp.end());
  return {
      // --- sheet cavitation (solver/bem/cavity_solver.hpp) ------------------------------------------
      K("cavitation.sigma_values", T::kDoubleList,
        "cavitation numbers of the sweep, solved in this order: sigma_n = (p0 - p_v)/(rho n^2 D^2 / 2) at flow.advance_ratio"
        " (analysis cavitation), sigma = (p_inf - p_v)/(rho U^2 / 2) (foil_cavitation)")
          .Units("-").Min(Excl(0)).Max(Incl(kMaxCavitationNumber)).Field(F(cavitation.sigma_values)),
      K("cavitation.back", T::kBool, "sheet cavities on the back (suction side), from the LE").Field(F(cavitation.options.back)),
      K("cavitation.face", T::kBool, "sheet cavities on the face (pressure side), from the LE").Field(F(cavitation.options.face)),
      K("cavitation.length_method", T::kEnum, "cavity length per strip: per-strip secant or Newton on all strips together")
          .Field(F(cavitation.options.length_method)),
      K("cavitation.max_iterations", T::kInt, "planform iterations before the point is not_converged").Units("-")
          .Min(Incl(1)).Max(Incl(200)).Field(F(cavitation.options.max_iterations)),
      K("cavitation.tolerance", T::kDouble, "closure: max |h_end| / (LE-to-TE arclength) over the strips")
          .Units("-").Min(Excl(0)).Max(Incl(0.1)).Field(F(cavitation.options.tolerance)),
      K("cavitation.max_step", T::kDouble, "largest change of a cavity length per iteration / LE-to-TE arclength")
          .Units("-").Min(Excl(0)).Max(Incl(1)).Field(F(cavitation.options.max_step)),
      K("cavitation.first_step", T::kDouble, "first length step where the closure does not yet fall with the length / arclength")
          .Units("-").Min(Excl(0)).Max(Incl(0.5)).Field(F(cavitation.options.first_step)),
      K("cavitation.edge_tolerance", T::kDouble, "a cavity end held on a panel edge is accepted at |h_end|/s below this").Units("-")
          .Min(Excl(0)).Max(Incl(0.1)).Field(F(cavitation.options.edge_tolerance)),
      K("cavitation.cross_flow", T::kBool, "lagged cross-flow in the dynamic and kinematic conditions").Field(F(cavitation.options.cross_flow)),
      K("cavitation.detachment", T::kEnum,
        "where the cavity detaches on every strip and side: at the LE, or found by the smooth-detachment (Villat-Brillouin) search")
          .Field(F(cavitation.options.detachment)),
      K("cavitation.detachment_tolerance", T::kDouble,
        "search: a detachment moves forward only where the wetted panel ahead is below vapour pressure by more than this x sigma")
          .Units("-").Min(Incl(0)).Max(Incl(0.5)).Field(F(cavitation.options.detachment_tolerance)),
      K("cavitation.supercavitation", T::kBool,
        "a cavity reaching the TE continues over the wake and closes there (off: it stops at the TE, not_converged)")
          .Field(F(cavitation.options.supercavitation)),
      K("cavitation.tip_strips", T::kBool,
        "cavities also on the tip strips whose grid lines are nearly parallel (|cos| > 0.95), without the cross-flow terms there; off: they stay wetted")
          .Field(F(cavitation.options.tip_strips)),
      K("cavitation.wake_extent", T::kDouble, "how far behind the TE a supercavity may close, in chords of its strip")
          .Units("-").Min(Incl(0.25)).Max(Incl(20)).Field(F(cavitation.wake_extent)),
      // --- 2-D section (analysis foil_cavitation; solver/bem/foil2d.hpp) ----------------------------
      K("foil.thickness_form", T::kEnum, "foil_cavitation: thickness form of the 2-D section of unit chord (closed LE and TE)")
          .Allowed(sharp).Field(F(foil_section.thickness_form)).Req(),
      K("foil.meanline", T::kEnum, "foil_cavitation: mean line of the section (none: symmetric)")
          .Field(F(foil_section.meanline)),
      K("foil.thickness_ratio", T::kDouble, "foil_cavitation: maximum thickness t0/c (normal to the mean line)")
          .Units("-").Min(Excl(0)).Max(Incl(0.3)).Field(F(foil_section.thickness_ratio)).Req(),
      K("foil.camber_ratio", T::kDouble, "foil_cavitation: maximum camber f0/c (> 0 needs a mean line other than none)")
          .Units("-").Min(Incl(0)).Max(Incl(0.1)).Field(F(foil_section.camber_ratio)),
      K("foil.angle_of_attack_deg", T::kDouble,
        "foil_cavitation: angle of the stream to the nose-tail line, positive when the stream meets the face (the back is then the suction side)")
          .Units("deg").Min(Excl(-15)).Max(Excl(15)).Field(F(foil_section.angle_of_attack_deg)).Req(),
      K("foil.panels_per_side", T::kInt, "foil_cavitation: cosine-spaced flat panels on each side (2 x this unknowns, one dense LU)")
          .Units("-").Min(Incl(8)).Max(Incl(2000)).Field(F(foil_section.panels_per_side)),
  };
}
#undef F

}  // namespace hf::config_detail

// Wet modes (Young (2007) eq. 48; solver/coupling/wet_modes.hpp) of the two coupled validation cases:
// - docs/validation.md C1: the cantilever elliptic hydrofoil of S3 (studies/cases/elliptic_hydrofoil_modes.yaml)
//   in still water, root plane a rigid wall, lumped (paper eq. 43) and consistent added mass, against
//   the strip-theory beam values of paper eq. 52 (2-D added mass pi rho a^2 per unit span);
// - docs/validation.md C3: the DTMB 4119 blade (studies/cases/dtmb4119_hydroelastic.yaml) through the full
//   steady hydroelastic pipeline (EvaluatePropeller with the hydroelastic stages): wet/dry ratios, the deformed-blade
//   iteration, load and added-mass conservation; and the soft (15 GPa) blade of C4 for the trends.
// Every assertion names its reference and tolerance; all numbers are printed with "[C1]" / "[C3]".
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "parametrization/core/timing.hpp"
#include "parametrization/geometry/blade_geometry.hpp"
#include "parametrization/meshing/panel_mesh.hpp"
#include "parametrization/meshing/solid_mesh.hpp"
#include "solver/coupling/hydro_matrices.hpp"
#include "solver/coupling/load_transfer.hpp"
#include "solver/coupling/added_mass.hpp"
#include "solver/coupling/propeller_evaluation.hpp"
#include "solver/coupling/wet_modes.hpp"
#include "solver/fem/assembler.hpp"
#include "solver/fem/material.hpp"
#include "solver/fem/modal.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/verification/fem/fem_cases.hpp"  // test::EllipticHydrofoil (S3 / C1 foil)

namespace hf {
namespace {

// ------------------------------------------------------------------------------------------------
// C1: elliptic hydrofoil in water
// ------------------------------------------------------------------------------------------------

// Paper eq. 52 (beam with the 2-D added mass pi rho a^2): wet bending modes 1 and 2 [Hz], and the
// wet/dry ratio 0.350 (docs/validation.md C1: frequencies within 5 %, ratio within 0.03).
constexpr double kEq52[2] = {6.21, 38.92};
constexpr double kEq52Ratio = 0.350;
constexpr double kRhoWater = 1000.0;

/// Dry, lumped-wet and (optionally) consistent-wet modes of the foil on an nc x mr panel grid.
struct FoilWet {
  int nc = 0, mr = 0;
  bool root_wall = true;
  int dofs = 0;
  ModalResult dry;              ///< max(num_modes, basis) dry modes
  ModalResult wet;              ///< lumped added mass
  ReducedWetModes consistent;   ///< empty unless basis > 0
  LumpedHydro lumped;
  Eigen::Vector3d consistent_total = Eigen::Vector3d::Zero();  ///< r_d^T M^h r_d by AddedMassTimes
  std::vector<ModeType> dry_type, wet_type;
  std::vector<int> wet_of_dry;   ///< MAC pairing: wet mode of dry mode k
  std::vector<double> pair_mac;
  std::vector<int> cons_of_dry;  ///< MAC pairing: consistent mode of (the wet mode of) dry mode k
  std::vector<double> cons_mac;
  double seconds = 0;
  double f_wet(int k) const { return wet.frequencies_hz[wet_of_dry[k]]; }
  double f_cons(int k) const { return consistent.frequencies_hz[cons_of_dry[k]]; }
  double ratio(int k) const { return f_wet(k) / dry.frequencies_hz[k]; }
};

FoilWet SolveFoil(int nc, int mr, bool root_wall, int basis, int num_modes = 6) {
  const auto t0 = std::chrono::steady_clock::now();
  FoilWet r;
  r.nc = nc;
  r.mr = mr;
  r.root_wall = root_wall;
  const FoilSurface surface(test::EllipticHydrofoil());
  MeshOptions o;  // the case's mesh keys: cosine chordwise, uniform spanwise, root cap, hex20r x 1
  o.chordwise_panels = nc;
  o.spanwise_panels = mr;
  o.root_cap = true;  // FoilAddedMass drops it when the root is a wall
  o.wake.enabled = false;
  o.fe_element = FeElement::kHex20R;
  o.fe_layers = 1;
  o.Validate();
  const PanelMesh panels = BuildPanelMesh(surface, o);
  const SolidMesh solid = BuildSolidMesh(surface, panels, o);
  const IsotropicMaterial mat(72e9, 0.3, 2800);  // docs/validation.md S3: E [Pa], nu, rho_s [kg/m^3]
  const Assembler as(solid, mat);
  const SparseMatrix K = as.Stiffness(), M = as.Mass();
  r.dofs = as.dofs().num_free();
  ModalOptions mo;
  mo.num_modes = std::max(num_modes, basis);
  r.dry = SolveModal(K, M, mo);
  EXPECT_TRUE(r.dry.status.ok()) << r.dry.status.message;
  HydroelasticMatrices h;
  const Status st = FoilAddedMass(panels, solid, kRhoWater, root_wall, &h);
  EXPECT_TRUE(st.ok()) << st.message;
  if (!st.ok() || !r.dry.status.ok()) return r;
  r.lumped = LumpHydroMatrices(h);
  for (int d = 0; d < 3; ++d) {
    Eigen::VectorXd rd = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(solid.nodes.size()));
    for (Eigen::Index a = 0; a < rd.size() / 3; ++a) rd[3 * a + d] = 1.0;
    r.consistent_total[d] = rd.dot(AddedMassTimes(h, rd));
  }
  mo.num_modes = num_modes;
  r.wet = SolveWetModesLumped(K, M, as.dofs(), r.lumped.added_mass.values, mo);
  EXPECT_TRUE(r.wet.status.ok()) << r.wet.status.message;
  if (basis > 0) {
    r.consistent = SolveWetModesConsistent(K, M, as.dofs(), h, r.dry.modes, num_modes);
    EXPECT_TRUE(r.consistent.status.ok()) << r.consistent.status.message;
  }
  if (!r.wet.status.ok()) return r;
  // Foil frame: span +y, thickness +z (as the S3 test).
  auto type = [&](const Eigen::VectorXd& mode) {
    return ClassifyMode(solid, as.dofs().Expand(mode), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  };
  const Eigen::MatrixXd mac = Mac(r.dry.modes, r.wet.modes);
  Eigen::MatrixXd mac_cons;
  if (r.consistent.status.ok() && r.consistent.modes.cols() > 0) mac_cons = Mac(r.wet.modes, r.consistent.modes);
  for (int k = 0; k < num_modes; ++k) {
    r.dry_type.push_back(type(r.dry.modes.col(k)));
    r.wet_type.push_back(type(r.wet.modes.col(k)));
    Eigen::Index best = 0;
    r.pair_mac.push_back(mac.row(k).maxCoeff(&best));
    r.wet_of_dry.push_back(static_cast<int>(best));
    if (mac_cons.size()) {
      Eigen::Index bc = 0;
      r.cons_mac.push_back(mac_cons.row(best).maxCoeff(&bc));
      r.cons_of_dry.push_back(static_cast<int>(bc));
    }
  }
  r.seconds = Seconds(t0);
  return r;
}

/// The case mesh (chordwise_panels 40, spanwise_panels 20), root wall, consistent basis 30; computed
/// once per process.
const FoilWet& Case4020() {
  static const FoilWet r = SolveFoil(40, 20, true, 30);
  return r;
}

void PrintFoil(const FoilWet& r) {
  std::printf("[C1] %dx%d panels, %s, %d DOFs (%.2f s): dry / lumped wet (MAC) / wet-over-dry\n", r.nc, r.mr,
              r.root_wall ? "root wall" : "free root (root cap wetted)", r.dofs, r.seconds);
  for (std::size_t k = 0; k < r.wet_of_dry.size(); ++k) {
    const int kk = static_cast<int>(k);
    std::printf("[C1]   mode %zu: dry %9.4f Hz (%s) | wet %9.4f Hz (wet mode %d, %s, MAC %.4f) | ratio %.4f", k + 1,
                r.dry.frequencies_hz[kk], ToString(r.dry_type[k]).c_str(), r.f_wet(kk), r.wet_of_dry[k] + 1,
                ToString(r.wet_type[r.wet_of_dry[k]]).c_str(), r.pair_mac[k], r.ratio(kk));
    if (k < r.cons_of_dry.size())
      std::printf(" | consistent %9.4f Hz (mode %d, MAC %.4f)", r.f_cons(kk), r.cons_of_dry[k] + 1, r.cons_mac[k]);
    std::printf("\n");
  }
  const Eigen::Vector3d& m = r.lumped.added_mass.total;
  std::printf("[C1]   added mass totals (x, y, z) %.5f %.5f %.5f kg, negative entries removed %d, asymmetry S C %.3e\n",
              m[0], m[1], m[2], r.lumped.added_mass.negative_entries, r.lumped.asymmetry);
}

TEST(WetModesC1, EllipticHydrofoilInWaterVsEq52) {
  const FoilWet& r = Case4020();
  ASSERT_TRUE(r.wet.status.ok()) << r.wet.status.message;
  ASSERT_TRUE(r.consistent.status.ok()) << r.consistent.status.message;
  ASSERT_GE(r.wet_of_dry.size(), 2u);
  PrintFoil(r);
  for (int k = 0; k < 2; ++k) {
    // Modes 1 and 2 of the clamped foil are bending 1 and bending 2 in air (docs/validation.md S3) and in
    // water: label by ClassifyMode, dry and paired wet mode.
    EXPECT_EQ(r.dry_type[k], ModeType::kBending) << "dry mode " << k + 1;
    EXPECT_EQ(r.wet_type[r.wet_of_dry[k]], ModeType::kBending) << "wet mode paired with dry mode " << k + 1;
    // Pairing: the wet bending mode k is the k-th wet mode and keeps its shape (MAC > 0.95; the
    // added mass is nearly proportional to the bending mass distribution).
    EXPECT_EQ(r.wet_of_dry[k], k);
    EXPECT_GT(r.pair_mac[k], 0.95) << "mode " << k + 1;
    // Physics: water adds mass, the frequencies fall (wet < dry, strictly).
    EXPECT_LT(r.f_wet(k), r.dry.frequencies_hz[k]) << "mode " << k + 1;
    // C1 target: wet/dry ratio within 0.03 of eq. 52's 0.350 (measured 0.3621 / 0.3601).
    EXPECT_NEAR(r.ratio(k), kEq52Ratio, 0.03) << "mode " << k + 1;
  }
  const double f1 = r.f_wet(0), f2 = r.f_wet(1);
  ASSERT_GE(r.cons_of_dry.size(), 2u);
  const double c1 = r.f_cons(0), c2 = r.f_cons(1);
  std::printf("[C1] bending 1: dry %.4f Hz, lumped wet %.4f Hz (eq. 52 %.2f Hz, %+.2f %%), consistent %.4f Hz "
              "(lumped %+.2f %% vs consistent)\n",
              r.dry.frequencies_hz[0], f1, kEq52[0], 100 * (f1 / kEq52[0] - 1), c1, 100 * (f1 / c1 - 1));
  std::printf("[C1] bending 2: dry %.4f Hz, lumped wet %.4f Hz (eq. 52 %.2f Hz, %+.2f %%), consistent %.4f Hz "
              "(lumped %+.2f %% vs consistent)\n",
              r.dry.frequencies_hz[1], f2, kEq52[1], 100 * (f2 / kEq52[1] - 1), c2, 100 * (f2 / c2 - 1));
  std::printf("[C1] wet/dry: lumped %.4f %.4f (eq. 52 %.3f), consistent %.4f %.4f; consistent basis %d, M_r "
              "conditioning %.3e\n",
              r.ratio(0), r.ratio(1), kEq52Ratio, c1 / r.dry.frequencies_hz[0], c2 / r.dry.frequencies_hz[1],
              r.consistent.basis, r.consistent.mass_conditioning);
  // C1 target: bending mode 2 (lumped) within 5 % of eq. 52's 38.92 Hz (measured 40.59 Hz, +4.3 %).
  EXPECT_NEAR(f2 / kEq52[1], 1.0, 0.05);
  // C1 target 5 % not met: measured +5.3 % (docs/validation.md, known gaps); guard against regression.
  // (KnownMissMode1: bending mode 1 lumped vs eq. 52's 6.21 Hz; measured 6.539 Hz.)
  EXPECT_NEAR(f1 / kEq52[0], 1.0, 0.06) << "KnownMissMode1 regression guard";
  // Lumped vs consistent (reported above): for the heave-dominated bending mode 1 the consistent
  // added mass gives the higher frequency (measured 6.881 vs 6.539 Hz, the same 6.8811 Hz with 10, 30
  // or 100 dry modes in the basis: the gap is the lumping error, not basis truncation). Both lie
  // above eq. 52 because its strip-theory 2-D added mass overestimates the 3-D one (tip relief, see
  // HeaveAddedMassIsConservedAndBelowStripTheory). Reference: the measured ordering; tolerance: strict.
  EXPECT_GT(c1, f1);
  // Consistent wet frequencies are below the dry ones too (Rayleigh-Ritz in the dry basis, M^h_s > 0).
  EXPECT_LT(c1, r.dry.frequencies_hz[0]);
  EXPECT_LT(c2, r.dry.frequencies_hz[1]);
}

TEST(WetModesC1, HeaveAddedMassIsConservedAndBelowStripTheory) {
  const FoilWet& r = Case4020();
  ASSERT_TRUE(r.wet.status.ok()) << r.wet.status.message;
  const double a = 0.5 * 0.125, span = 0.5;
  const double strip = kPi * kRhoWater * a * a * span;  // 2-D added mass pi rho a^2 times the span = 6.136 kg
  const LumpedVector& m = r.lumped.added_mass;
  const Eigen::Vector3d lumped_sum = m.LumpedTotals();
  std::printf("[C1] heave (z) added mass: total r^T M^h r %.6f kg (AddedMassTimes %.6f kg), lumped sum %.6f kg; "
              "strip theory pi rho a^2 L %.4f kg (ratio %.4f)\n",
              m.total[2], r.consistent_total[2], lumped_sum[2], strip, m.total[2] / strip);
  // Lumping (paper eq. 43) conserves the total of each direction: the lumped entries sum to the
  // consistent r_z^T M^h r_z (reference: the same total from the dense product AddedMassTimes);
  // tolerance 1e-12 relative (round-off).
  EXPECT_NEAR(lumped_sum[2] / m.total[2], 1.0, 1e-12);
  EXPECT_NEAR(r.consistent_total[2] / m.total[2], 1.0, 1e-12);
  EXPECT_FALSE(m.zeroed[2]);
  // 3-D tip relief: below the strip-theory value (which assumes 2-D flow up to the tip) and above
  // 0.85 of it (measured 5.82 kg = 0.949 at 60x30).
  EXPECT_LT(m.total[2], strip);
  EXPECT_GT(m.total[2], 0.85 * strip);
}

TEST(WetModesC1, LumpedWetFrequencyConvergesUnderRefinement) {
  // Lumped wet bending-1 frequency on 20x10, 40x20 (the case) and 60x30 panels (lead: 6.456, 6.539,
  // 6.545 Hz).
  const FoilWet coarse = SolveFoil(20, 10, true, 0, 2);
  const FoilWet& mid = Case4020();
  const FoilWet fine = SolveFoil(60, 30, true, 0, 2);
  const std::vector<const FoilWet*> series = {&coarse, &mid, &fine};
  for (const FoilWet* r : series) {
    ASSERT_TRUE(r->wet.status.ok()) << r->wet.status.message;
    std::printf("[C1] refinement %2dx%2d (%6d DOFs, %.2f s): dry %.4f Hz, lumped wet %.4f Hz, ratio %.4f, added mass "
                "z %.4f kg\n",
                r->nc, r->mr, r->dofs, r->seconds, r->dry.frequencies_hz[0], r->f_wet(0), r->ratio(0),
                r->lumped.added_mass.total[2]);
    EXPECT_EQ(r->wet_type[r->wet_of_dry[0]], ModeType::kBending);
  }
  const double d1 = fine.f_wet(0) / mid.f_wet(0) - 1, d0 = mid.f_wet(0) / coarse.f_wet(0) - 1;
  std::printf("[C1] refinement change: 20x10 -> 40x20 %+.3f %%, 40x20 -> 60x30 %+.3f %%\n", 100 * d0, 100 * d1);
  // Convergence: the two finest meshes agree to 2 % (measured +0.09 %), and the change shrinks.
  EXPECT_LT(std::abs(d1), 0.02);
  EXPECT_LT(std::abs(d1), std::abs(d0));
}

TEST(WetModesC1, FreeRootHasLessAddedMassThanWall) {
  // Without the wall (root cap wetted, flow around the root) the fluid escapes round the root: less
  // added mass, higher wet frequency. Reference: the wall case; tolerance: strict inequality.
  const FoilWet& wall = Case4020();
  const FoilWet free_root = SolveFoil(40, 20, false, 0, 2);
  ASSERT_TRUE(wall.wet.status.ok()) << wall.wet.status.message;
  ASSERT_TRUE(free_root.wet.status.ok()) << free_root.wet.status.message;
  std::printf("[C1] bending 1 lumped wet: wall %.4f Hz (added mass z %.4f kg), free root %.4f Hz (%.4f kg); "
              "free/wall %.4f (%.2f s)\n",
              wall.f_wet(0), wall.lumped.added_mass.total[2], free_root.f_wet(0), free_root.lumped.added_mass.total[2],
              free_root.f_wet(0) / wall.f_wet(0), free_root.seconds);
  EXPECT_GT(free_root.f_wet(0), wall.f_wet(0));
  EXPECT_LT(free_root.lumped.added_mass.total[2], wall.lumped.added_mass.total[2]);
  // Still conserved without the wall (paper eq. 43; round-off).
  EXPECT_NEAR(free_root.lumped.added_mass.LumpedTotals()[2] / free_root.lumped.added_mass.total[2], 1.0, 1e-12);
}

// ------------------------------------------------------------------------------------------------
// C3: DTMB 4119 hydroelastic
// ------------------------------------------------------------------------------------------------

struct PropellerMeshes {
  std::unique_ptr<PropellerSurface> surface;
  PanelMesh panels;
  SolidMesh solid;
};

/// dtmb4119_hydroelastic.yaml's mesh: 40 x 20 panels, half-cosine spanwise (tip), hub, no root cap,
/// geometric wake of 3 revolutions in 6 deg panels, hex20r x 1.
const PropellerMeshes& Dtmb4119Meshes() {
  static const PropellerMeshes m = [] {
    PropellerMeshes r;
    r.surface = std::make_unique<PropellerSurface>(test::Dtmb4119());
    MeshOptions o;
    o.chordwise_panels = 40;
    o.spanwise_panels = 20;
    o.spanwise_spacing = Spacing::kHalfCosineTip;
    o.root_cap = false;
    o.hub.enabled = true;
    o.wake.enabled = true;
    o.wake.revolutions = 3.0;
    o.wake.panel_angle_deg = 6.0;
    o.fe_element = FeElement::kHex20R;
    o.fe_layers = 1;
    o.Validate();
    r.panels = BuildPanelMesh(*r.surface, o);
    r.solid = BuildSolidMesh(*r.surface, r.panels, o);
    return r;
  }();
  return m;
}

struct PropellerRun {
  PropellerEvaluation r;
  std::vector<int> wet_of_dry;
  std::vector<double> pair_mac;
  std::vector<ModeType> dry_type;
  std::vector<int> cons_of_dry;  ///< consistent mode paired (MAC) with the wet mode of dry mode k
  std::vector<double> cons_mac;
  double seconds = 0;
  double f_wet(int k) const { return r.wet.frequencies_hz[wet_of_dry[k]]; }
  double ratio(int k) const { return f_wet(k) / r.dry.frequencies_hz[k]; }
  double kt_change() const { return r.deformed.kt / r.rigid.kt - 1; }
};

PropellerRun RunDtmb4119(double youngs_modulus, int consistent_basis) {
  const auto t0 = std::chrono::steady_clock::now();
  const PropellerMeshes& m = Dtmb4119Meshes();
  const IsotropicMaterial mat(youngs_modulus, 0.33, 2800);  // model-scale aluminium (Young 2007, sect. 5)
  PropellerEvaluationOptions o;                             // the case file's values
  o.stages.deformed_iteration = true;
  o.stages.dry_modes = true;
  o.stages.wet_modes = true;
  o.measure_pitch = true;
  o.advance_ratio = 0.833;
  o.rpm = 1050;
  o.diameter = 0.3048;
  o.bem.kutta = KuttaCondition::kPressure;
  o.bem.friction_coefficient = 0.004;
  o.bem.rho = kRhoWater;
  o.modal.num_modes = 6;
  o.stages.consistent_basis = consistent_basis;
  o.iteration.kt_tolerance = 1e-5;
  PropellerRun run;
  run.r = EvaluatePropeller(m.panels, m.solid, mat, o);
  run.seconds = Seconds(t0);
  if (!run.r.status.ok() || run.r.wet.modes.cols() == 0) return run;
  const Eigen::MatrixXd mac = Mac(run.r.dry.modes, run.r.wet.modes);
  // Blade axes as the CLI labels them: span +y, thickness = area-weighted normal of the back.
  Eigen::Vector3d thick = Eigen::Vector3d::Zero();
  for (const Panel& p : m.panels.panels)
    if (p.kind == PanelKind::kBlade && p.blade == 0 && p.side == PanelSide::kBack) thick += p.area * p.normal;
  thick.normalize();
  const DofMap dofs(static_cast<int>(m.solid.nodes.size()), m.solid.clamped_nodes);
  Eigen::MatrixXd mac_cons;
  if (run.r.wet_consistent.modes.cols() > 0) mac_cons = Mac(run.r.wet.modes, run.r.wet_consistent.modes);
  for (Eigen::Index k = 0; k < run.r.dry.modes.cols(); ++k) {
    Eigen::Index best = 0;
    run.pair_mac.push_back(mac.row(k).maxCoeff(&best));
    run.wet_of_dry.push_back(static_cast<int>(best));
    if (mac_cons.size()) {
      Eigen::Index bc = 0;
      run.cons_mac.push_back(mac_cons.row(best).maxCoeff(&bc));
      run.cons_of_dry.push_back(static_cast<int>(bc));
    }
    run.dry_type.push_back(ClassifyMode(m.solid, dofs.Expand(run.r.dry.modes.col(k)), Eigen::Vector3d::UnitY(), thick));
  }
  return run;
}

void PrintPropeller(const char* label, const PropellerRun& p) {
  const PropellerEvaluation& r = p.r;
  std::printf("[C3] %s (%.2f s: BEM %.2f, coupling %.2f, static %.2f, modes %.2f): status %s %s\n", label, p.seconds,
              r.timings.bem, r.timings.hydro_matrices, r.timings.structure, r.timings.modes, r.status.ok() ? "ok" : "NOT ok",
              r.status.message.c_str());
  double max_norm = 0;
  for (Eigen::Index a = 0; a < r.u_full.size() / 3; ++a) max_norm = std::max(max_norm, r.u_full.segment<3>(3 * a).norm());
  std::printf("[C3]   final static displacement: max nodal |u| %.4e m (iterations report max |component|)\n", max_norm);
  for (std::size_t k = 0; k < r.iterations.size(); ++k)
    std::printf("[C3]   iteration %zu: K_T %.6f, K_Q %.6f, max |u| %.4e m, delta K_T %.3e\n", k, r.iterations[k].kt,
                r.iterations[k].kq, r.iterations[k].max_displacement, r.iterations[k].delta_kt);
  std::printf("[C3]   K_T rigid %.6f -> deformed %.6f (%+.4f %%), 10 K_Q %.6f -> %.6f, P/D(0.7R) %.6f -> %.6f\n",
              r.rigid.kt, r.deformed.kt, 100 * p.kt_change(), 10 * r.rigid.kq, 10 * r.deformed.kq,
              r.pitch_rigid.pitch_over_D, r.pitch_deformed.pitch_over_D);
  for (std::size_t k = 0; k < p.wet_of_dry.size(); ++k) {
    const int kk = static_cast<int>(k);
    std::printf("[C3]   mode %zu: dry %9.2f Hz (%s) | lumped wet %9.2f Hz (wet mode %d, MAC %.3f) | wet/dry %.4f", k + 1,
                r.dry.frequencies_hz[kk], ToString(p.dry_type[k]).c_str(), p.f_wet(kk), p.wet_of_dry[k] + 1,
                p.pair_mac[k], p.ratio(kk));
    if (k < p.cons_of_dry.size())
      std::printf(" | consistent %9.2f Hz (mode %d, MAC %.3f; lumped %+.2f %%)", r.wet_consistent.frequencies_hz[p.cons_of_dry[k]],
                  p.cons_of_dry[k] + 1, p.cons_mac[k], 100 * (p.f_wet(kk) / r.wet_consistent.frequencies_hz[p.cons_of_dry[k]] - 1));
    std::printf("\n");
  }
  const Eigen::Vector3d& m = r.lumped.added_mass.total;
  std::printf("[C3]   added mass totals (x, y, z) %.5f %.5f %.5f kg, negative entries removed %d (share %.3e); "
              "hydro force (key blade) %.4f %.4f %.4f N\n",
              m[0], m[1], m[2], r.lumped.added_mass.negative_entries, r.lumped.added_mass.negative_share,
              r.hydro_force[0], r.hydro_force[1], r.hydro_force[2]);
}

TEST(WetModesC3, Dtmb4119AluminiumAndSoftBlade) {
  const PropellerRun alu = RunDtmb4119(75e9, 30);  // docs/validation.md C3: E = 75 GPa
  PrintPropeller("DTMB 4119, E 75 GPa", alu);
  const PropellerEvaluation& r = alu.r;
  ASSERT_TRUE(r.status.ok()) << r.status.message;  // the pipeline and the deformed-blade iteration settle
  ASSERT_EQ(r.dry.frequencies_hz.size(), 6);
  ASSERT_EQ(r.wet.frequencies_hz.size(), 6);
  ASSERT_EQ(r.wet_consistent.frequencies_hz.size(), 6);

  // Wet/dry of each MAC-paired mode in (0.3, 0.8): docs/validation.md C3 asks only to report; the paper
  // reports about 50 % reduction for the similar DTMB 4148 (trend check; lead measured 0.523 for mode 1).
  for (int k = 0; k < 6; ++k) {
    EXPECT_GT(alu.ratio(k), 0.3) << "mode " << k + 1;
    EXPECT_LT(alu.ratio(k), 0.8) << "mode " << k + 1;
  }
  // The pairing of the first two modes is unambiguous (MAC > 0.95; measured 0.996, 0.980). Modes 4-6
  // change shape in water (MAC below 0.5, and dry mode 6's wet partner lies above the 6 computed wet
  // modes): their ratios are indicative only.
  EXPECT_GT(alu.pair_mac[0], 0.95);
  EXPECT_GT(alu.pair_mac[1], 0.95);

  // Deformed-blade iteration converged: the last |Delta K_T| below coupling.kt_tolerance 1e-5.
  ASSERT_GE(r.iterations.size(), 2u);
  EXPECT_LT(r.iterations.back().delta_kt, 1e-5);
  // K_T of the deformed blade: bending under load increases the pitch slightly (measured +0.08 %):
  // reference the rigid K_T; tolerance: the change is positive and below 1 %.
  EXPECT_GT(alu.kt_change(), 0.0);
  EXPECT_LT(alu.kt_change(), 0.01);

  // Load conservation: the resultant of the final hydrodynamic load equals the BEM's panel-force
  // resultant. The BEM solves at n = 10 rev/s internally (SteadyPropellerSolver), so its panel
  // forces scale by (n / 10)^2 with n = 1050 / 60 rev/s. Tolerance 1e-10 relative (round-off).
  const double scale = std::pow(1050.0 / 60.0 / 10.0, 2);
  Vec3 bem = Vec3::Zero();
  std::vector<Vec3> f(r.deformed.flow.panel_force_pressure.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = scale * (r.deformed.flow.panel_force_pressure[i] + r.deformed.flow.panel_force_friction[i]);
    bem += f[i];
  }
  EXPECT_LT((r.hydro_force - bem).norm() / bem.norm(), 1e-10);
  // ... and the nodal loads (face shape-function transfer with moment correction, load_transfer.hpp,
  // the default) sum to it over all nodes; r.hydro_load is that vector on the free DOFs (the root
  // nodes are clamped). Reference: the panel resultant; tolerance 1e-10 relative.
  const PropellerMeshes& m = Dtmb4119Meshes();
  const IsotropicMaterial mat(75e9, 0.33, 2800);
  const Assembler as(m.solid, mat);
  PanelLoadWeights w;
  ASSERT_TRUE(MakePanelLoadWeights(r.hydro.surface, as, &w).ok());
  const Eigen::VectorXd nodal = TransferPanelForces(r.hydro.surface, w, f);
  Vec3 nodal_sum = Vec3::Zero();
  for (Eigen::Index a = 0; a < nodal.size() / 3; ++a) nodal_sum += nodal.segment<3>(3 * a);
  const Eigen::VectorXd free_part = as.dofs().Restrict(nodal);
  Vec3 free_sum = Vec3::Zero();
  const Eigen::VectorXd free_full = as.dofs().Expand(r.hydro_load);
  for (Eigen::Index a = 0; a < free_full.size() / 3; ++a) free_sum += free_full.segment<3>(3 * a);
  std::printf("[C3]   load resultant: BEM panels %.6f %.6f %.6f N, nodal %.6f %.6f %.6f N (rel. diff %.2e), free DOFs "
              "only %.6f %.6f %.6f N (the rest acts on the clamped root nodes)\n",
              bem[0], bem[1], bem[2], nodal_sum[0], nodal_sum[1], nodal_sum[2], (nodal_sum - bem).norm() / bem.norm(),
              free_sum[0], free_sum[1], free_sum[2]);
  EXPECT_LT((nodal_sum - bem).norm() / bem.norm(), 1e-10);
  ASSERT_EQ(free_part.size(), r.hydro_load.size());
  EXPECT_LT((free_part - r.hydro_load).norm() / r.hydro_load.norm(), 1e-12);  // the same load (round-off)

  // Lumped added mass totals conserved per direction (paper eq. 43): 1e-12 relative.
  const LumpedVector& am = r.lumped.added_mass;
  const Eigen::Vector3d lumped_sum = am.LumpedTotals();
  for (int d = 0; d < 3; ++d) {
    EXPECT_FALSE(am.zeroed[d]) << "direction " << d;
    EXPECT_NEAR(lumped_sum[d] / am.total[d], 1.0, 1e-12) << "direction " << d;
  }

  // Soft blade (C4, dtmb4119_hydroelastic_soft.yaml: E = 15 GPa). Consistent basis off (not checked here).
  const PropellerRun soft = RunDtmb4119(15e9, 0);
  PrintPropeller("DTMB 4119, E 15 GPa", soft);
  ASSERT_TRUE(soft.r.status.ok()) << soft.r.status.message;
  ASSERT_EQ(soft.r.wet.frequencies_hz.size(), 6);
  const double sqrt_e = std::sqrt(15.0 / 75.0);
  for (int k = 0; k < 6; ++k) {
    std::printf("[C3]   mode %d: dry 15/75 GPa %.4f, lumped wet %.4f (sqrt(E) scaling %.4f; centrifugal and "
                "hydrodynamic prestress do not scale with E)\n",
                k + 1, soft.r.dry.frequencies_hz[k] / r.dry.frequencies_hz[k],
                soft.r.wet.frequencies_hz[k] / r.wet.frequencies_hz[k], sqrt_e);
    // A softer blade has lower wet frequencies (k-th lowest vs k-th lowest; reference: 75 GPa).
    EXPECT_LT(soft.r.wet.frequencies_hz[k], r.wet.frequencies_hz[k]) << "mode " << k + 1;
    // Without rotation both would scale exactly with sqrt(E); at 1050 rpm (Omega = 110 rad/s against
    // omega_1 = 2 pi 1348 rad/s) the centrifugal and load prestress shift that by far less than 0.5 %
    // (measured 0.07 %). Reference sqrt(15/75); tolerance 0.5 %.
    EXPECT_NEAR(soft.r.dry.frequencies_hz[k] / r.dry.frequencies_hz[k] / sqrt_e, 1.0, 0.005) << "mode " << k + 1;
    EXPECT_NEAR(soft.r.wet.frequencies_hz[k] / r.wet.frequencies_hz[k] / sqrt_e, 1.0, 0.005) << "mode " << k + 1;
  }
  std::printf("[C3]   K_T change: 75 GPa %+.4f %%, 15 GPa %+.4f %%\n", 100 * alu.kt_change(), 100 * soft.kt_change());
  // The softer blade deforms more: a larger K_T change (lead measured +0.41 % vs +0.08 %).
  EXPECT_GT(std::abs(soft.kt_change()), std::abs(alu.kt_change()));
  EXPECT_LT(soft.r.iterations.back().delta_kt, 1e-5);  // converged (coupling.kt_tolerance)
}

}  // namespace
}  // namespace hf

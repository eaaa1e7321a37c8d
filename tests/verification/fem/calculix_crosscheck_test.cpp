// CalculiX cross-check (docs/theory.md 5.4): the identical mesh written with WriteCalculixInp, solved
// by ccx (*FREQUENCY) and by SolveModal; the first 6 frequencies must agree to 0.5 % (same elements,
// same integration rules: C3D20R 2x2x2 stiffness, C3D15 wedges). Skipped when ccx is not on PATH.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "tests/support/calculix_writer.hpp"
#include "tests/support/box_mesh.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/verification/fem/fem_cases.hpp"

namespace hf {
namespace {

namespace fs = std::filesystem;

bool HaveCcx() { return std::system("command -v ccx > /dev/null 2>&1") == 0; }

// Frequencies [Hz] of the "E I G E N V A L U E   O U T P U T" block of a CalculiX .dat file: data
// lines "mode eigenvalue omega[rad/time] f[cycles/time] imaginary".
std::vector<double> ParseCcxFrequencies(const fs::path& dat) {
  std::ifstream is(dat);
  std::string line;
  std::vector<double> f;
  bool in_block = false;
  while (std::getline(is, line)) {
    if (line.find("E I G E N V A L U E   O U T P U T") != std::string::npos) {
      in_block = true;
      f.clear();
      continue;
    }
    if (!in_block) continue;
    std::istringstream ss(line);
    int mode = 0;
    double lambda = 0, omega = 0, cycles = 0;
    if (ss >> mode >> lambda >> omega >> cycles) {
      f.push_back(cycles);
    } else if (!f.empty()) {
      break;  // end of the block
    }
  }
  return f;
}

// Runs ccx on `mesh`; returns its frequencies (empty on failure, with the log in `log`).
std::vector<double> RunCcx(const SolidMesh& mesh, const CalculixJob& job, const std::string& name, std::string* log) {
  const fs::path dir = fs::temp_directory_path() / ("hf_ccx_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WriteCalculixInp(dir / "job.inp", mesh, job);
  const std::string cmd = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx -i job > ccx.log 2>&1";
  const int rc = std::system(cmd.c_str());
  std::vector<double> f;
  if (rc == 0) f = ParseCcxFrequencies(dir / "job.dat");
  if (f.empty()) {
    std::ifstream is(dir / "ccx.log");
    std::ostringstream os;
    os << "ccx exit code " << rc << "\n" << is.rdbuf();
    *log = os.str();
  }
  // HF_KEEP_CCX_DIR=1 keeps the deck and ccx's output for inspection.
  if (std::getenv("HF_KEEP_CCX_DIR") == nullptr) fs::remove_all(dir);
  else std::printf("ccx files kept in %s\n", dir.string().c_str());
  return f;
}

// Consistent mass integrated with each element's *stiffness* rule (2x2x2 for C3D20R, 9 points
// for C3D15) instead of the mass rule: a diagnostic of how CalculiX integrates the mass.
SparseMatrix StiffnessRuleMass(const Assembler& as) {
  std::vector<Eigen::Triplet<double>> t;
  const double rho = as.material().Density();
  for (int e = 0; e < as.num_elements(); ++e) {
    const Formulation f = as.formulation(e);
    const auto X = as.ElementCoords(e);
    const auto& nodes = as.mesh().elements[e].nodes;
    const int n = NodeCount(f);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (const QuadPoint& q : StiffnessRule(f)) {
      const PointGeometry g = EvaluateGeometry(f, X, q.xi);
      m += (rho * q.w * g.det_j) * g.N * g.N.transpose();
    }
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int d = 0; d < 3; ++d) {
          const int i = as.dofs().Equation(nodes[a], d), j = as.dofs().Equation(nodes[b], d);
          if (i >= 0 && j >= 0) t.emplace_back(i, j, m(a, b));
        }
  }
  SparseMatrix M(as.dofs().num_free(), as.dofs().num_free());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

// Compares the first 6 frequencies of ccx and SolveModal on `mesh`. Two checks:
// 1. our consistent mass (3x3x3 for C3D20R, 18 points for C3D15, docs/theory.md 5.1/5.3) against
//    ccx: within `tol` (0.5 %; CalculiX integrates the C3D20R and C3D15 mass with the reduced
//    stiffness rule, which shifts the higher modes of coarse meshes by up to ~0.5 %);
// 2. the same stiffness with the mass integrated by the stiffness rule, i.e. CalculiX's
//    discretisation: within 1e-5 (round-off and eigen-solver tolerances of both codes).
// For C3D8I only mode 1 is asserted (all_modes = false): ccx's C3D8I is a different
// incompatible-mode formulation (see TwistedPlateAllElementKinds).
void Compare(const SolidMesh& mesh, const CalculixJob& job, const std::string& name, double tol = 0.005,
             bool all_modes = true) {
  std::string log;
  const std::vector<double> ccx = RunCcx(mesh, job, name, &log);
  ASSERT_GE(ccx.size(), 6u) << "could not read 6 ccx frequencies: " << log;
  const IsotropicMaterial mat(job.youngs_modulus, job.poisson_ratio, job.density);
  const Assembler as(mesh, mat);
  const SparseMatrix K = as.Stiffness();
  const ModalResult r = SolveModal(K, as.Mass(), {.num_modes = 6});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const ModalResult red = SolveModal(K, StiffnessRuleMass(as), {.num_modes = 6});
  ASSERT_TRUE(red.status.ok()) << red.status.message;
  double worst = 0, worst_red = 0;
  for (int k = 0; k < 6; ++k) {
    const double ours = r.frequencies_hz[k], rel = ours / ccx[k] - 1;
    const double rel_red = red.frequencies_hz[k] / ccx[k] - 1;
    worst = std::max(worst, std::abs(rel));
    worst_red = std::max(worst_red, std::abs(rel_red));
    std::printf("ccx %-22s mode %d: hydroflex %10.4f Hz  ccx %10.4f Hz  difference %+.2e | stiffness-rule mass %+.2e\n",
                name.c_str(), k + 1, ours, ccx[k], rel, rel_red);
    if (all_modes || k == 0) {
      // Reference: CalculiX 2.20 on the identical mesh; tolerance `tol` (0.5 %) with our mass,
      // unless the whole difference is the mass rule: |ours - ccx| <= |ours - ours with ccx's mass
      // rule| + 1e-5 (measured: DTMB 4119 20x10 mode 6 +0.52 %, all of it the mass rule, once the
      // mid-edge nodes of the clustered end intervals left their quarter points).
      const double mass_rule = std::abs(ours - red.frequencies_hz[k]) + 1e-5 * ccx[k];
      EXPECT_NEAR(ours, ccx[k], std::max(tol * ccx[k], mass_rule)) << name << " mode " << k + 1;
      // Reference: CalculiX's discretisation (stiffness-rule mass); tolerance 1e-5.
      if (all_modes) {
        EXPECT_NEAR(red.frequencies_hz[k], ccx[k], 1e-5 * ccx[k]) << name << " mode " << k + 1;
      }
    }
  }
  ::testing::Test::RecordProperty(name + "_max_rel_difference", std::to_string(worst));
  ::testing::Test::RecordProperty(name + "_max_rel_difference_stiffness_rule_mass", std::to_string(worst_red));
}

TEST(CalculixCrossCheck, EllipticHydrofoil20x20) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (CalculiX) not on PATH: install calculix-ccx to run this cross-check";
  const FoilSurface surface(test::EllipticHydrofoil());
  // studies/cases/elliptic_hydrofoil.yaml mesh: chordwise_panels 40, spanwise_panels 20, C3D20R + C3D15.
  const SolidMesh mesh = test::MeshOf(surface, 20, 20, FeElement::kHex20R, Spacing::kCosine);
  Compare(mesh, CalculixJob{72e9, 0.3, 2800, 10}, "elliptic_hydrofoil");
}

TEST(CalculixCrossCheck, Dtmb4119Blade20x10) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (CalculiX) not on PATH: install calculix-ccx to run this cross-check";
  const PropellerSurface surface(test::Dtmb4119());
  // chordwise_panels 20, spanwise_panels 10; aluminium E 75 GPa, nu 0.33, rho 2800 (Young 2007, sect. 5).
  const SolidMesh mesh = test::MeshOf(surface, 10, 10, FeElement::kHex20R, Spacing::kCosine);
  Compare(mesh, CalculixJob{75e9, 0.33, 2800, 10}, "dtmb4119");
}

TEST(CalculixCrossCheck, TwistedPlateAllElementKinds) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (CalculiX) not on PATH: install calculix-ccx to run this cross-check";
  const FoilSurface surface(test::TwistedPlate());
  for (FeElement kind : {FeElement::kHex20R, FeElement::kHex20, FeElement::kHex8, FeElement::kHex8I}) {
    const SolidMesh mesh = test::MeshOf(surface, 10, 10, kind, Spacing::kUniform);
    // C3D8I: ccx 2.20's incompatible-mode element is not ours (9 Wilson-Taylor modes with the
    // centre Jacobian): on this mesh mode 1 agrees to 7e-4, the higher modes differ by up to 3 %
    // (ours stiffer); only mode 1 is asserted, the rest is reported.
    Compare(mesh, CalculixJob{71.3e9, 0.3, 2795.7, 10}, "twisted_plate_" + ToString(kind), 0.005,
            kind != FeElement::kHex8I);
  }
}


// Per element type on a box 0.3 x 0.1 x 0.01 m, 6 x 3 x 2 cells, interior corners displaced by 15 %
// of the cell size (distorted elements): each formulation against ccx's element of the same name.
TEST(CalculixCrossCheck, DistortedBoxPerElementType) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (CalculiX) not on PATH: install calculix-ccx to run this cross-check";
  struct Kind {
    ElementType type;
    FeElement kind;
    const char* name;
  };
  for (const Kind& k : {Kind{ElementType::kHex20, FeElement::kHex20R, "C3D20R"},
                        Kind{ElementType::kHex20, FeElement::kHex20, "C3D20"},
                        Kind{ElementType::kWedge15, FeElement::kHex20, "C3D15"},
                        Kind{ElementType::kHex8, FeElement::kHex8, "C3D8"},
                        Kind{ElementType::kHex8, FeElement::kHex8I, "C3D8I"}}) {
    BoxMeshOptions o;
    o.length = 0.3;
    o.width = 0.1;
    o.height = 0.01;
    o.nx = 6;
    o.ny = 3;
    o.nz = 2;
    o.type = k.type;
    o.element_kind = k.kind;
    o.perturbation = 0.15;
    const SolidMesh mesh = BuildBoxMesh(o);
    // C3D8I on distorted elements: the two incompatible-mode formulations differ already in mode 1
    // (ours +1.5 %, stiffer); tolerance 2 % on mode 1, the other modes reported only.
    const bool hex8i = k.kind == FeElement::kHex8I;
    Compare(mesh, CalculixJob{70e9, 0.3, 2700, 10}, std::string("box_") + k.name, hex8i ? 0.02 : 0.005, !hex8i);
  }
}

}  // namespace
}  // namespace hf

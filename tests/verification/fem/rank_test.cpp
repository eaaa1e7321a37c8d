// Reduced-integration rank checks (docs/theory.md 5.2 and 12, pitfall 5): the standard
// one-layer C3D20R blade meshes have a positive-definite clamped stiffness, a strip one element wide
// in two directions is refused by MeshOptions::Validate, and the solver flags such a strip when
// one is built anyway (BuildBoxMesh does not validate).
#include <gtest/gtest.h>

#include <cstdio>

#include "parametrization/core/error.hpp"
#include "tests/support/box_mesh.hpp"
#include "solver/fem/static_solver.hpp"
#include "tests/support/blade_fixtures.hpp"
#include "tests/verification/fem/fem_cases.hpp"

namespace hf {
namespace {

TEST(RankC3D20R, StandardDtmb4119MeshesArePositiveDefinite) {
  const PropellerSurface surface(test::Dtmb4119());
  const IsotropicMaterial mat(75e9, 0.33, 2800);  // aluminium (Young 2007, sect. 5)
  struct Mesh {
    int nc, nr;  // elements chordwise (chordwise_panels / 2), spanwise
  };
  for (const Mesh& m : {Mesh{10, 10}, Mesh{20, 10}, Mesh{20, 15}}) {
    const SolidMesh r = test::MeshOf(surface, m.nc, m.nr, FeElement::kHex20R, Spacing::kCosine);
    const SolidMesh f = test::MeshOf(surface, m.nc, m.nr, FeElement::kHex20, Spacing::kCosine);
    const Assembler as(r, mat);
    const SparseMatrix K = as.Stiffness();
    const Eigen::VectorXd g = as.BodyLoad(Eigen::Vector3d(0, 0, -9.81 * 2800));  // gravity along -z
    const StaticResult st = SolveStatic(K, g);
    // Reference: SPD clamped stiffness -> CHOLMOD succeeds; residual at round-off (1e-8); rcond
    // above the solver's singularity threshold by a wide margin (1e-10 against 1e-14).
    ASSERT_TRUE(st.status.ok()) << m.nc << "x" << m.nr << ": " << st.status.message;
    EXPECT_LT(st.relative_residual, 1e-8);
    EXPECT_GT(st.rcond, 1e-10) << m.nc << "x" << m.nr;
    // A spurious (hourglass) mode would appear as a low-frequency mode that the fully integrated
    // C3D20 mesh does not have: the lowest C3D20R frequency lies within 3 % below C3D20's
    // (reduced integration is softer, never much softer on a sound mesh).
    const test::LabelledModes lr = test::SolveLabelled(r, mat, 1), lf = test::SolveLabelled(f, mat, 1);
    ASSERT_TRUE(lr.modal.status.ok() && lf.modal.status.ok());
    const double f_r = lr.modal.frequencies_hz[0], f_f = lf.modal.frequencies_hz[0];
    std::printf("rank DTMB 4119 %2dx%2d C3D20R: %5d DOFs, rcond %.2e, f1 = %.2f Hz (C3D20 %.2f Hz, %+.2f %%)\n", m.nc,
                m.nr, lr.dofs, st.rcond, f_r, f_f, 100 * (f_r / f_f - 1));
    EXPECT_LE(f_r, f_f * (1 + 1e-9));
    EXPECT_GT(f_r, 0.97 * f_f);
  }
}

TEST(RankC3D20R, OneElementWideStripIsRefused) {
  MeshOptions o;
  o.fe_element = FeElement::kHex20R;
  o.fe_layers = 1;
  o.spanwise_panels = 1;
  try {
    o.Validate();
    ADD_FAILURE() << "spanwise_panels = 1 with one hex20r layer was accepted";
  } catch (const InputError& e) {
    // Reference: MeshOptions::Validate rule (docs/theory.md 5.2): key and reason named.
    EXPECT_EQ(e.key(), "spanwise_panels");  // the field (studies/ adds the section mesh)
    EXPECT_NE(std::string(e.what()).find("spurious"), std::string::npos) << e.what();
  }
  o.spanwise_panels = 2;
  EXPECT_NO_THROW(o.Validate());
  // With full integration (C3D20) or two layers a single spanwise element is allowed.
  o.spanwise_panels = 1;
  o.fe_element = FeElement::kHex20;
  EXPECT_NO_THROW(o.Validate());
  o.fe_element = FeElement::kHex20R;
  o.fe_layers = 2;
  EXPECT_NO_THROW(o.Validate());
}

TEST(RankC3D20R, SolverFlagsStripOneElementWideInTwoDirections) {
  const IsotropicMaterial mat(70e9, 0.3, 2700);
  BoxMeshOptions b;
  b.length = 0.4;
  b.width = 0.05;
  b.height = 0.01;
  b.type = ElementType::kHex20;
  b.element_kind = FeElement::kHex20R;
  b.nx = 4;
  b.ny = 1;
  b.nz = 1;
  const SolidMesh strip = BuildBoxMesh(b);
  const Assembler as(strip, mat);
  const Eigen::VectorXd g = as.BodyLoad(Eigen::Vector3d(0, 0, -9.81 * 2700));
  const StaticResult st = SolveStatic(as.Stiffness(), g);
  // Reference: docs/theory.md 5.2 -- a 4x1x1 C3D20R strip clamped at one end has 4 zero-energy modes
  // (singular K): a non-ok status with a message, not a crash.
  EXPECT_FALSE(st.status.ok());
  EXPECT_FALSE(st.status.message.empty());
  std::printf("rank 4x1x1 C3D20R strip: status %s, rcond %.2e: %s\n", std::string(StatusName(st.status.code)).c_str(),
              st.rcond, st.status.message.c_str());
  // The same strip with 2 elements across (4x2x1) and with full integration is fine.
  b.ny = 2;
  const SolidMesh plate = BuildBoxMesh(b);
  const Assembler ap(plate, mat);
  EXPECT_TRUE(SolveStatic(ap.Stiffness(), ap.BodyLoad(Eigen::Vector3d(0, 0, -9.81 * 2700))).status.ok());
  b.ny = 1;
  b.element_kind = FeElement::kHex20;
  const SolidMesh full = BuildBoxMesh(b);
  const Assembler af(full, mat);
  EXPECT_TRUE(SolveStatic(af.Stiffness(), af.BodyLoad(Eigen::Vector3d(0, 0, -9.81 * 2700))).status.ok());
}

}  // namespace
}  // namespace hf

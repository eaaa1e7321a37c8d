// Tests of the hydroflex executable: exit codes and "nothing written on failure"
// (docs/conventions.md 7 and 8).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "studies_test_util.hpp"
#include "tests/support/test_util.hpp"

namespace hf {
namespace {

using test::Hydroflex;
using test::Slurp;
using test::TempDir;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(HF_HYDROFLEX_EXE)) GTEST_SKIP() << "hydroflex not built: " << HF_HYDROFLEX_EXE;
  }
};

TEST_F(Cli, BadCaseExitsWithTwoAndWritesNothing) {
  // Reference: tests/data/bad_blades_typo.yaml has 'bladess' on line 7.
  TempDir dir;
  const auto out = dir.path() / "out";
  EXPECT_EQ(Hydroflex(dir, "run '" + test::TestData("bad_blades_typo.yaml").string() + "' --out '" + out.string() + "'"),
            2);
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string err = Slurp(dir.path() / "stderr.txt");
  EXPECT_NE(err.find("bad_blades_typo.yaml:7:"), std::string::npos) << err;
  EXPECT_NE(err.find("did you mean 'blades'?"), std::string::npos) << err;
}

TEST_F(Cli, BadCaseWithoutOutWritesNoResultsFolder) {
  // The default output folder is results/<case name>/ relative to the working directory.
  TempDir dir;
  const std::string cmd_dir = "cd '" + dir.path().string() + "' && ";
  const int status = std::system((cmd_dir + "'" + HF_HYDROFLEX_EXE + "' run '" +
                                  test::TestData("bad_blades_typo.yaml").string() + "' > /dev/null 2>&1")
                                     .c_str());
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "results"));
}

TEST_F(Cli, CheckOfABadCaseExitsWithTwo) {
  TempDir dir;
  EXPECT_EQ(Hydroflex(dir, "check '" + test::TestData("bad_blades_typo.yaml").string() + "'"), 2);
}

TEST_F(Cli, NotImplementedAnalysisExitsWithTwoAndWritesNothing) {
  TempDir dir;
  const auto case_file = dir.Write("modal.yaml", test::kFoilCase + "case: {analysis: study}\n");
  const auto out = dir.path() / "out";
  EXPECT_EQ(Hydroflex(dir, "run '" + case_file.string() + "' --out '" + out.string() + "'"), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_NE(Slurp(dir.path() / "stderr.txt").find("analysis 'study' is not implemented yet"), std::string::npos);
  // check accepts it.
  EXPECT_EQ(Hydroflex(dir, "check '" + case_file.string() + "'"), 0) << Slurp(dir.path() / "stderr.txt");
}

TEST_F(Cli, SchemaAndVersion) {
  TempDir dir;
  EXPECT_EQ(Hydroflex(dir, "schema"), 0);
  EXPECT_NE(Slurp(dir.path() / "stdout.txt").find("geometry.propeller.blades"), std::string::npos);
  EXPECT_EQ(Hydroflex(dir, "schema --markdown"), 0);
  EXPECT_NE(Slurp(dir.path() / "stdout.txt").find("| `mesh.fe.element` |"), std::string::npos);
  EXPECT_EQ(Hydroflex(dir, "--version"), 0);
  EXPECT_NE(Slurp(dir.path() / "stdout.txt").find("hydroflex "), std::string::npos);
  EXPECT_EQ(Hydroflex(dir, "frobnicate"), 2);  // usage error = input error
}

TEST_F(Cli, MeshRunWritesTheDocumentedFolder) {
  // Reference: docs/conventions.md 7.1-7.2 (config.resolved.yaml, summary.json with
  // status/message/analysis/wall_time_s/version; mesh counts, blade volume, EAR, worst Jacobian).
  TempDir dir;
  const auto case_file = dir.Write("small_prop.yaml", test::kPropellerCase);
  const auto out = dir.path() / "out";
  ASSERT_EQ(Hydroflex(dir, "run '" + case_file.string() + "' --out '" + out.string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  for (const char* f : {"config.resolved.yaml", "summary.json", "panels.vtu", "solid.vtu", "sections.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  const auto s = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(s["status"], "ok");
  EXPECT_EQ(s["analysis"], "mesh");
  for (const char* k : {"message", "wall_time_s", "version", "mesh", "blade_volume_m3", "expanded_area_ratio", "jacobian"}) {
    EXPECT_TRUE(s.contains(k)) << k;
  }
  // 12 x 6 panels per blade, 3 blades; NC/2 x MR = 6 x 6 solid elements.
  EXPECT_EQ(s["mesh"]["blade_panels"], 3 * 12 * 6);
  EXPECT_EQ(s["mesh"]["solid_elements"], 6 * 6);
  EXPECT_EQ(s["mesh"]["dofs"], 3 * s["mesh"]["solid_nodes"].get<int>());
  EXPECT_GT(s["jacobian"]["min_det"].get<double>(), 0.0);
  // Panel (flat bilinear patches) and solid (quadratic) volumes differ by a few per cent on this
  // coarse 12 x 6 mesh; the 0.5 % agreement target is checked at 40 x 20 by the meshing tests.
  EXPECT_LT(std::abs(s["blade_volume_m3"]["relative_difference"].get<double>()), 0.10);
  // The resolved config runs as it stands.
  EXPECT_EQ(Hydroflex(dir, "check '" + (out / "config.resolved.yaml").string() + "'"), 0)
      << Slurp(dir.path() / "stderr.txt");
  // sections.csv: a header comment, the column line, MR + 1 rows.
  const test::CsvTable t = test::ReadCsv(out / "sections.csv");
  EXPECT_EQ(t.rows.size(), 7u);
  EXPECT_GE(t.Column("pitch_angle_deg"), 0);
}

}  // namespace
}  // namespace hf

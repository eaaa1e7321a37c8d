// The CSV check of the writers (parametrization/core/finite_output.hpp): a non-finite cell is
// refused with the file, the column and the row; empty cells ("not computed") pass.
#include "parametrization/core/finite_output.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

TEST(FiniteOutput, CsvCellThatIsNotFiniteIsRefusedWithColumnAndRow) {
  const std::string ok = "# comment, with nan in it\nJ,KT,status\n0.5,0.25,ok\n0.6,,not_converged\n";
  EXPECT_NO_THROW(CheckFiniteCsv("open_water.csv", ok));  // comments and empty cells pass
  for (const std::string bad : {"nan", "-nan", "inf", "-Inf", "NaN", "1e999"}) {
    const std::string text = "# c\nJ,KT,status\n0.5,0.25,ok\n0.6," + bad + ",ok\n";
    try {
      CheckFiniteCsv("open_water.csv", text);
      ADD_FAILURE() << "cell '" << bad << "' passed";
    } catch (const NonFiniteOutput& e) {
      // Reference: finite_output.hpp — file, column name from the header, 1-based data row.
      EXPECT_EQ(e.file(), "open_water.csv");
      EXPECT_EQ(e.field(), "column 'KT'");
      EXPECT_NE(e.where().find("row 2"), std::string::npos) << e.what();
    }
  }
}

TEST(FiniteOutput, WriteCsvAtomicallyWritesNothingWhenRefused) {
  const auto dir = std::filesystem::temp_directory_path() / ("hf_finite_csv_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  EXPECT_THROW(WriteCsvAtomically(dir / "t.csv", "a,b\n1,nan\n"), NonFiniteOutput);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));  // Reference: finite_output.hpp — never written
  WriteCsvAtomically(dir / "t.csv", "a,b\n1,2\n");
  EXPECT_TRUE(std::filesystem::exists(dir / "t.csv"));
  std::filesystem::remove_all(dir);
}

TEST(FiniteOutput, ValuesCheckNamesItemAndComponent) {
  std::vector<double> v(9, 1.0);
  v[7] = std::numeric_limits<double>::infinity();
  try {
    CheckFiniteValues("solid.vtu", "point field 'displacement'", v, 3, "point");
    ADD_FAILURE();
  } catch (const NonFiniteOutput& e) {
    EXPECT_EQ(e.where(), "point 2, component 1 (Inf)");  // value 7 = point 7 / 3, component 7 % 3
  }
}

}  // namespace
}  // namespace hf

// Append-only records (parametrization/core/append_file.hpp): a torn last line is dropped before a
// resumed run appends, intact files are left alone.
#include "parametrization/core/append_file.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_util.hpp"
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hf {
namespace {

namespace fs = std::filesystem;

using test::Slurp;

TEST(AppendFile, TornLastLineIsDroppedAndAppendsStayWholeLines) {
  const fs::path dir = fs::temp_directory_path() / ("hf_append_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path p = dir / "evaluations.jsonl";
  const auto valid = [](const std::string& line) { return !line.empty() && line.front() == '{' && line.back() == '}'; };
  AppendDurably(p, "{\"a\":1}\n");
  AppendDurably(p, "{\"a\":2}\n");
  EXPECT_EQ(DropTornLastLine(p, valid), "");  // intact: nothing dropped
  EXPECT_EQ(Slurp(p), "{\"a\":1}\n{\"a\":2}\n");
  // A write cut short (no newline): Reference append_file.hpp — the fragment is removed.
  std::ofstream(p, std::ios::app) << "{\"a\":3,\"x\":[1,";
  EXPECT_EQ(DropTornLastLine(p, valid), "{\"a\":3,\"x\":[1,");
  EXPECT_EQ(Slurp(p), "{\"a\":1}\n{\"a\":2}\n");
  // A complete but unparseable last line is removed too.
  std::ofstream(p, std::ios::app) << "{\"a\":3\n";
  EXPECT_EQ(DropTornLastLine(p, valid), "{\"a\":3\n");
  AppendDurably(p, "{\"a\":3}\n");
  EXPECT_EQ(Slurp(p), "{\"a\":1}\n{\"a\":2}\n{\"a\":3}\n");
  // A file that is only a fragment becomes empty; a missing file is left missing.
  std::ofstream(dir / "h.csv") << "run,ind";
  EXPECT_EQ(DropTornLastLine(dir / "h.csv", valid), "run,ind");
  EXPECT_EQ(fs::file_size(dir / "h.csv"), 0u);
  EXPECT_EQ(DropTornLastLine(dir / "missing", valid), "");
  EXPECT_FALSE(fs::exists(dir / "missing"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hf

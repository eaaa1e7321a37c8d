// Usability of an output folder before a run (parametrization/core/output_folder.hpp): each
// unusable --out gives a reason, a usable one passes, and the check leaves nothing behind.
#include "parametrization/core/output_folder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hf {
namespace {

namespace fs = std::filesystem;

TEST(OutputFolder, UnusableFoldersGiveTheirReasonUsableOnesPassAndNothingIsCreated) {
  const fs::path dir = fs::temp_directory_path() / ("hf_output_folder_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "file.txt") << "x";
  // Reference: output_folder.hpp — the reasons, one per kind of unusable folder.
  EXPECT_NE(OutputFolderProblem(dir / "file.txt").find("is a regular file, not a folder"), std::string::npos);
  EXPECT_NE(OutputFolderProblem(dir / "file.txt" / "out").find("cannot be created under it"), std::string::npos);
  EXPECT_NE(OutputFolderProblem("/dev/null").find("a character device"), std::string::npos);
  EXPECT_NE(OutputFolderProblem("/proc/hf_out").find("cannot create"), std::string::npos) << OutputFolderProblem("/proc/hf_out");
  EXPECT_NE(OutputFolderProblem(dir / std::string(5000, 'a')).find("characters long"), std::string::npos);
  EXPECT_NE(OutputFolderProblem(dir / std::string(300, 'a') / "x").find("at most 255"), std::string::npos);
  EXPECT_NE(OutputFolderProblem("").find("empty"), std::string::npos);
  // Usable: an existing folder, a folder to be created (several levels), a quote in the name.
  EXPECT_EQ(OutputFolderProblem(dir), "");
  EXPECT_EQ(OutputFolderProblem(dir / "it's" / "out"), "");
  EXPECT_FALSE(fs::exists(dir / "it's"));  // the check creates nothing
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);  // only file.txt: the probe was removed
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hf

// The lock of a run folder (parametrization/core/run_lock.hpp): exclusive, names its holder, and is
// released when the holder lets go (or dies).
#include "parametrization/core/run_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

namespace hf {
namespace {

TEST(RunLock, SecondLockOnAFolderIsRefusedNamingTheHolderUntilReleased) {
  const auto dir = std::filesystem::temp_directory_path() / ("hf_run_lock_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string holder;
  {
    std::optional<RunLock> first = RunLock::Acquire(dir, &holder);
    ASSERT_TRUE(first.has_value());
    // Reference: run_lock.hpp — flock is per open file, so a second open in this process conflicts
    // like another process would; the holder's pid and start time are reported.
    std::string other;
    EXPECT_FALSE(RunLock::Acquire(dir, &other).has_value());
    EXPECT_NE(other.find("pid " + std::to_string(::getpid())), std::string::npos) << other;
    EXPECT_NE(other.find("started "), std::string::npos) << other;
  }
  // Released with the object.
  EXPECT_TRUE(RunLock::Acquire(dir, &holder).has_value());
  // A holder killed with SIGKILL releases it too (the kernel closes its descriptors).
  const pid_t child = ::fork();
  if (child == 0) {
    std::string h;
    std::optional<RunLock> l = RunLock::Acquire(dir, &h);
    ::kill(::getpid(), SIGSTOP);  // hold it until the parent kills us
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, WUNTRACED);
  std::string held;
  EXPECT_FALSE(RunLock::Acquire(dir, &held).has_value());
  EXPECT_NE(held.find("pid " + std::to_string(child)), std::string::npos) << held;
  ::kill(child, SIGKILL);
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(RunLock::Acquire(dir, &held).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hf

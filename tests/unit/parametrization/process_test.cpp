// Child processes without a shell (parametrization/core/process.hpp): arguments arrive verbatim,
// shell metacharacters do nothing, and the outcome (exit code, signal, not started) is reported.
#include "parametrization/core/process.hpp"

#include <gtest/gtest.h>

#include "tests/support/test_util.hpp"
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hf {
namespace {

namespace fs = std::filesystem;

using test::Slurp;

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hf_process_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RunProcess, ShellMetacharactersArriveVerbatimAndRunNothing) {
  const fs::path dir = FreshDir("verbatim");
  const fs::path marker = dir / "INJECTED";
  const fs::path out = dir / "it's out.txt";
  // The argument a case name "x';touch INJECTED;'" used to become inside a single-quoted shell command.
  const std::string evil = "x'; touch " + marker.string() + "; echo '$(touch " + marker.string() + ")`touch " + marker.string() + "`";
  // sh receives the script and ARG as separate argv entries: $1 is printed as data, never parsed.
  const ProcessResult r = RunProcess({"/bin/sh", "-c", "printf %s \"$1\" > \"$2\"", "sh", evil, out.string()}, dir / "log.txt");
  ASSERT_TRUE(r.ok()) << r.Describe();
  // Reference: process.hpp — each argument reaches the child verbatim; no shell runs it.
  EXPECT_EQ(Slurp(out), evil);
  EXPECT_FALSE(fs::exists(marker)) << "a shell command in an argument was run";
  fs::remove_all(dir);
}

TEST(RunProcess, ReportsExitCodeSignalAndNotFoundAndLogsOutput) {
  const fs::path dir = FreshDir("outcomes");
  const fs::path log = dir / "plots.log";
  // Reference: process.hpp — stdout and stderr are appended to the log; the exit code is returned.
  const ProcessResult a = RunProcess({"/bin/sh", "-c", "echo to-out; echo to-err >&2; exit 7"}, log);
  EXPECT_EQ(a.kind, ProcessResult::Kind::kExited);
  EXPECT_EQ(a.code, 7);
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(a.Describe(), "exited with code 7");
  const std::string text = Slurp(log);
  EXPECT_NE(text.find("to-out"), std::string::npos) << text;
  EXPECT_NE(text.find("to-err"), std::string::npos) << text;
  // Killed by a signal: the signal number.
  const ProcessResult b = RunProcess({"/bin/sh", "-c", "kill -9 $$"}, log);
  EXPECT_EQ(b.kind, ProcessResult::Kind::kSignaled);
  EXPECT_EQ(b.code, SIGKILL);
  EXPECT_NE(b.Describe().find("signal 9"), std::string::npos) << b.Describe();
  // A program that does not exist: not started, with the reason (ENOENT).
  const ProcessResult c = RunProcess({(dir / "no-such-python").string()}, log);
  EXPECT_EQ(c.kind, ProcessResult::Kind::kNotStarted);
  EXPECT_NE(c.Describe().find("No such file"), std::string::npos) << c.Describe();
  EXPECT_TRUE(RunProcess({"/bin/true"}, "").ok());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hf

#include "parametrization/core/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "parametrization/core/error.hpp"

extern char** environ;

namespace hf {

std::string ProcessResult::Describe() const {
  switch (kind) {
    case Kind::kExited: return "exited with code " + std::to_string(code);
    case Kind::kSignaled: return "killed by signal " + std::to_string(code) + " (" + ::strsignal(code) + ")";
    case Kind::kNotStarted: return std::string("could not be started: ") + std::strerror(code);
  }
  return "unknown";
}

ProcessResult RunProcess(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  HF_VERIFY(!argv.empty(), "RunProcess needs a program");
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log_path = log.empty() ? std::string("/dev/null") : log.string();

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ProcessResult r;
  if (rc != 0) {
    r.kind = ProcessResult::Kind::kNotStarted;
    r.code = rc;
    return r;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      r.kind = ProcessResult::Kind::kNotStarted;
      r.code = errno;
      return r;
    }
  }
  if (WIFSIGNALED(status)) {
    r.kind = ProcessResult::Kind::kSignaled;
    r.code = WTERMSIG(status);
  } else {
    r.kind = ProcessResult::Kind::kExited;
    r.code = WEXITSTATUS(status);
  }
  return r;
}

}  // namespace hf

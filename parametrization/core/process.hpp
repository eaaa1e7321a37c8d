/// \file process.hpp
/// \brief Runs a child process from an argument vector, without a shell: no word splitting, no
/// quoting, no command injection from a case name or a path (each argument reaches the child
/// verbatim).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hf {

/// How a child process ended.
struct ProcessResult {
  enum class Kind {
    kExited,      ///< exited; code = its exit status
    kSignaled,    ///< killed by a signal; code = the signal number
    kNotStarted,  ///< could not be started (program not found, not executable, log not writable); code = errno
  };
  Kind kind = Kind::kNotStarted;
  int code = 0;

  bool ok() const { return kind == Kind::kExited && code == 0; }
  /// "exited with code 1", "killed by signal 9 (Killed)", "could not be started: No such file or directory".
  std::string Describe() const;
};

/// Starts argv[0] (an absolute or relative path, not searched in PATH) with the arguments argv
/// (argv[0] included, as execve) by posix_spawn, waits for it and returns how it ended. Its standard
/// input is /dev/null; its standard output and error are appended to `log` (created if missing; empty
/// path: /dev/null). The environment is inherited. argv must not be empty.
ProcessResult RunProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);

}  // namespace hf

/// \file run_lock.hpp
/// \brief An exclusive lock on a run folder: one run at a time writes into a folder.
///
/// The lock is flock(LOCK_EX | LOCK_NB) on `<folder>/.hydroflex.lock`, a file that holds the pid
/// and the start time (UTC) of the holder. The kernel releases it when the holder's file descriptor
/// closes, so also when the process dies in any way (SIGKILL, crash): a stale lock file never
/// blocks a later run. The file itself stays in the folder. Limitation: flock is advisory and local
/// (NFS may not honour it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace hf {

/// Holds the lock for its lifetime (move-only).
class RunLock {
 public:
  /// Name of the lock file inside the run folder.
  static constexpr const char* kFileName = ".hydroflex.lock";

  /// Takes the lock on `folder` (which must exist). When another process holds it, returns nullopt
  /// and sets *holder to the content of its lock file ("pid 1234, started 2026-12-17T19:51:13Z").
  /// Throws hf::Error when the lock file cannot be opened.
  static std::optional<RunLock> Acquire(const std::filesystem::path& folder, std::string* holder);

  RunLock(RunLock&& other) noexcept;
  RunLock& operator=(RunLock&& other) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace hf

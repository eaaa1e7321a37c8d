#include "parametrization/core/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

std::string ReadAll(int fd) {
  std::string text;
  char buf[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace

std::optional<RunLock> RunLock::Acquire(const std::filesystem::path& folder, std::string* holder) {
  const std::filesystem::path path = folder / kFileName;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  HF_VERIFY(fd >= 0, "cannot open the lock file " << path.string() << ": " << std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (holder) *holder = ReadAll(fd);
    ::close(fd);
    HF_VERIFY(err == EWOULDBLOCK, "cannot lock " << path.string() << ": " << std::strerror(err));
    if (holder && holder->empty()) *holder = "a process that has not written its pid yet";
    return std::nullopt;
  }
  // Ours: record who holds it.
  const std::time_t t = std::time(nullptr);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  const std::string text = "pid " + std::to_string(::getpid()) + ", started " + when + "\n";
  if (::ftruncate(fd, 0) == 0) {
    ::lseek(fd, 0, SEEK_SET);
    [[maybe_unused]] const ssize_t n = ::write(fd, text.data(), text.size());
    ::fsync(fd);
  }
  return RunLock(fd);
}

RunLock::RunLock(RunLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

RunLock& RunLock::operator=(RunLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace hf

#include "parametrization/core/output_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

namespace hf {
namespace {

namespace fs = std::filesystem;

std::string KindName(fs::file_type t) {
  switch (t) {
    case fs::file_type::regular: return "a regular file";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a named pipe";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::symlink: return "a symbolic link";
    default: return "not a folder";
  }
}

std::string Quoted(const fs::path& p) {
  std::string s = p.string();
  if (s.size() > 80) s = s.substr(0, 40) + "..." + s.substr(s.size() - 30);
  return "'" + s + "'";
}

}  // namespace

std::string OutputFolderProblem(const fs::path& dir) {
  if (dir.empty()) return "the output folder is an empty path";
  const std::string text = dir.string();
  if (text.size() > kMaxOutputPathLength)
    return "the output folder path is " + std::to_string(text.size()) + " characters long; at most " +
           std::to_string(kMaxOutputPathLength) + " are accepted";
  for (const fs::path& part : dir) {
    if (part.string().size() > NAME_MAX)
      return "a component of the output folder path is " + std::to_string(part.string().size()) +
             " characters long; at most " + std::to_string(NAME_MAX) + " are accepted (" + Quoted(part) + ")";
  }
  std::error_code ec;
  const fs::path abs = fs::absolute(dir, ec);
  if (ec) return "cannot resolve the output folder " + Quoted(dir) + ": " + ec.message();
  if (abs.string().size() > kMaxOutputPathLength)
    return "the output folder's absolute path is " + std::to_string(abs.string().size()) + " characters long; at most " +
           std::to_string(kMaxOutputPathLength) + " are accepted";

  // The deepest existing ancestor (or the folder itself), each existing component a folder.
  fs::path existing;
  fs::path prefix;
  bool target_exists = false;
  for (const fs::path& part : abs) {
    prefix /= part;
    const fs::file_status st = fs::status(prefix, ec);
    if (ec && st.type() != fs::file_type::not_found) return "cannot inspect " + Quoted(prefix) + ": " + ec.message();
    if (st.type() == fs::file_type::not_found) break;
    if (st.type() != fs::file_type::directory) {
      if (prefix == abs) return "the output folder " + Quoted(dir) + " exists and is " + KindName(st.type()) + ", not a folder";
      return Quoted(prefix) + " is " + KindName(st.type()) + ", not a folder, so the output folder " + Quoted(dir) +
             " cannot be created under it";
    }
    existing = prefix;
    target_exists = prefix == abs;
  }
  if (existing.empty()) return "no part of the output folder " + Quoted(dir) + " exists";

  // Probe: create and remove a hidden entry where the run will create its first one.
  const fs::path probe = existing / (".hydroflex-probe-" + std::to_string(::getpid()));
  if (target_exists) {
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) return "cannot write into the output folder " + Quoted(dir) + ": " + std::strerror(errno);
    ::close(fd);
    ::unlink(probe.c_str());
  } else {
    if (::mkdir(probe.c_str(), 0700) != 0)
      return "cannot create the output folder " + Quoted(dir) + ": nothing can be created in " + Quoted(existing) + " (" +
             std::strerror(errno) + ")";
    ::rmdir(probe.c_str());
  }
  return "";
}

}  // namespace hf

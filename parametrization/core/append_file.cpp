#include "parametrization/core/append_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "parametrization/core/error.hpp"

namespace hf {

void AppendDurably(const std::filesystem::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  HF_VERIFY(fd >= 0, "cannot open " << path.string() << " for appending: " << std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      HF_VERIFY(false, "cannot append to " << path.string() << ": " << std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  HF_VERIFY(rc == 0, "cannot sync " << path.string() << ": " << std::strerror(err));
}

std::string DropTornLastLine(const std::filesystem::path& path, const std::function<bool(const std::string&)>& valid) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  in.close();
  if (text.empty()) return "";
  std::size_t keep = text.size();
  if (text.back() != '\n') {
    const std::size_t nl = text.rfind('\n');
    keep = nl == std::string::npos ? 0 : nl + 1;
  } else {
    const std::size_t nl = text.rfind('\n', text.size() - 2);
    const std::size_t begin = nl == std::string::npos || text.size() < 2 ? 0 : nl + 1;
    if (!valid(text.substr(begin, text.size() - 1 - begin))) keep = begin;
  }
  if (keep == text.size()) return "";
  std::error_code ec;
  std::filesystem::resize_file(path, keep, ec);
  HF_VERIFY(!ec, "cannot truncate " << path.string() << ": " << ec.message());
  return text.substr(keep);
}

}  // namespace hf

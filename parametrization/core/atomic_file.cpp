#include "parametrization/core/atomic_file.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

#include "parametrization/core/error.hpp"

namespace hf {

void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    HF_VERIFY(os.good(), "cannot open " << tmp << " for writing");
    try {
      write(os);
    } catch (...) {
      os.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
    os.flush();
    if (!os.good()) {
      os.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      HF_VERIFY(false, "write to " << tmp << " failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    HF_VERIFY(false, "cannot rename " << tmp << " to " << path << ": " << ec.message());
  }
}

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  WriteFileAtomically(path, [&](std::ostream& os) { os << content; });
}

}  // namespace hf

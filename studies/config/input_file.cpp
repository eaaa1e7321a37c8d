// The checks on every input file before it is read (regular file, size limit) and on the case
// name (load.hpp: InputFileProblem, ReadInputFile, CaseNameProblem).
#include <cstdio>
#include <fstream>
#include <system_error>

#include "studies/config/load.hpp"
#include "studies/config/scalar_text.hpp"

namespace hf {

std::string InputFileProblem(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);  // follows symbolic links
  if (st.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (ec) return "cannot be read (" + ec.message() + ")";
  switch (st.type()) {
    case std::filesystem::file_type::regular: break;
    case std::filesystem::file_type::directory: return "is a directory, not a file";
    case std::filesystem::file_type::character: return "is a character device, not a regular file";
    case std::filesystem::file_type::block: return "is a block device, not a regular file";
    case std::filesystem::file_type::fifo: return "is a FIFO (named pipe), not a regular file";
    case std::filesystem::file_type::socket: return "is a socket, not a regular file";
    default: return "is not a regular file";
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (size > max_bytes) {
    return "is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(max_bytes >> 20) +
           " MiB for this file";
  }
  return "";
}

std::string ReadInputFile(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string* text) {
  if (std::string problem = InputFileProblem(path, max_bytes); !problem.empty()) return problem;
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be opened";
  text->clear();
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text->append(buf, static_cast<std::size_t>(in.gcount()));
    // A regular file may still be endless (some /proc and /sys files report size 0) or grow.
    if (text->size() > max_bytes) {
      return "holds more than the limit of " + std::to_string(max_bytes >> 20) + " MiB for this file";
    }
  }
  if (in.bad()) return "cannot be read";
  return "";
}

std::string CaseNameProblem(const std::string& name) {
  const std::string allowed =
      " (a case name becomes the output folder: ASCII letters, digits, '-', '_', '+', '.' and spaces, "
      "starting with a letter, a digit or '_', not ending with a space, at most " +
      std::to_string(kMaxCaseNameBytes) + " bytes)";
  if (name.empty()) return "the case name is empty" + allowed;
  if (name.size() > kMaxCaseNameBytes) {
    return "the case name has " + std::to_string(name.size()) + " bytes, more than " +
           std::to_string(kMaxCaseNameBytes) + allowed;
  }
  const auto is_alnum = [](unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    const std::string at = " at byte " + std::to_string(i + 1);
    char code[16];
    if (c < 0x20 || c == 0x7f) {
      std::snprintf(code, sizeof code, "0x%02X", c);
      return std::string("control character ") + code + at + " is not allowed" + allowed;
    }
    if (c >= 0x80) {
      const auto [cp, n] = config_detail::DecodeUtf8(name, i);
      if (n == 0) {
        std::snprintf(code, sizeof code, "0x%02X", c);
        return std::string("the case name is not valid UTF-8 (byte ") + code + at + ")" + allowed;
      }
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(cp));
      return std::string("non-ASCII character ") + code + at + " is not allowed" + allowed;
    }
    if (!is_alnum(c) && c != '-' && c != '_' && c != '+' && c != '.' && c != ' ') {
      return std::string("character '") + static_cast<char>(c) + "'" + at + " is not allowed" + allowed;
    }
  }
  const auto first = static_cast<unsigned char>(name.front());
  if (!is_alnum(first) && first != '_') {
    return std::string("the case name starts with '") + name.front() + "'" + allowed;
  }
  if (name.back() == ' ') return "the case name ends with a space" + allowed;
  return "";
}

}  // namespace hf

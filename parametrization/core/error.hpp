/// \file error.hpp
/// \brief The two exception channels of hydroflex (docs/conventions.md 9.2), and the writers'
/// refusal of a non-finite value (NonFiniteOutput, an hf::Error).
///
/// - hf::Error: a broken precondition or internal inconsistency (HF_VERIFY, always on).
/// - hf::InputError: bad user input, carrying the path of the offending field relative to the object
///   that was validated (for example "chordwise_panels" from MeshOptions::Validate, "chord[3]" from
///   PropellerParams::Validate, "elements[12]" from the FE assembler). The layers below studies/
///   never name a case-file key; studies/ puts the section back (InputError::Within, and the
///   tables of studies/config/case_keys.hpp) so that the loader can add file:line:column.
/// Numerical outcomes (no convergence, not positive definite) are *not* exceptions: they come back
/// as an hf::Status with a message (status.hpp).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace hf {

/// Broken precondition or internal error; what() starts with file:line of the check.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A writer refused a value that is not finite (NaN or Inf): a run never writes one
/// (docs/conventions.md 7). file() is the file that was being written, field() the field, column
/// or key, where() the first bad row, element or index ("" when not applicable). The run ends with
/// status numerical_error (exit 3) and this message in summary.json.
class NonFiniteOutput : public Error {
 public:
  NonFiniteOutput(std::string file, std::string field, std::string where)
      : Error("non-finite value in " + file + ": " + field + (where.empty() ? "" : " at " + where) +
              " (a run never writes NaN or Inf)"),
        file_(std::move(file)), field_(std::move(field)), where_(std::move(where)) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& where() const { return where_; }

 private:
  std::string file_, field_, where_;
};

/// Invalid input. key() is the dotted path of the offending field relative to the object that
/// was validated ("" when unknown), e.g. "wake.revolutions", "chord[5]", "variables[0].lower".
class InputError : public std::runtime_error {
 public:
  InputError(std::string key, const std::string& message)
      : std::runtime_error(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

  /// The same error seen from the object that holds the validated one under `section`: the key
  /// becomes section + "." + key (section + key when the key starts with '[', section when the key
  /// is empty); the message is kept. Within("wake") of "revolutions" is "wake.revolutions",
  /// Within("variables") of "[2].lower" is "variables[2].lower".
  InputError Within(const std::string& section) const {
    if (section.empty()) return *this;
    if (key_.empty()) return InputError(section, what());
    return InputError(key_.front() == '[' ? section + key_ : section + "." + key_, what());
  }

 private:
  std::string key_;
};

}  // namespace hf

/// Always-on check: throws hf::Error("file:line: message") when cond is false.
/// Usage: HF_VERIFY(n > 0, "n = " << n << " must be positive");
#define HF_VERIFY(cond, msg)                                                \
  do {                                                                      \
    if (!(cond)) {                                                          \
      std::ostringstream hf_verify_os_;                                     \
      hf_verify_os_ << __FILE__ << ":" << __LINE__ << ": " << msg;          \
      throw ::hf::Error(hf_verify_os_.str());                               \
    }                                                                       \
  } while (false)

/// Input check: throws hf::InputError(key, message) when cond is false.
#define HF_INPUT_CHECK(cond, key, msg)                                      \
  do {                                                                      \
    if (!(cond)) {                                                          \
      std::ostringstream hf_input_os_;                                      \
      hf_input_os_ << msg;                                                  \
      throw ::hf::InputError((key), hf_input_os_.str());                    \
    }                                                                       \
  } while (false)

#ifdef NDEBUG
#define HF_ASSERT(cond) ((void)0)
#else
#define HF_ASSERT(cond) HF_VERIFY(cond, "assertion failed: " #cond)
#endif

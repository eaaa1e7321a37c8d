/// \file status.hpp
/// \brief Outcome of a numerical procedure: a status code and a message, never an exception.
#pragma once

#include <string>
#include <string_view>

namespace hf {

/// Status of a numerical procedure (cf. Ceres LinearSolverTerminationType, Spectra CompInfo).
enum class StatusCode {
  kOk,               ///< converged / succeeded
  kNotConverged,     ///< iteration limit reached before the tolerance
  kNotPositiveDefinite,
  kSingular,
  kInvalidInput,
  kNumericalError,   ///< NaN/Inf produced, or another numerical breakdown
  kFailure,          ///< anything else
  kInterrupted,      ///< stopped on request (Ctrl-C); what was computed is kept
};

/// Short snake_case name used in summary.json ("ok", "not_converged", ...).
constexpr std::string_view StatusName(StatusCode c) {
  switch (c) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kNotConverged: return "not_converged";
    case StatusCode::kNotPositiveDefinite: return "not_positive_definite";
    case StatusCode::kSingular: return "singular";
    case StatusCode::kInvalidInput: return "invalid_input";
    case StatusCode::kNumericalError: return "numerical_error";
    case StatusCode::kFailure: return "failure";
    case StatusCode::kInterrupted: return "interrupted";
  }
  return "failure";
}

/// A status code with a human-readable message.
struct Status {
  StatusCode code = StatusCode::kOk;
  std::string message;

  bool ok() const { return code == StatusCode::kOk; }
  static Status Ok() { return {}; }
  static Status Make(StatusCode c, std::string msg) { return {c, std::move(msg)}; }
};

}  // namespace hf

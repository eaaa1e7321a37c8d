/// \file exception_status.hpp
/// \brief Turns an exception that escaped an analysis into the Status the run ends with, so that a
/// failure after the input was accepted always ends with summary.json written and exit 3 (or 2 for an
/// input error found late), never as "internal error" with half the output (docs/conventions.md 8).
#pragma once

#include <exception>

#include "parametrization/core/status.hpp"

namespace hf {

/// The status of exception `e`:
///   hf::NonFiniteOutput -> numerical_error (its message names the file, field and element);
///   hf::InputError      -> invalid_input (its message; the caller may locate the key first);
///   std::bad_alloc      -> failure, "out of memory (std::bad_alloc)";
///   another std::exception -> failure with its what(); anything else -> failure "unknown exception".
/// `e` must not be null.
Status ExceptionStatus(const std::exception_ptr& e);

}  // namespace hf

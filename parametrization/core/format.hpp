/// \file format.hpp
/// \brief Numbers as people read them in a terminal or a log: the one formatting of the console
/// reports (files use FormatNumber of studies/config/schema.hpp, which round-trips).
#pragma once

#include <string>

namespace hf {

/// v with `digits` significant digits (std::setprecision: 0.000123457, 1.23457e+06).
std::string Fmt(double v, int digits = 5);

/// Fmt with an explicit sign (+0.08, -1.2).
std::string Signed(double v, int digits = 5);

}  // namespace hf

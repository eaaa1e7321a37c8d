/// \file finite_output.hpp
/// \brief The writers' check that a run never writes NaN or Inf (docs/conventions.md 7): a value
/// that is not finite throws hf::NonFiniteOutput naming the file, the field or column and the first
/// bad element or row; the run then ends with status numerical_error (exit 3).
///
/// A value that was deliberately not computed is written as an empty CSV cell (or a JSON null),
/// never as a number: only numbers are checked.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hf {

/// Throws NonFiniteOutput(file, field, "<item> k[, component c]") at the first non-finite value of
/// `values` (`components` values per item, interleaved; item is e.g. "point", "cell", "row").
void CheckFiniteValues(const std::string& file, const std::string& field, const std::vector<double>& values,
                       int components = 1, const std::string& item = "index");

/// Checks every cell of a CSV table (lines starting with '#' are comments, the first other line is
/// the header that names the columns). A cell that reads as a non-finite number ("nan", "inf",
/// "-nan", "1e999", any case) throws NonFiniteOutput(file, column name, "row r" (1-based data row)).
/// Empty and non-numeric cells pass.
void CheckFiniteCsv(const std::string& file, const std::string& text);

/// CheckFiniteCsv, then WriteFileAtomically: a CSV table with a NaN is never written.
void WriteCsvAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace hf

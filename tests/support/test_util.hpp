/// \file test_util.hpp
/// \brief Helpers shared by the tests: data paths, relative errors, CSV reading.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hf::test {

/// Path of a shipped data file in studies/data (geometry tables and reference curves of the cases).
std::filesystem::path StudiesData(const std::string& relative);
/// Path of a shipped case in studies/cases.
std::filesystem::path CaseFile(const std::string& name);
/// Path of a fixture or a test-only reference in tests/data.
std::filesystem::path TestData(const std::string& name);

/// The whole content of a file (empty when it cannot be read).
std::string Slurp(const std::filesystem::path& path);

/// |a - b| / max(|b|, tiny).
double RelErr(double a, double b);

/// A CSV table: '#' comment lines skipped, first non-comment line = header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Column(const std::string& name) const;     ///< -1 if absent
  std::vector<double> Numbers(const std::string& column) const;  ///< empty cells skipped as NaN
};
CsvTable ReadCsv(const std::filesystem::path& path);

}  // namespace hf::test

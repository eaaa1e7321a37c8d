#include "parametrization/core/finite_output.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "parametrization/core/atomic_file.hpp"
#include "parametrization/core/error.hpp"

namespace hf {
namespace {

/// Splits one CSV line at commas (the tables hydroflex writes do not quote cells).
std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

/// Whether the whole cell reads as a number that is not finite.
bool NonFiniteCell(const std::string& cell) {
  if (cell.empty()) return false;
  const char* begin = cell.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\r')) ++end;
  return end != begin && *end == '\0' && !std::isfinite(v);
}

}  // namespace

void CheckFiniteValues(const std::string& file, const std::string& field, const std::vector<double>& values,
                       int components, const std::string& item) {
  const std::size_t c = components > 0 ? static_cast<std::size_t>(components) : 1;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    std::string where = item + " " + std::to_string(i / c);
    if (c > 1) where += ", component " + std::to_string(i % c);
    throw NonFiniteOutput(file, field, where + " (" + (std::isnan(values[i]) ? "NaN" : "Inf") + ")");
  }
}

void CheckFiniteCsv(const std::string& file, const std::string& text) {
  std::istringstream is(text);
  std::string line;
  std::vector<std::string> header;
  bool have_header = false;
  int row = 0;
  while (std::getline(is, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (!have_header) {
      header = SplitCells(line);
      have_header = true;
      continue;
    }
    ++row;
    const std::vector<std::string> cells = SplitCells(line);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (!NonFiniteCell(cells[k])) continue;
      const std::string column = k < header.size() ? "column '" + header[k] + "'" : "column " + std::to_string(k + 1);
      throw NonFiniteOutput(file, column, "row " + std::to_string(row) + " ('" + cells[k] + "')");
    }
  }
}

void WriteCsvAtomically(const std::filesystem::path& path, const std::string& text) {
  CheckFiniteCsv(path.filename().string(), text);
  WriteFileAtomically(path, text);
}

}  // namespace hf

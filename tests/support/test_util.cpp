#include "tests/support/test_util.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hf::test {

std::filesystem::path StudiesData(const std::string& relative) {
  return std::filesystem::path(HF_STUDIES_DATA_DIR) / relative;
}
std::filesystem::path CaseFile(const std::string& name) {
  return std::filesystem::path(HF_CASES_DIR) / name;
}
std::filesystem::path TestData(const std::string& name) {
  return std::filesystem::path(HF_TEST_DATA_DIR) / name;
}

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double RelErr(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

int CsvTable::Column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::vector<double> CsvTable::Numbers(const std::string& column) const {
  int c = Column(column);
  if (c < 0) throw std::runtime_error("CSV has no column " + column);
  std::vector<double> v;
  for (const auto& r : rows) {
    if (c >= static_cast<int>(r.size()) || r[c].empty())
      v.push_back(std::numeric_limits<double>::quiet_NaN());
    else
      v.push_back(std::stod(r[c]));
  }
  return v;
}

CsvTable ReadCsv(const std::filesystem::path& path) {
  std::ifstream is(path);
  if (!is) throw std::runtime_error("cannot open " + path.string());
  CsvTable t;
  std::string line;
  bool have_header = false;
  while (std::getline(is, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (!have_header) {
      t.header = cells;
      have_header = true;
    } else {
      t.rows.push_back(cells);
    }
  }
  return t;
}

}  // namespace hf::test

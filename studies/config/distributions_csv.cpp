#include "studies/config/distributions_csv.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

#include "studies/config/key_path.hpp"
#include "studies/config/load.hpp"
#include "studies/config/scalar_text.hpp"
#include "studies/config/schema.hpp"

namespace hf::config_detail {
namespace {

/// CSV column -> schema list name, and whether the column is required.
using Columns = std::vector<std::tuple<std::string, std::string, bool>>;

/// The fields of one line, split on commas and trimmed, each with its 1-based column.
std::vector<std::pair<std::string, int>> SplitFields(const std::string& line) {
  std::vector<std::pair<std::string, int>> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto a = f.find_first_not_of(" \t");
    const auto b = f.find_last_not_of(" \t");
    fields.emplace_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1),
                        static_cast<int>(start + (a == std::string::npos ? 0 : a)) + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

/// The header line: the column names and their positions; every required column present.
void ReadHeader(const std::vector<std::pair<std::string, int>>& fields, const Columns& columns,
                const std::filesystem::path& path, int line_no, std::vector<std::string>* header,
                std::map<std::string, int>* index) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    header->push_back(fields[i].first);
    (*index)[fields[i].first] = static_cast<int>(i);
  }
  for (const auto& [col, name, required] : columns) {
    if (required && !index->count(col)) {
      std::string msg = "column '" + col + "' is missing from the header (" + Join(*header, ",") + ")";
      if (col == "tmax_c" && index->count("tmax_D")) msg += "; the file gives tmax_D: set thickness_reference: diameter";
      if (col == "tmax_D" && index->count("tmax_c")) msg += "; the file gives tmax_c: set thickness_reference: chord";
      throw ConfigError(path, line_no, 1, kDistributionsFile, msg);
    }
  }
}

/// One station: every column's value checked against the range of its inline list.
void ReadRow(const std::vector<std::pair<std::string, int>>& fields, const Columns& columns,
             const std::map<std::string, int>& index, const std::filesystem::path& path, int line_no, int station,
             Tables* t) {
  const std::string key = kDistributionsFile;
  for (const auto& [col, name, required] : columns) {
    auto it = index.find(col);
    if (it == index.end()) {
      t->text[name].push_back("0");
      continue;
    }
    const auto& [text, column] = fields[static_cast<std::size_t>(it->second)];
    const std::string at = "column '" + col + "', station " + std::to_string(station) + ": ";
    double v = 0.0;
    const NumberText parsed = ParseDoubleChecked(text, &v);
    const KeySpec& spec = *FindKey(std::string(kDistributions) + "." + name);
    // The same range as the inline list (schema.cpp), so a table cannot bring in what the case
    // could not.
    const bool finite = parsed == NumberText::kValue && std::isfinite(v);
    if (parsed == NumberText::kOverflow || (finite && !spec.InRange(v))) {
      throw ConfigError(path, line_no, column, key, at + OutOfRangeMessage(spec, text) + " (" + spec.path + ")");
    }
    if (!finite) {
      throw ConfigError(path, line_no, column, key, at + "expected a number, got '" + text + "'");
    }
    t->text[name].push_back(FormatNumber(v));
  }
}

}  // namespace

void FillNumbers(Tables& t) {
  auto num = [&](const std::string& n) {
    std::vector<double> v;
    for (const std::string& s : t.text.at(n)) v.push_back(*ParseDoubleText(s));
    return v;
  };
  t.r = num("r_over_R");
  t.chord = num("chord_over_D");
  t.pitch = num("pitch_over_D");
  t.skew = num("skew_deg");
  t.rake = num("rake_over_D");
  t.camber = num("camber_over_c");
  t.thickness = num("thickness");
}

bool ReadDistributionsCsv(const std::string& content, const std::filesystem::path& path, bool thickness_over_diameter,
                          Tables* t, std::vector<int>* lines) {
  std::istringstream in(content);
  const Columns columns = {{"r_R", "r_over_R", true},
                           {"c_D", "chord_over_D", true},
                           {"P_D", "pitch_over_D", true},
                           {"skew_deg", "skew_deg", false},
                           {"rake_D", "rake_over_D", false},
                           {thickness_over_diameter ? "tmax_D" : "tmax_c", "thickness", true},
                           {"fmax_c", "camber_over_c", false}};
  std::vector<std::string> header;
  std::map<std::string, int> index;
  for (const auto& c : columns) t->text[std::get<1>(c)];
  std::string line;
  int line_no = 0, header_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::pair<std::string, int>> fields = SplitFields(line);
    if (header.empty()) {
      header_line = line_no;
      ReadHeader(fields, columns, path, line_no, &header, &index);
      continue;
    }
    if (fields.size() != header.size()) {
      throw ConfigError(path, line_no, 1, kDistributionsFile,
                        "row has " + std::to_string(fields.size()) + " fields but the header has " +
                            std::to_string(header.size()));
    }
    ReadRow(fields, columns, index, path, line_no, static_cast<int>(lines->size()), t);
    lines->push_back(line_no);
  }
  if (header.empty()) return false;
  if (lines->size() < 2) {
    throw ConfigError(path, header_line, 1, kDistributionsFile,
                      "at least 2 stations are needed, the file gives " + std::to_string(lines->size()));
  }
  FillNumbers(*t);
  return true;
}

}  // namespace hf::config_detail

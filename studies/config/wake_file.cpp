#include "studies/config/wake_file.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "parametrization/core/error.hpp"
#include "studies/config/load.hpp"

namespace hf {

namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    out.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  return out;
}

struct Row {
  int line = 0;
  std::vector<std::string> cells;
};

}  // namespace

WakeField ReadWakeFile(const std::filesystem::path& path) {
  const std::string key = "flow.wake_file";
  std::string content;
  if (const std::string problem = ReadInputFile(path, kMaxTableFileBytes, &content); !problem.empty())
    throw ConfigError(path, 0, 0, key, "cannot open the wake file: it " + problem);
  std::istringstream in(content);
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<Row> rows;
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (header.empty()) {
      header = Split(line);
      header_line = no;
      continue;
    }
    rows.push_back({no, Split(line)});
  }
  if (header.empty()) throw ConfigError(path, 0, 0, key, "the wake file has no header line");
  std::map<std::string, int> col;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) col[header[c]] = c;
  auto need = [&](const std::string& name) {
    if (!col.count(name))
      throw ConfigError(path, header_line, 1, key, "missing column '" + name + "' in the header");
    return col.at(name);
  };
  auto number = [&](const Row& r, int c, const std::string& name) {
    if (c >= static_cast<int>(r.cells.size()) || r.cells[c].empty())
      throw ConfigError(path, r.line, 1, key, "missing value in column '" + name + "'");
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(r.cells[c], &used);
      if (used != r.cells[c].size() || !std::isfinite(v)) throw std::invalid_argument("bad");
    } catch (const std::out_of_range&) {
      v = HUGE_VAL;  // beyond the double range: refused by the range check below
    } catch (const std::exception&) {
      throw ConfigError(path, r.line, 1, key, "column '" + name + "': '" + r.cells[c] + "' is not a finite number");
    }
    // Ranges (wake_file.hpp): r/R in [0, kMaxWakeRadius], velocity fractions and harmonic
    // amplitudes at most kMaxWakeVelocity in magnitude; angles and orders are checked below.
    const bool radius = name == "r_over_R";
    const bool velocity = name == "v_x" || name == "v_t" || name == "v_r" || name == "cos" || name == "sin";
    if ((radius && !(v >= 0 && v <= kMaxWakeRadius)) || (velocity && !(std::abs(v) <= kMaxWakeVelocity))) {
      std::ostringstream os;
      os << "column '" << name << "': " << r.cells[c] << " is outside the allowed range ";
      if (radius) {
        os << "[0, " << kMaxWakeRadius << "] (r/R)";
      } else {
        os << "[-" << kMaxWakeVelocity << ", " << kMaxWakeVelocity << "] (fraction of J n D)";
      }
      throw ConfigError(path, r.line, 1, key, os.str());
    }
    return v;
  };
  if (rows.empty()) throw ConfigError(path, header_line, 1, key, "the wake file has no data rows");
  try {
    if (col.count("angle_deg")) {
      const int cr = need("r_over_R"), ca = need("angle_deg"), cx = need("v_x");
      const int ct = col.count("v_t") ? col.at("v_t") : -1, cv = col.count("v_r") ? col.at("v_r") : -1;
      std::map<double, std::map<double, std::array<double, 3>>> grid;
      for (const Row& r : rows) {
        const double rr = number(r, cr, "r_over_R"), a = number(r, ca, "angle_deg");
        if (a < 0 || a > 360) throw ConfigError(path, r.line, 1, key, "angle_deg must lie in [0, 360]");
        std::array<double, 3> v{number(r, cx, "v_x"), ct >= 0 ? number(r, ct, "v_t") : 0.0,
                                cv >= 0 ? number(r, cv, "v_r") : 0.0};
        if (!grid[rr].emplace(a, v).second)
          throw ConfigError(path, r.line, 1, key, "duplicate (r_over_R, angle_deg) row");
      }
      std::vector<double> radii, angles;
      {
        std::set<double> all;  // the union over the radii: a missing pair is then named
        for (const auto& [rr, by_angle] : grid)
          for (const auto& [a, v] : by_angle) all.insert(a);
        angles.assign(all.begin(), all.end());
      }
      for (const auto& [rr, by_angle] : grid) {
        radii.push_back(rr);
        for (double a : angles)
          if (!by_angle.count(a)) {
            std::ostringstream os;
            os << "no value at r/R = " << rr << ", angle " << a << " deg: every radius needs the same angles";
            throw ConfigError(path, 0, 0, key, os.str());
          }
        if (by_angle.size() != angles.size()) {
          std::ostringstream os;
          os << "r/R = " << rr << " has " << by_angle.size() << " angles, r/R = " << radii.front() << " has "
             << angles.size();
          throw ConfigError(path, 0, 0, key, os.str());
        }
      }
      std::array<Eigen::MatrixXd, 3> values;
      for (int c = 0; c < 3; ++c) {
        values[c].resize(static_cast<Eigen::Index>(radii.size()), static_cast<Eigen::Index>(angles.size()));
        for (std::size_t i = 0; i < radii.size(); ++i)
          for (std::size_t j = 0; j < angles.size(); ++j) values[c](i, j) = grid[radii[i]][angles[j]][c];
      }
      return WakeField::FromGrid(radii, angles, values);
    }
    const int cr = need("r_over_R"), cc = need("component"), ck = need("order"), cco = need("cos"), csi = need("sin");
    std::map<double, std::array<std::map<int, std::pair<double, double>>, 3>> terms;
    for (const Row& r : rows) {
      const double rr = number(r, cr, "r_over_R");
      const std::string comp = cc < static_cast<int>(r.cells.size()) ? r.cells[cc] : "";
      const int c = comp == "v_x" ? 0 : comp == "v_t" ? 1 : comp == "v_r" ? 2 : -1;
      if (c < 0) throw ConfigError(path, r.line, 1, key, "component '" + comp + "' is not one of v_x, v_t, v_r");
      const double k = number(r, ck, "order");
      if (k < 0 || k != std::floor(k) || k > 200)
        throw ConfigError(path, r.line, 1, key, "order must be an integer in [0, 200]");
      if (!terms[rr][c].emplace(static_cast<int>(k), std::make_pair(number(r, cco, "cos"), number(r, csi, "sin"))).second)
        throw ConfigError(path, r.line, 1, key, "duplicate (r_over_R, component, order) row");
    }
    std::vector<double> radii;
    std::array<std::vector<WakeHarmonics>, 3> h;
    for (const auto& [rr, comps] : terms) {
      radii.push_back(rr);
      for (int c = 0; c < 3; ++c) {
        WakeHarmonics w;
        int kmax = 0;
        for (const auto& [k, ab] : comps[c]) kmax = std::max(kmax, k);
        w.a.assign(kmax + 1, 0.0);
        w.b.assign(kmax + 1, 0.0);
        for (const auto& [k, ab] : comps[c]) {
          w.a[k] = ab.first;
          w.b[k] = ab.second;
        }
        h[c].push_back(w);
      }
    }
    return WakeField::FromHarmonics(radii, h);
  } catch (const InputError& e) {
    throw ConfigError(path, 0, 0, key, e.what());
  }
}

}  // namespace hf

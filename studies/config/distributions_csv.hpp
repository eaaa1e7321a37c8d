/// \file distributions_csv.hpp
/// \brief The radial tables of a propeller (inline lists or geometry.propeller.distributions_file)
/// and the reader of that CSV file. Internal to the loader (load.hpp).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hf::config_detail {

/// Radial tables of a propeller, whether inline or from the CSV file.
struct Tables {
  std::vector<double> r, chord, pitch, skew, rake, camber, thickness;
  std::map<std::string, std::vector<std::string>> text;  // schema leaf name -> value texts
};

/// Fills the numbers of `t` from its texts (already checked).
void FillNumbers(Tables& t);

/// Reads the text `content` of the distributions file `path` (columns r_R, c_D, P_D, optional
/// skew_deg, rake_D, fmax_c, and tmax_c or tmax_D as `thickness_over_diameter` says; '#' comments)
/// into `t` and the 1-based line of each station into `lines`. Returns false when the file holds no
/// header line (the caller reports that at its key); throws ConfigError at the file's line and
/// column for a missing column, a short row, a value that is not a number or outside the range of
/// its inline list, and fewer than 2 stations.
bool ReadDistributionsCsv(const std::string& content, const std::filesystem::path& path, bool thickness_over_diameter,
                          Tables* t, std::vector<int>* lines);

}  // namespace hf::config_detail

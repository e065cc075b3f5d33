#pragma once
// Helpers for reading the published data in tests/data (two-column CSV, '#' citation lines, no header row).
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace seastrip::validation {

inline std::vector<std::pair<double, double>> read_curve(const std::string& relative_path) {
  const std::string path = std::string(SEASTRIP_DATA_DIR) + "/" + relative_path;
  std::ifstream file(path);
  std::vector<std::pair<double, double>> curve;
  std::string line;
  while (std::getline(file, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double x = 0.0;
    double y = 0.0;
    if (fields >> x >> y) curve.emplace_back(x, y);
  }
  return curve;
}

}  // namespace seastrip::validation

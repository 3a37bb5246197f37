// The channels of a BVH file's MOTION section as numbers, for tests that look at the curves a tool plots.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace coverbal::test {

// Every frame's rotation channels in the file's order (degrees), the root's three position channels left
// out.
inline std::vector<std::vector<double>> rotation_channels(const std::string& bvh) {
  std::vector<std::vector<double>> rows;
  const std::size_t at = bvh.find("Frame Time:");
  if (at == std::string::npos) return rows;
  std::istringstream in(bvh.substr(at));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::vector<double> row;
    for (double v; l >> v;) row.push_back(v);
    if (row.size() > 3) rows.emplace_back(row.begin() + 3, row.end());
  }
  return rows;
}

// The largest change of any rotation channel from one frame to the next (degrees).
inline double largest_rotation_step(const std::vector<std::vector<double>>& rows) {
  double step = 0.0;
  for (std::size_t f = 1; f < rows.size(); ++f)
    for (std::size_t k = 0; k < rows[f].size() && k < rows[f - 1].size(); ++k)
      step = std::max(step, std::abs(rows[f][k] - rows[f - 1][k]));
  return step;
}

}  // namespace coverbal::test

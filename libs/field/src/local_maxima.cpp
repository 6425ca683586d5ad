#include "swarm/field/local_maxima.hpp"

#include <algorithm>

#include "swarm/field/grid_field.hpp"

namespace swarm::field {

std::vector<LocalMaximum> find_local_maxima(const Field& field, double step_mm) {
  const GridGeometry g = GridGeometry::spanning(field.bounds(), step_mm);
  const int nx = g.nx, ny = g.ny;
  std::vector<double> v(static_cast<std::size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix)
      v[static_cast<std::size_t>(iy) * nx + ix] = field.rssi_dbm(g.node_mm(ix, iy));
  }
  std::vector<char> seen(v.size(), 0);
  std::vector<int> stack, plateau;
  std::vector<LocalMaximum> maxima;
  for (std::size_t start = 0; start < v.size(); ++start) {
    if (seen[start]) continue;
    // Flood the plateau of equal values around `start`, noting whether any neighbour is higher.
    const double level = v[start];
    bool is_max = true;
    plateau.clear();
    stack.assign(1, static_cast<int>(start));
    seen[start] = 1;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      plateau.push_back(c);
      const int cx = c % nx, cy = c / nx;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= nx || y >= ny) continue;
          const int n = y * nx + x;
          if (v[n] > level) {
            is_max = false;
          } else if (v[n] == level && !seen[n]) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
      }
    }
    if (is_max) {
      // Report the plateau's node nearest to its centroid (as GridField::argmax_mm() does).
      auto node = [&](int c) { return g.node_mm(c % nx, c / nx); };
      Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
      for (int c : plateau) centroid += node(c);
      centroid /= static_cast<double>(plateau.size());
      int middle = plateau.front();
      for (int c : plateau) {
        if ((node(c) - centroid).squaredNorm() < (node(middle) - centroid).squaredNorm())
          middle = c;
      }
      maxima.push_back({node(middle), level, static_cast<int>(plateau.size())});
    }
  }
  std::stable_sort(maxima.begin(), maxima.end(), [](const LocalMaximum& a, const LocalMaximum& b) {
    return a.value_dbm > b.value_dbm;
  });
  return maxima;
}

int count_local_maxima(const Field& field, double step_mm) {
  return static_cast<int>(find_local_maxima(field, step_mm).size());
}

}  // namespace swarm::field

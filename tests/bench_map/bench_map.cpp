// Speed of planning on floor maps (issue 24's goals): reading and inflating the flat's map, then
// one iteration's paths: 5 robots on the flat (goal < 5 ms), 100 robots on a synthetic 50 m x 50 m
// floor of rooms (goal < 100 ms). A robot's target is a PSO-like step (up to 600 mm, or across the
// whole floor with --far) from a random free start; a target on a blocked cell is moved to the
// nearest free cell of the start's region first, as the planner does. The baseline, timed in the
// same run on the same pairs: 8-connected A* between cell centres (what a grid planner without
// any-angle moves gives), with the length of both paths. Prints figures; never fails on time.
// swarm-bench-map [--iterations N] [--far] [--map FILE.yaml]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <random>
#include <vector>

#include "swarm/map/grid_path.hpp"
#include "swarm/map/map_file.hpp"

namespace {

using swarm::map::Cell;
using swarm::map::CellIndex;
using swarm::map::GridPlanner;
using swarm::map::InflatedGrid;
using swarm::map::OccupancyGrid;
using V = Eigen::Vector2d;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// 50 m x 50 m of 5 m rooms at 40 mm cells: walls 120 mm thick, one 900 mm door in each wall
/// between neighbouring rooms, at a seeded place along it.
OccupancyGrid floor_of_rooms(std::uint32_t seed) {
  const int n = 1250;
  const int room = 125;
  const int wall = 3;
  const int door = 23;
  std::vector<Cell> cells(static_cast<std::size_t>(n) * n, Cell::kFree);
  auto set = [&](int c, int r) {
    if (c >= 0 && r >= 0 && c < n && r < n)
      cells[static_cast<std::size_t>(r) * n + c] = Cell::kOccupied;
  };
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> where(10, room - door - 10);
  for (int k = 1; k < n / room; ++k) {
    for (int block = 0; block < n / room; ++block) {
      const int door_v = block * room + where(rng);  // door in the vertical wall at x = k * room
      const int door_h = block * room + where(rng);  // door in the horizontal wall at y = k * room
      for (int t = block * room; t < (block + 1) * room; ++t) {
        for (int w = 0; w < wall; ++w) {
          if (t < door_v || t >= door_v + door) set(k * room + w, t);
          if (t < door_h || t >= door_h + door) set(t, k * room + w);
        }
      }
    }
  }
  return OccupancyGrid(n, n, 40.0, V::Zero(), std::move(cells));
}

/// 8-connected A* between cell centres, no corner cutting: the baseline. Returns the length.
class GridAStar {
 public:
  explicit GridAStar(const InflatedGrid& g)
      : g_(g), dist_(g.grid().cells().size()), stamp_(g.grid().cells().size(), 0) {}

  double length(CellIndex a, CellIndex b) {
    ++gen_;
    const OccupancyGrid& grid = g_.grid();
    auto h = [&](CellIndex c) {
      const double dx = std::abs(c.col - b.col), dy = std::abs(c.row - b.row);
      return grid.resolution_mm() * (std::max(dx, dy) + (std::sqrt(2.0) - 1) * std::min(dx, dy));
    };
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    auto d = [&](std::size_t i) -> double& {
      if (stamp_[i] != gen_) {
        stamp_[i] = gen_;
        dist_[i] = std::numeric_limits<double>::infinity();
      }
      return dist_[i];
    };
    d(grid.index(a)) = 0;
    open.push({h(a), grid.index(a)});
    static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    while (!open.empty()) {
      const auto [f, i] = open.top();
      open.pop();
      const CellIndex c = grid.cell_at_index(i);
      const double gc = d(i);
      if (f > gc + h(c) + 1e-9) continue;
      if (c == b) return gc;
      for (int k = 0; k < 8; ++k) {
        const CellIndex nb{c.col + kDx[k], c.row + kDy[k]};
        if (g_.blocked(nb)) continue;
        if (k >= 4 && (g_.blocked({c.col + kDx[k], c.row}) || g_.blocked({c.col, c.row + kDy[k]})))
          continue;
        const double nd = gc + grid.resolution_mm() * (k >= 4 ? std::sqrt(2.0) : 1.0);
        double& dn = d(grid.index(nb));
        if (nd < dn) {
          dn = nd;
          open.push({nd + h(nb), grid.index(nb)});
        }
      }
    }
    return std::numeric_limits<double>::infinity();
  }

 private:
  const InflatedGrid& g_;
  std::vector<double> dist_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t gen_ = 0;
};

struct Figures {
  std::vector<double> iteration_ms, baseline_ms;
  double length = 0, baseline_length = 0, straight = 0;
  std::size_t paths = 0, corners = 0;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

Figures run(const InflatedGrid& g, int robots, int iterations, bool far, std::uint32_t seed) {
  const OccupancyGrid& grid = g.grid();
  std::vector<std::size_t> floor;
  for (std::size_t i = 0; i < grid.cells().size(); ++i) {
    if (g.region_of(grid.cell_at_index(i)) == 0) floor.push_back(i);
  }
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, floor.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GridPlanner planner(g);
  GridAStar astar(g);
  Figures out;
  for (int it = 0; it < iterations; ++it) {
    std::vector<std::pair<V, V>> pairs;
    for (int r = 0; r < robots; ++r) {
      const V a = grid.centre_of(grid.cell_at_index(floor[pick(rng)]));
      V b;
      if (far) {
        b = grid.centre_of(grid.cell_at_index(floor[pick(rng)]));
      } else {
        const double angle = 2 * 3.14159265358979 * unit(rng);
        b = a + 600.0 * unit(rng) * V(std::cos(angle), std::sin(angle));
      }
      pairs.push_back({a, b});
    }
    std::vector<V> goals;
    const auto t0 = Clock::now();
    for (const auto& [a, b] : pairs) {
      const V goal = g.region_of(b) == 0 ? b : *g.nearest_in_region(b, 0);
      goals.push_back(goal);
      const auto path = planner.path(a, goal);
      if (!path) continue;
      out.length += swarm::map::path_length(*path);
      out.corners += path->size() - 2;
      ++out.paths;
    }
    out.iteration_ms.push_back(ms_since(t0));
    const auto t1 = Clock::now();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      out.baseline_length += astar.length(*grid.cell_of(pairs[k].first), *grid.cell_of(goals[k]));
      out.straight += (goals[k] - pairs[k].first).norm();
    }
    out.baseline_ms.push_back(ms_since(t1));
  }
  return out;
}

void print(const char* what, int robots, const Figures& f, double goal_ms) {
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  std::printf("%s, %d robots, %zu iterations:\n", what, robots, f.iteration_ms.size());
  std::printf(
      "  Lazy Theta*:     mean %.3f ms  median %.3f  p95 %.3f  max %.3f per iteration"
      "  (goal < %.0f ms)\n",
      mean(f.iteration_ms), percentile(f.iteration_ms, 0.5), percentile(f.iteration_ms, 0.95),
      percentile(f.iteration_ms, 1.0), goal_ms);
  std::printf("  baseline 8-A*:   mean %.3f ms  median %.3f  p95 %.3f  max %.3f per iteration\n",
              mean(f.baseline_ms), percentile(f.baseline_ms, 0.5), percentile(f.baseline_ms, 0.95),
              percentile(f.baseline_ms, 1.0));
  std::printf(
      "  path length: Theta* %.0f mm, 8-A* %.0f mm (%.1f %% longer), straight %.0f mm;"
      " %.2f corners a path\n",
      f.length, f.baseline_length, 100.0 * (f.baseline_length / f.length - 1.0), f.straight,
      static_cast<double>(f.corners) / static_cast<double>(std::max<std::size_t>(1, f.paths)));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "Planning on floor maps: the flat's map and a 50 m x 50 m floor of rooms, against "
      "8-connected A* on the same grids. Prints figures; never fails on time.");
  int iterations = 200;
  bool far = false;
  std::string map_path = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";
  app.add_option("--iterations", iterations, "iterations timed per floor")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--far", far,
               "targets anywhere on the floor instead of PSO-like steps of <= 600 mm");
  app.add_option("--map", map_path, "the map_server YAML of the small floor");
  CLI11_PARSE(app, argc, argv);
  try {
    auto t0 = Clock::now();
    const swarm::map::MapFile map = swarm::map::load_map_file(map_path);
    const double read_ms = ms_since(t0);
    t0 = Clock::now();
    const InflatedGrid flat(map.grid, {80.0, -1.0, map.unknown_is_free});
    const double inflate_ms = ms_since(t0);
    std::printf(
        "%s: %d x %d cells of %.0f mm; read %.2f ms, inflated by %.1f mm in %.2f ms; "
        "%zu free cells, %zu regions (largest %zu)\n",
        map_path.c_str(), map.grid.width(), map.grid.height(), map.grid.resolution_mm(), read_ms,
        flat.inflation_mm(), inflate_ms, flat.free_cell_count(), flat.region_count(),
        flat.region_size(0));
    print(far ? "flat, targets anywhere" : "flat, PSO-like steps", 5,
          run(flat, 5, iterations, far, 1), 5.0);
    t0 = Clock::now();
    const InflatedGrid rooms(floor_of_rooms(2), {80.0, -1.0, false});
    std::printf(
        "floor of rooms: 1250 x 1250 cells of 40 mm, built and inflated in %.1f ms; %zu "
        "regions (largest %zu)\n",
        ms_since(t0), rooms.region_count(), rooms.region_size(0));
    print(far ? "rooms, targets anywhere" : "rooms, PSO-like steps", 100,
          run(rooms, 100, std::max(1, iterations / 10), far, 2), 100.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-bench-map: %s\n", e.what());
    return 2;
  }
  return 0;
}

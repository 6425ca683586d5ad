// Speed of one PSO iteration's planning (issue 4, section 5; issue 13): 5 to 1000 robots among 10
// obstacles, robots of radius 80 mm, collision avoidance on. Up to 100 robots the arena is 5 m x
// 5 m; a larger swarm gets the same map scaled up so that the robots are as dense as 100 in 5 m x
// 5 m (1000 robots: 15.8 m x 15.8 m, the same 10 obstacles scaled alike), since 1000 discs of
// 80 mm radius cannot even stand apart in 5 m x 5 m. Targets are PSO-like steps (up to 600 mm in
// a random direction) from random collision-free starts; each sample is a fresh seeded scenario,
// timed as the best of three identical runs. Prints mean / median / p95 / max per robot count and
// how the cost grows; the targets (< 1 ms at 12 robots, < 20 ms at 100, < 50 ms at 1000) are
// printed, never enforced. Also the makespan of each iteration's moves at 200 mm/s, one robot at
// a time (the paper) against parallel slots (robots whose drives keep 2R apart move at once,
// swarm/planning/repairs.hpp), and what the parallel slots cost to compute.
// swarm-bench-planning [--robots 5,12,50,100,250,1000] [--samples N]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "swarm/planning/plan.hpp"
#include "swarm/planning/repairs.hpp"

namespace {

using swarm::planning::MoveMode;
using swarm::planning::ObstacleMap;
using swarm::planning::PlanningOptions;
using swarm::planning::PlanningProblem;
using swarm::planning::Polygon;
using swarm::planning::StaticStrategy;
using swarm::planning::SwarmMoves;
using V = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

double u01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Ten obstacles: boxes, walls, an L, a U, a triangle and a hexagon spread around the 5 m arena.
std::vector<Polygon> ten_obstacles() {
  auto box = [](double x0, double y0, double x1, double y1, const char* name) {
    return swarm::planning::rectangle(x0, y0, x1, y1, name);
  };
  std::vector<Polygon> out = {
      box(600, 600, 1000, 1000, "box sw"),
      box(4000, 600, 4400, 900, "box se"),
      box(700, 3900, 1500, 4050, "wall nw"),
      box(3900, 3700, 4050, 4500, "wall ne"),
      box(2300, 700, 2700, 800, "wall s"),
      Polygon{"L",
              {{1500, 1800}, {2000, 1800}, {2000, 1950}, {1650, 1950}, {1650, 2400}, {1500, 2400}}},
      Polygon{"U",
              {{3000, 2800},
               {3600, 2800},
               {3600, 3300},
               {3450, 3300},
               {3450, 2950},
               {3150, 2950},
               {3150, 3300},
               {3000, 3300}}},
      Polygon{"triangle", {{1000, 2900}, {1500, 2900}, {1250, 3300}}},
      Polygon{"hexagon", {}},
      box(3300, 1500, 3700, 1700, "box e"),
  };
  for (int k = 0; k < 6; ++k) {
    const double a = kPi * k / 3.0;
    out[8].vertices_mm.push_back(V(2300, 3900) + 220.0 * V(std::cos(a), std::sin(a)));
  }
  return out;
}

struct Figures {
  double mean_ms, median_ms, p95_ms, max_ms, sequential_share;
  double one_by_one_s, parallel_s;  ///< mean makespan of the moves at kSpeedMmS
  double slots_ms;                  ///< mean time to compute the parallel slots
};

constexpr double kSpeedMmS = 200.0;  // the sim gateway's default top speed

/// Side of the arena for `robots`: 5 m up to 100 robots, then as dense as 100 in 5 m x 5 m.
double arena_side_mm(int robots) { return 5000.0 * std::sqrt(std::max(1.0, robots / 100.0)); }

/// The ten obstacles in a square arena of `side` (the 5 m map scaled by side / 5 m).
ObstacleMap scaled_map(double side) {
  const double s = side / 5000.0;
  std::vector<Polygon> obstacles = ten_obstacles();
  for (auto& o : obstacles) {
    for (auto& v : o.vertices_mm) v *= s;
  }
  return ObstacleMap(swarm::planning::rectangle(0, 0, side, side), std::move(obstacles), "bench");
}

Figures measure(const PlanningProblem& problem, int robots, int samples, double side) {
  std::vector<double> ms;
  int sequential = 0;
  double one_by_one_s = 0.0, parallel_s = 0.0, slots_ms = 0.0;
  const V centre(side / 2, side / 2);
  const auto sample = [centre](const V& p) {
    return -30.0 - 20.0 * std::log10(1.0 + (p - centre).norm() / 1000.0);
  };
  for (int s = 0; s < samples; ++s) {
    std::mt19937_64 setup(1000003ull * static_cast<std::uint64_t>(robots) +
                          static_cast<std::uint64_t>(s));
    std::vector<V> starts;
    while (static_cast<int>(starts.size()) < robots) {
      const V p(side * u01(setup), side * u01(setup));
      if (!problem.point_is_free(p)) continue;
      bool ok = true;
      for (const auto& q : starts) ok = ok && (p - q).norm() >= 161.0;
      if (ok) starts.push_back(p);
    }
    std::vector<V> targets;
    for (const auto& p : starts) {
      const double a = 2 * kPi * u01(setup);
      targets.push_back(p + 600.0 * u01(setup) * V(std::cos(a), std::sin(a)));
    }
    // Best of three identical runs (same seed, same plan): the machine is shared, and a run the
    // scheduler preempted says nothing about the planner.
    double best = 1e300;
    for (int repeat = 0; repeat < 3; ++repeat) {
      swarm::planning::Rng rng(static_cast<std::uint64_t>(s));
      const auto t0 = std::chrono::steady_clock::now();
      const SwarmMoves plan =
          swarm::planning::plan_iteration(problem, starts, targets, sample, rng);
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
      if (repeat > 0) continue;
      sequential += plan.mode == MoveMode::kSequential;
      const std::vector<char> moves(starts.size(), 1);
      const double two_r = 2.0 * problem.options().robot_radius_mm;
      const auto one = swarm::planning::one_turn_per_robot(plan, moves, two_r);
      const auto t2 = std::chrono::steady_clock::now();
      const auto par = swarm::planning::one_turn_per_robot(plan, moves, two_r,
                                                           swarm::planning::SlotRule::kParallel);
      slots_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t2).count();
      one_by_one_s += swarm::planning::slot_makespan_s(one, kSpeedMmS);
      parallel_s += swarm::planning::slot_makespan_s(par, kSpeedMmS);
    }
    ms.push_back(best);
  }
  std::sort(ms.begin(), ms.end());
  double sum = 0;
  for (double x : ms) sum += x;
  const auto at = [&ms](double q) {
    return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))];
  };
  return {sum / static_cast<double>(ms.size()),
          at(0.5),
          at(0.95),
          ms.back(),
          static_cast<double>(sequential) / samples,
          one_by_one_s / samples,
          parallel_s / samples,
          slots_ms / samples};
}

/// Samples per robot count unless --samples says: fewer for the large swarms, whose plans take
/// long.
int default_samples(int robots) {
  return robots <= 12 ? 400 : robots <= 100 ? 100 : robots <= 250 ? 20 : 5;
}

double mean_at(const std::vector<std::pair<int, double>>& means, int robots) {
  for (const auto& [n, m] : means) {
    if (n == robots) return m;
  }
  return NAN;
}

void print_growth(const std::vector<std::pair<int, double>>& means, int from, int to) {
  const double a = mean_at(means, from), b = mean_at(means, to);
  if (std::isnan(a) || std::isnan(b)) return;
  std::printf("  growth %d -> %d robots: x%.1f in time for x%.1f robots (exponent %.2f)\n", from,
              to, b / a, static_cast<double>(to) / from,
              std::log(b / a) / std::log(static_cast<double>(to) / from));
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured, also in a pipe
  CLI::App app{
      "Time of one PSO iteration's planning (10 obstacles, R = 80 mm, collision avoidance on) "
      "per swarm size and strategy. Prints figures; asserts nothing."};
  std::vector<int> robot_counts{5, 12, 50, 100, 250, 1000};
  int samples = 0;
  app.add_option("--robots", robot_counts, "swarm sizes (1-1024 each)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--samples", samples,
                 "scenarios per swarm size (default: 400 up to 12 robots, 100 up to 100, "
                 "20 up to 250, 5 beyond)")
      ->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);
  std::printf(
      "swarm-bench-planning: one iteration's planning, 10 obstacles, R = 80 mm; 5 m x 5 m up to "
      "100 robots,\n"
      "beyond that the same map scaled to keep the density of 100 robots in 5 m x 5 m\n");
  std::printf(
      "targets: < 1 ms at 12 robots, < 20 ms at 100, < 50 ms at 1000 (strategy 1, collision "
      "avoidance on)\n\n");
  for (StaticStrategy strategy :
       {StaticStrategy::kStrategy1, StaticStrategy::kStrategy2, StaticStrategy::kNone}) {
    PlanningOptions o;
    o.strategy = strategy;
    std::printf("strategy %s\n", swarm::planning::to_string(strategy).c_str());
    std::printf(
        "  robots  arena m  samples   mean ms  median ms   p95 ms    max ms  sequential  "
        "mean/mean(first)  makespan s: one by one  parallel  (slots ms)\n");
    std::vector<std::pair<int, double>> means;
    for (int robots : robot_counts) {
      const double side = arena_side_mm(robots);
      const ObstacleMap map = scaled_map(side);
      const PlanningProblem problem(map, o);
      const int n = samples > 0 ? samples : default_samples(robots);
      const Figures f = measure(problem, robots, n, side);
      means.emplace_back(robots, f.mean_ms);
      std::printf(
          "  %6d  %7.1f  %7d  %8.3f  %9.3f  %7.3f  %8.3f  %9.0f%%  %16.1f  %22.1f  %8.1f  %11.3f\n",
          robots, side / 1000.0, n, f.mean_ms, f.median_ms, f.p95_ms, f.max_ms,
          100.0 * f.sequential_share, f.mean_ms / means.front().second, f.one_by_one_s,
          f.parallel_s, f.slots_ms);
    }
    print_growth(means, 12, 100);
    print_growth(means, 100, 1000);
    std::printf("\n");
  }
  return 0;
}

// swarm-bench-table4 [--quick] [FILE]: times the Table IV experiment file (default
// deploy/experiments/paper-table4.json) with one and two threads, CPU and wall time, and
// replays every run once more single-threaded to count what the obstacle strategies did.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/obstacle_mover.hpp"
#include "swarm/experiment/runner.hpp"

using namespace swarm::experiment;

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Counts, per move, the decisions and the straight displacement |executed - previous|.
class CountingMover final : public Mover {
 public:
  explicit CountingMover(const ExperimentSet& s) : inner_(s.planning, s.rssi_resolution_db) {}
  void place(std::vector<Eigen::Vector2d>& initial) override { inner_.place(initial); }
  void begin_run(std::uint64_t seed, const std::vector<Eigen::Vector2d>& initial) override {
    inner_.begin_run(seed, initial);
  }
  void move(const MoveRequest& r, const swarm::field::Field& f, MoveOutcome& out) override {
    inner_.move(r, f, out);
    r.active.for_each([&](int k) {
      ++moves;
      displacement_mm += (out.executed[k] - (*r.from)[k]).norm();
      driven_mm += out.distance_mm[k];
      const auto d = inner_.last_plan().robots[static_cast<std::size_t>(k)].decision;
      if (d != swarm::planning::StaticDecision::kClear) ++hits;
    });
  }
  ObstacleMover inner_;
  long long moves = 0, hits = 0;
  double displacement_mm = 0.0, driven_mm = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string file = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/paper-table4.json";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::printf(
          "swarm-bench-table4 [--quick] [FILE]: times the Table IV experiment file (default "
          "deploy/experiments/paper-table4.json) with one and two threads, CPU and wall time, and "
          "counts what the obstacle strategies did; --quick: 50 runs per set. Prints figures, "
          "asserts nothing.\n");
      return 0;
    }
    if (a == "--quick") {
      quick = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "swarm-bench-table4: error: unknown option '%s' (see --help)\n",
                   a.c_str());
      return 2;
    } else {
      file = a;
    }
  }
  try {
    const ExperimentFile f = load_experiment(file);
    std::printf("%s\n", f.title.c_str());
    std::printf("%-4s %-40s %6s %10s %10s %10s %10s\n", "set", "label", "runs", "1 thr wall",
                "1 thr CPU", "2 thr wall", "2 thr CPU");
    double total1 = 0, total2 = 0, cpu1 = 0, cpu2 = 0;
    for (const auto& s : f.sets) {
      const int runs = quick ? 50 : s.runs;
      double wall[2], cpu[2];
      for (int t = 1; t <= 2; ++t) {
        RunOptions o;
        o.threads = t;
        o.movers = movers_for(s);
        o.rssi_resolution_db = s.rssi_resolution_db;
        const double c0 = cpu_seconds();
        const auto w0 = std::chrono::steady_clock::now();
        run_many(s.params, *f.field, s.seed, runs, o);
        wall[t - 1] = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        cpu[t - 1] = cpu_seconds() - c0;
      }
      total1 += wall[0];
      total2 += wall[1];
      cpu1 += cpu[0];
      cpu2 += cpu[1];
      std::printf("%-4d %-40s %6d %10.3f %10.3f %10.3f %10.3f\n", s.id, s.label.c_str(), runs,
                  wall[0], cpu[0], wall[1], cpu[1]);
    }
    std::printf("all  %-40s %6s %10.3f %10.3f %10.3f %10.3f\n\n", "", "", total1, cpu1, total2,
                cpu2);

    std::printf("%-4s %10s %12s %14s %16s %12s\n", "set", "hit rate", "relocated", "avgTotalD",
                "straight-line D", "extra/run");
    for (const auto& s : f.sets) {
      if (!s.planning) continue;
      const int runs = quick ? 50 : s.runs;
      auto owned = std::make_unique<CountingMover>(s);
      CountingMover* c = owned.get();
      RunWorkspace ws(s.params, *f.field, std::move(owned), s.rssi_resolution_db);
      long long extra = 0;
      for (int r = 0; r < runs; ++r) {
        const RunResult res = ws.run(swarm::pso::run_seed(s.seed, static_cast<std::uint64_t>(r)));
        extra += res.samples - s.params.swarm_size * (res.iterations + 1);
      }
      std::printf("%-4d %9.2f%% %12.3f %14.0f %16.0f %12.1f\n", s.id,
                  100.0 * static_cast<double>(c->hits) / static_cast<double>(c->moves),
                  static_cast<double>(c->inner_.relocated_placements()) / runs, c->driven_mm / runs,
                  c->displacement_mm / runs, static_cast<double>(extra) / runs);
    }
    std::printf(
        "(hit rate: moves whose PSO step hit an obstacle; relocated: robots per run whose "
        "initial draw was not free; straight-line D: sum of |executed - previous| per "
        "run)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarm-bench-table4: error: %s\n", e.what());
    return 2;
  }
  return 0;
}

// swarm-bench-pso: speed of the PSO engine, printed, never asserted.
//  1. Against pagmo2's pso, single-threaded, on the same field (the default map), the same swarm
//     size and the same number of evaluations per run: constriction PSO (pagmo variant 5, the
//     canonical constriction factor, gbest topology; ours phi = 4.1, full topology), v_max 10 % of
//     the side in both, no stall termination in ours so both do exactly gen + 1 swarm evaluations.
//     Ours twice: the engine's ask/tell loop with the field read through the Field interface
//     (what pagmo's problem does: the same virtual call per evaluation), and the experiment
//     tool's RunWorkspace (which adds the Mover and the TotalD bookkeeping of a Monte-Carlo run).
//  2. The paper's 17 sets x 1000 runs (deploy/experiments/paper-table*.json), wall time with all
//     cores and with one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/synthetic.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The RSSI field as a pagmo problem: minimise -RSSI over the field's bounds.
struct RssiProblem {
  const swarm::field::Field* field = nullptr;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {-field->rssi_dbm(Eigen::Vector2d(x[0], x[1]))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const auto b = field->bounds();
    return {{b.min_x_mm, b.min_y_mm}, {b.max_x_mm, b.max_y_mm}};
  }
};

}  // namespace

// CPU time of this thread: on a shared machine a descheduled benchmark does not count as slow.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Timing {
  double best_cpu = 1e300;  // fastest round, CPU seconds
  double best_wall = 1e300;
};

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const swarm::field::FieldPtr field = swarm::field::default_map();
  const int swarm_size = 5;
  const unsigned generations = 50;
  const int runs = quick ? 50 : 1000;  // per round
  const int rounds = quick ? 1 : 7;    // alternating; the fastest round of each counts
  const double phi = 4.1;
  const double k = swarm::pso::constriction_k(phi);
  std::printf("field: %s\n", field->describe().c_str());
  std::printf(
      "per run: %d particles, %u iterations, %d evaluations; %d rounds of %d runs each, "
      "1 thread, best round counts\n",
      swarm_size, generations, swarm_size * (static_cast<int>(generations) + 1), rounds, runs);

  const pagmo::problem prob{RssiProblem{field.get()}};
  swarm::pso::Params params = swarm::pso::Params::constriction_factor(phi, 500.0);
  params.swarm_size = swarm_size;
  params.max_iterations = static_cast<int>(generations);
  params.stall_iterations = static_cast<int>(generations) + 1;  // never: fixed evaluations
  swarm::experiment::RunWorkspace ws(params, *field, nullptr);

  swarm::pso::Engine engine(params, swarm::experiment::search_box(*field), 0);

  Timing pagmo_t, ours_t, engine_t;
  double pagmo_best = 0.0, ours_best = 0.0, engine_best = 0.0;
  long long ours_evals = 0, engine_evals = 0;
  for (int round = 0; round < rounds; ++round) {
    // pagmo: a population of S (S evaluations) evolved for `generations` (S each).
    pagmo_best = 0.0;
    auto t0 = Clock::now();
    double c0 = thread_cpu_seconds();
    for (int r = 0; r < runs; ++r) {
      pagmo::population pop(prob, static_cast<pagmo::population::size_type>(swarm_size),
                            static_cast<unsigned>(r + 1));
      pagmo::pso algo(generations, k, phi / 2, phi / 2, 0.1, 5u, 1u, 4u, false,
                      static_cast<unsigned>(r + 1));
      pop = algo.evolve(pop);
      pagmo_best += pop.champion_f()[0];
    }
    pagmo_t.best_cpu = std::min(pagmo_t.best_cpu, thread_cpu_seconds() - c0);
    pagmo_t.best_wall = std::min(pagmo_t.best_wall, since(t0));

    ours_best = 0.0;
    ours_evals = 0;
    t0 = Clock::now();
    c0 = thread_cpu_seconds();
    for (int r = 0; r < runs; ++r) {
      const auto result = ws.run(swarm::pso::run_seed(1, static_cast<std::uint64_t>(r)));
      ours_best += result.gbest_db;
      ours_evals += result.samples;
    }
    ours_t.best_cpu = std::min(ours_t.best_cpu, thread_cpu_seconds() - c0);
    ours_t.best_wall = std::min(ours_t.best_wall, since(t0));

    // The engine alone: ask the targets, read the field there, tell.
    engine_best = 0.0;
    engine_evals = 0;
    t0 = Clock::now();
    c0 = thread_cpu_seconds();
    for (int r = 0; r < runs; ++r) {
      engine.restart(swarm::pso::run_seed(1, static_cast<std::uint64_t>(r)));
      while (!engine.finished()) {
        for (swarm::pso::Mask m = engine.awaiting_mask(); m != 0; m &= m - 1) {
          const int robot = __builtin_ctzll(m);
          const Eigen::Vector2d& at = engine.target(robot);
          engine.tell(robot, at, -field->rssi_dbm(at));
          ++engine_evals;
        }
      }
      engine_best += engine.gbest_cost();
    }
    engine_t.best_cpu = std::min(engine_t.best_cpu, thread_cpu_seconds() - c0);
    engine_t.best_wall = std::min(engine_t.best_wall, since(t0));
  }

  std::printf(
      "pagmo2 pso : %9.0f runs/s CPU, %9.0f runs/s wall  (%d evaluations/run, mean Gbest %.3f "
      "dB)\n",
      runs / pagmo_t.best_cpu, runs / pagmo_t.best_wall,
      swarm_size * (static_cast<int>(generations) + 1), pagmo_best / runs);
  std::printf(
      "swarm_pso  : %9.0f runs/s CPU, %9.0f runs/s wall  (%lld evaluations/run, mean Gbest %.3f "
      "dB; Engine ask/tell loop)\n",
      runs / engine_t.best_cpu, runs / engine_t.best_wall, engine_evals / runs, engine_best / runs);
  std::printf(
      "ratio      : %9.1fx pagmo's runs per second by CPU time, %.1fx by wall time "
      "(target >= 10x)\n",
      pagmo_t.best_cpu / engine_t.best_cpu, pagmo_t.best_wall / engine_t.best_wall);
  std::printf(
      "RunWorkspace: %8.0f runs/s CPU, %9.0f runs/s wall  (%lld evaluations/run, mean Gbest %.3f "
      "dB; the experiment tool's loop, + Mover and TotalD)\n",
      runs / ours_t.best_cpu, runs / ours_t.best_wall, ours_evals / runs, ours_best / runs);
  std::printf("ratio      : %9.1fx pagmo's runs per second by CPU time, %.1fx by wall time\n",
              pagmo_t.best_cpu / ours_t.best_cpu, pagmo_t.best_wall / ours_t.best_wall);

  // The paper's sets 1-17.
  const std::string dir = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";
  std::vector<swarm::experiment::ExperimentFile> files;
  for (const char* name : {"paper-table1.json", "paper-table2.json", "paper-table3.json"}) {
    files.push_back(swarm::experiment::load_experiment(dir + name));
  }
  for (int threads : {0, 1}) {
    swarm::experiment::RunOptions options;
    options.threads = threads;
    double best = 1e300;
    int sets = 0, total_runs = 0;
    for (int round = 0; round < (quick ? 1 : 3); ++round) {
      sets = 0;
      total_runs = 0;
      const auto t0 = Clock::now();
      for (const auto& f : files) {
        for (const auto& s : f.sets) {
          const int n = quick ? 20 : s.runs;
          swarm::experiment::run_many(s.params, *f.field, s.seed, n, options);
          ++sets;
          total_runs += n;
        }
      }
      best = std::min(best, since(t0));
    }
    std::printf("paper sets : %d sets x %d runs = %d runs in %.3f s wall time (best of %d), %s%s\n",
                sets, total_runs / sets, total_runs, best, quick ? 1 : 3,
                threads == 0 ? "all cores" : "1 thread",
                threads == 0 && !quick ? " (target < 1 s on 2 cores)" : "");
  }
  std::printf("load average while measuring: ");
  std::fflush(stdout);
  std::system("cut -d' ' -f1-3 /proc/loadavg");
  return 0;
}

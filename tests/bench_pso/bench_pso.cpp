// swarm-bench-pso: speed of the PSO engine, printed, never asserted.
//  1. Against pagmo2's pso, single-threaded, in the same process, alternating rounds: the same
//     field object (the default map), the same swarm size (5) and the same number of evaluations
//     per run (255): constriction PSO (pagmo variant 5, the canonical constriction factor, gbest
//     topology; ours phi = 4.1, full topology), v_max 10 % of the side in both, no stall
//     termination in ours so both do exactly gen + 1 swarm evaluations. The field costs the same
//     in both: pagmo's problem and our runner call the same inlined GridLookup of that field (no
//     virtual call on either side; pagmo adds only what its problem interface needs, a
//     vector_double in and out per evaluation).
//     Ours three ways: the experiment tool's runner (RunWorkspace::run_batch, as run_many calls
//     it: ideal robots, four runs per AVX2 vector where the CPU has it, with TotalD), the same
//     workspace one run at a time (the engine's scalar fast path), and the engine's public
//     ask/tell loop with the field read through the virtual Field interface (what the optimizer
//     service's per-sample path is like). The batched and single runs must give the same sums.
//     Each measured loop is its own function, so callgrind can count it alone:
//       valgrind --tool=callgrind --toggle-collect='*time_batch*' swarm-bench-pso --quick
//     (likewise *time_pagmo*, *time_workspace*, *time_engine*; --quick does 50 runs per loop).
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
#include <string>
#include <vector>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/synthetic.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The RSSI field as a pagmo problem: minimise -RSSI over the field's bounds. The default map is a
// GridField: its lookup is called inline, the very code our runner calls.
struct RssiProblem {
  swarm::field::GridLookup lookup{};
  swarm::field::Bounds bounds{};
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {-lookup(Eigen::Vector2d(x[0], x[1]))};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {{bounds.min_x_mm, bounds.min_y_mm}, {bounds.max_x_mm, bounds.max_y_mm}};
  }
};

// CPU time of this thread: on a shared machine a descheduled benchmark does not count as slow.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One round of one contender: `runs` runs; returns the sum of the final Gbests (cost, dB) and
// counts the evaluations. noinline: each is a function of its own for callgrind.
struct RoundResult {
  double gbest_sum = 0.0;
  long long evaluations = 0;
};

__attribute__((noinline)) RoundResult time_pagmo(const pagmo::problem& prob, int swarm_size,
                                                 unsigned generations, double k, double phi,
                                                 int runs) {
  // A population of S (S evaluations) evolved for `generations` (S each).
  RoundResult out;
  for (int r = 0; r < runs; ++r) {
    pagmo::population pop(prob, static_cast<pagmo::population::size_type>(swarm_size),
                          static_cast<unsigned>(r + 1));
    pagmo::pso algo(generations, k, phi / 2, phi / 2, 0.1, 5u, 1u, 4u, false,
                    static_cast<unsigned>(r + 1));
    pop = algo.evolve(pop);
    out.gbest_sum += pop.champion_f()[0];
    out.evaluations += static_cast<long long>(pop.get_problem().get_fevals());
  }
  return out;
}

__attribute__((noinline)) RoundResult time_workspace(swarm::experiment::RunWorkspace& ws,
                                                     int runs) {
  RoundResult out;
  for (int r = 0; r < runs; ++r) {
    const auto result = ws.run(swarm::pso::run_seed(1, static_cast<std::uint64_t>(r)));
    out.gbest_sum += result.gbest_db;
    out.evaluations += result.samples;
  }
  return out;
}

__attribute__((noinline)) RoundResult time_batch(swarm::experiment::RunWorkspace& ws, int runs,
                                                 std::vector<swarm::experiment::RunResult>& out) {
  // What run_many does on one thread: batches of runs (four at a time in AVX2 lanes).
  out.resize(static_cast<std::size_t>(runs));
  ws.run_batch(1, 0, runs, out.data());
  RoundResult result;
  for (const auto& r : out) {
    result.gbest_sum += r.gbest_db;
    result.evaluations += r.samples;
  }
  return result;
}

__attribute__((noinline)) RoundResult time_engine(swarm::pso::Engine& engine,
                                                  const swarm::field::Field& field, int runs) {
  // The engine's public interface: ask the targets, read the field there (virtual call), tell.
  RoundResult out;
  for (int r = 0; r < runs; ++r) {
    engine.restart(swarm::pso::run_seed(1, static_cast<std::uint64_t>(r)));
    while (!engine.finished()) {
      engine.awaiting_mask().for_each([&](int robot) {
        const Eigen::Vector2d& at = engine.target(robot);
        engine.tell(robot, at, -field.rssi_dbm(at));
        ++out.evaluations;
      });
    }
    out.gbest_sum += engine.gbest_cost();
  }
  return out;
}

// CPU and wall seconds of every round of one contender.
struct Timings {
  std::vector<double> cpu, wall;
  RoundResult last;
  template <class F>
  void measure(F&& round) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_seconds();
    last = round();
    cpu.push_back(thread_cpu_seconds() - c0);
    wall.push_back(since(t0));
  }
};

double min_of(std::vector<double> v) { return *std::min_element(v.begin(), v.end()); }
double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
/// Per round, pagmo's time over ours (rounds alternate, so round i of both ran under about the
/// same load): the ratio of runs per second.
std::vector<double> ratios(const std::vector<double>& pagmo, const std::vector<double>& ours) {
  std::vector<double> r;
  for (std::size_t i = 0; i < pagmo.size(); ++i) r.push_back(pagmo[i] / ours[i]);
  return r;
}

void print_contender(const char* name, const Timings& t, int runs, const char* what) {
  std::printf(
      "%-13s: %9.0f runs/s CPU, %9.0f runs/s wall, best round  (%lld evaluations/run, "
      "mean Gbest %.3f dB; %s)\n",
      name, runs / min_of(t.cpu), runs / min_of(t.wall), t.last.evaluations / runs,
      t.last.gbest_sum / runs, what);
}

void print_ratio(const Timings& pagmo, const Timings& ours, const char* what, bool target) {
  const auto cpu = ratios(pagmo.cpu, ours.cpu);
  const auto wall = ratios(pagmo.wall, ours.wall);
  std::printf(
      "ratio %-7s: %5.1fx pagmo's runs/s by CPU time (per round min %.1fx, median "
      "%.1fx), %.1fx by wall time (median)%s\n",
      what, min_of(pagmo.cpu) / min_of(ours.cpu), min_of(cpu), median_of(cpu), median_of(wall),
      target ? "  (target >= 10x)" : "");
}

}  // namespace

void bench_surrogate(bool quick, const std::string& shared_dir);  // bench_surrogate.cpp

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0) {
      std::printf(
          "swarm-bench-pso [--quick]: the PSO engine against pagmo2's pso (same field, swarm "
          "size and evaluations, alternating rounds), the paper's 17 sets x 1000 runs, and the "
          "surrogate variant's cost per iteration at 1000 samples and 1000 Monte-Carlo runs; "
          "--quick: 50 runs per loop, one round. Prints figures, asserts nothing.\n");
      return 0;
    }
    if (std::strcmp(argv[i], "--quick") != 0) {
      std::fprintf(stderr, "swarm-bench-pso: error: unknown argument '%s' (see --help)\n", argv[i]);
      return 2;
    }
    quick = true;
  }
  const swarm::field::FieldPtr field = swarm::field::default_map();
  const auto* grid = dynamic_cast<const swarm::field::GridField*>(field.get());
  if (grid == nullptr) {
    std::fprintf(stderr, "swarm-bench-pso: error: the default map is not a grid field\n");
    return 1;
  }
  const int swarm_size = 5;
  const unsigned generations = 50;
  const int runs = quick ? 50 : 1000;  // per round
  const int rounds = quick ? 1 : 7;    // alternating
  const double phi = 4.1;
  const double k = swarm::pso::constriction_k(phi);
  std::printf("field: %s\n", field->describe().c_str());
  std::printf(
      "per run: %d particles, %u iterations, %d evaluations; %d rounds of %d runs each, "
      "alternating, 1 thread\n",
      swarm_size, generations, swarm_size * (static_cast<int>(generations) + 1), rounds, runs);
  std::printf(
      "fair: the same field object for all (pagmo's problem and our runner both call its "
      "GridLookup inline), same swarm size, same evaluations per run, same process and rounds\n");

  swarm::pso::Params params = swarm::pso::Params::constriction_factor(phi, 500.0);
  params.swarm_size = swarm_size;
  params.max_iterations = static_cast<int>(generations);
  params.stall_iterations = static_cast<int>(generations) + 1;  // never: fixed evaluations
  swarm::experiment::RunWorkspace ws(params, *field, nullptr);
  swarm::pso::Engine engine(params, swarm::experiment::search_box(*field), 0);

  Timings pagmo_t, batch_t, single_t, engine_t;
  std::vector<swarm::experiment::RunResult> batch_out;
  for (int round = 0; round < rounds; ++round) {
    const pagmo::problem prob{RssiProblem{grid->lookup(), field->bounds()}};
    pagmo_t.measure([&] { return time_pagmo(prob, swarm_size, generations, k, phi, runs); });
    batch_t.measure([&] { return time_batch(ws, runs, batch_out); });
    single_t.measure([&] { return time_workspace(ws, runs); });
    engine_t.measure([&] { return time_engine(engine, *field, runs); });
  }
  if (batch_t.last.gbest_sum != single_t.last.gbest_sum) {
    std::fprintf(stderr, "swarm-bench-pso: error: batched and single runs differ\n");
    return 1;
  }

  print_contender("pagmo2 pso", pagmo_t, runs, "variant 5, gbest");
  print_contender("run_batch", batch_t, runs,
                  ws.uses_lanes() ? "the experiment tool's runner: 4 runs per AVX2 vector, + TotalD"
                                  : "the experiment tool's runner (no AVX2 here: one at a time)");
  print_contender("run, 1 by 1", single_t, runs,
                  "the scalar fast path, one run at a time, + TotalD");
  print_contender("Engine loop", engine_t, runs,
                  "public ask/tell, field through the virtual Field");
  print_ratio(pagmo_t, batch_t, "runner", true);
  print_ratio(pagmo_t, single_t, "1 by 1", false);
  print_ratio(pagmo_t, engine_t, "engine", false);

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
  bench_surrogate(quick, SWARM_SHARED_DIR);
  std::printf("load average while measuring: ");
  std::fflush(stdout);
  std::system("cut -d' ' -f1-3 /proc/loadavg");
  return 0;
}

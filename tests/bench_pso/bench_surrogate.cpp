// swarm-bench-pso's surrogate figures: the cost of one iteration of the surrogate variant at
// 1000 samples (the optimizer service's work per iteration: 5 samples into the model, 5 targets
// out), beside a PSO iteration measured the same way, and 1000 Monte-Carlo runs of the surrogate
// set on the default map and the measured survey.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "swarm/experiment/runner.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// This thread's CPU time in ms: on a loaded machine the wall time also counts the time the
// thread waited for a core, the CPU time much less so.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

struct IterationCost {
  double wall_ms;
  double cpu_ms;
};

// Wall and CPU milliseconds per completed iteration while the model holds [from, from + 100)
// samples.
IterationCost ms_per_iteration(const swarm::pso::Params& params, const swarm::field::Field& field,
                               int from) {
  swarm::pso::Engine e(params, swarm::experiment::search_box(field), 1);
  const auto step = [&] {
    for (int k = 0; k < e.size(); ++k) {
      if (e.awaiting(k)) e.tell(k, e.target(k), -field.rssi_dbm(e.target(k)));
    }
  };
  int samples = 0;
  while (samples < from) {
    step();
    samples += e.size();
  }
  const auto t0 = Clock::now();
  const double cpu0 = thread_cpu_ms();
  int iterations = 0;
  for (; iterations < 100 / e.size(); ++iterations) step();
  return {std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / iterations,
          (thread_cpu_ms() - cpu0) / iterations};
}

// ms_per_iteration() of `rounds` new engines (the optimizer service builds one per search, so
// each round pays for its own memory as a search does), sorted by CPU time.
std::vector<IterationCost> rounds_per_iteration(const swarm::pso::Params& params,
                                                const swarm::field::Field& field, int from,
                                                int rounds) {
  std::vector<IterationCost> out;
  for (int r = 0; r < rounds; ++r) out.push_back(ms_per_iteration(params, field, from));
  std::sort(out.begin(), out.end(),
            [](const IterationCost& a, const IterationCost& b) { return a.cpu_ms < b.cpu_ms; });
  return out;
}

double timed_set(const swarm::pso::Params& p, const swarm::field::Field& field, int runs,
                 swarm::experiment::SetSummary& sum) {
  const auto t0 = Clock::now();
  const auto results = swarm::experiment::run_many(p, field, 1, runs);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  sum = swarm::experiment::summarise(results, field, 0.5, s);
  return s;
}

void monte_carlo(const char* name, const swarm::field::Field& field, int runs) {
  swarm::experiment::SetSummary sum, pso_sum;
  const double s = timed_set(swarm::pso::Params::surrogate_search(), field, runs, sum);
  const double pso_s = timed_set(swarm::pso::Params::inertia_weight(3.0), field, runs, pso_sum);
  std::printf(
      "surrogate MC: %d runs on %s in %.2f s wall time, all cores (target < 30 s on 2 "
      "cores for 1000); success %.1f %%, avgD %.1f m; set 2 (inertia w1=3) the same way: "
      "%.2f s, success %.1f %%, avgD %.1f m\n",
      runs, name, s, 100 * sum.success_rate, sum.avg_total_distance_mm / 1000, pso_s,
      100 * pso_sum.success_rate, pso_sum.avg_total_distance_mm / 1000);
}

}  // namespace

void bench_surrogate(bool quick, const std::string& shared_dir) {
  const auto map = swarm::field::default_map();
  swarm::pso::Params surrogate = swarm::pso::Params::surrogate_search();
  surrogate.stall_iterations = 1000000;  // never stops: measure at the sample count asked
  surrogate.max_iterations = 1000000;
  swarm::pso::Params pso = swarm::pso::Params::inertia_weight(3.0);
  pso.stall_iterations = 1000000;
  pso.max_iterations = 1000000;
  const int at = quick ? 200 : 1000;
  // Five rounds, the median printed: one round's figure moved by 30 % between runs on the
  // shared CI machine.
  const int rounds = quick ? 1 : 5;
  const auto ms = rounds_per_iteration(surrogate, *map, at, rounds);
  const auto pso_ms = rounds_per_iteration(pso, *map, at, rounds);
  const IterationCost& median = ms[ms.size() / 2];
  std::printf(
      "surrogate  : %.3f ms per iteration at %d samples, 5 robots (target < 2 ms at "
      "1000; CPU time, median of %d new engines, %.3f-%.3f); inertia PSO the same way: "
      "%.4f ms\n",
      median.cpu_ms, at, rounds, ms.front().cpu_ms, ms.back().cpu_ms,
      pso_ms[pso_ms.size() / 2].cpu_ms);
  std::printf("surrogate  : the same iterations in wall time: %.3f ms (inertia PSO %.4f ms)\n",
              median.wall_ms, pso_ms[pso_ms.size() / 2].wall_ms);
  const int runs = quick ? 20 : 1000;
  monte_carlo("the default map", *map, runs);
  const std::string a1 = shared_dir + "/data/surveys/flat-ble-a1.csv";
  monte_carlo("flat-ble-a1", *swarm::field::load_survey(a1), runs);
}

#include "swarm/experiment/advise.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "swarm/experiment/experiment_file.hpp"

namespace swarm::experiment {
namespace {

std::string plot_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

AdviceCandidate sweep(std::string label, const pso::Params& p) {
  return {"sweep", std::move(label), p};
}

// Swarm sizes 3-12 for the default launch's set 2 and the surrogate, and each variant's main
// parameter beyond the values the paper's tables already hold.
void add_sweep(std::vector<AdviceCandidate>& out) {
  const pso::Params set2 = pso::Params::inertia_weight(3.0);
  const pso::Params surrogate = pso::Params::surrogate_search();
  for (int n : {3, 8, 12}) {
    pso::Params p = set2;
    p.swarm_size = n;
    out.push_back(sweep("inertia w1=3 n=" + std::to_string(n), p));
    p = surrogate;
    p.swarm_size = n;
    out.push_back(sweep("surrogate ucb n=" + std::to_string(n), p));
  }
  for (double w1 : {1.0, 7.0}) {
    out.push_back(sweep("inertia w1=" + plot_number(w1) + " n=5", pso::Params::inertia_weight(w1)));
  }
  for (double phi : {4.2, 5.0}) {  // Table II holds 4.01, 4.05, 4.1 and 4.5
    out.push_back(sweep("constriction phi=" + plot_number(phi) + " n=5",
                        pso::Params::constriction_factor(phi)));
  }
  for (double w : {0.5, 0.9}) {
    pso::Params p = pso::Params::spso();
    p.w = w;
    p.swarm_size = 5;
    out.push_back(sweep("spso2011 w=" + plot_number(w) + " n=5", p));
  }
  for (double kappa : {1.0, 3.0}) {
    pso::Params p = surrogate;
    p.kappa = kappa;
    out.push_back(sweep("surrogate ucb kappa=" + plot_number(kappa) + " n=5", p));
  }
  for (double cost : {0.5, 2.0}) {
    pso::Params p = surrogate;
    p.distance_cost = cost;
    out.push_back(sweep("surrogate ucb dcost=" + plot_number(cost) + " n=5", p));
  }
  // How far below the best reading the explorers may look: the setting that mattered most on
  // the measured surveys (docs/experiments.md).
  for (double within : {3.0, 6.0}) {
    pso::Params p = surrogate;
    p.explore_within = within;
    out.push_back(sweep("surrogate ucb within=" + plot_number(within) + "dB n=5", p));
  }
}

}  // namespace

void wilson_interval(int successes, int runs, double& low, double& high, double z) {
  if (runs <= 0) {
    low = 0.0;
    high = 1.0;
    return;
  }
  const double n = runs, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  low = std::max(0.0, centre - half);
  high = std::min(1.0, centre + half);
}

std::vector<AdviceCandidate> advice_candidates(
    const std::vector<std::filesystem::path>& paper_files, const field::FieldPtr& field) {
  std::vector<AdviceCandidate> out;
  for (const auto& file : paper_files) {
    const ExperimentFile f = load_experiment(file, {field, {}, {}});
    for (const auto& s : f.sets) out.push_back({"set " + std::to_string(s.id), s.label, s.params});
  }
  out.push_back({"surrogate", "surrogate ucb n=5", pso::Params::surrogate_search()});
  out.push_back(
      {"surrogate", "surrogate ei n=5", pso::Params::surrogate_search(pso::Acquisition::kEi)});
  add_sweep(out);
  for (const auto& c : out) pso::validate(c.params, search_box(*field));
  return out;
}

std::vector<AdviceRow> advise(const std::vector<AdviceCandidate>& candidates,
                              const field::Field& field, int runs, std::uint64_t seed,
                              double tolerance_db, int threads,
                              const std::function<void(int, int)>& progress) {
  std::vector<AdviceRow> rows;
  const int total = runs * static_cast<int>(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    RunOptions ro;
    ro.threads = threads;
    const int before = runs * static_cast<int>(i);
    if (progress) ro.progress = [&](int done, int) { progress(before + done, total); };
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = run_many(candidates[i].params, field, seed, runs, ro);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    AdviceRow row{candidates[i], summarise(results, field, tolerance_db, seconds)};
    const int successes = static_cast<int>(std::lround(row.summary.success_rate * runs));
    wilson_interval(successes, runs, row.ci_low, row.ci_high);
    rows.push_back(std::move(row));
  }
  std::stable_sort(rows.begin(), rows.end(), [](const AdviceRow& a, const AdviceRow& b) {
    if (a.summary.success_rate != b.summary.success_rate) {
      return a.summary.success_rate > b.summary.success_rate;
    }
    return a.summary.avg_total_distance_mm < b.summary.avg_total_distance_mm;
  });
  mark_pareto(rows);
  return rows;
}

void mark_pareto(std::vector<AdviceRow>& rows) {
  for (auto& r : rows) {
    r.pareto = std::none_of(rows.begin(), rows.end(), [&](const AdviceRow& o) {
      const bool no_worse = o.summary.success_rate >= r.summary.success_rate &&
                            o.summary.avg_total_distance_mm <= r.summary.avg_total_distance_mm;
      const bool better = o.summary.success_rate > r.summary.success_rate ||
                          o.summary.avg_total_distance_mm < r.summary.avg_total_distance_mm;
      return no_worse && better;
    });
  }
}

void print_advice(std::ostream& out, const std::vector<AdviceRow>& rows, const field::Field& field,
                  int runs, double tolerance_db) {
  char line[256];
  out << "Advice for " << field.describe() << ": " << rows.size() << " settings, " << runs
      << " runs each, success = within " << plot_number(tolerance_db) << " dB of "
      << plot_number(field.max_dbm()) << " dBm\n";
  std::snprintf(line, sizeof line, "%4s  %-10s %-44s %8s %17s %7s %10s %6s\n", "rank", "set",
                "settings", "success", "95% CI", "avgI", "avgD (m)", "front");
  out << line;
  int rank = 0;
  for (const auto& r : rows) {
    std::snprintf(
        line, sizeof line, "%4d  %-10s %-44s %7.1f%% [%5.1f%%, %5.1f%%] %7.2f %10.1f %6s\n", ++rank,
        r.candidate.name.c_str(), r.candidate.label.c_str(), 100.0 * r.summary.success_rate,
        100.0 * r.ci_low, 100.0 * r.ci_high, r.summary.avg_iterations,
        r.summary.avg_total_distance_mm / 1000.0, r.pareto ? "*" : "");
    out << line;
  }
  out << "front (*): no other setting succeeds as often with less driving\n";
}

}  // namespace swarm::experiment

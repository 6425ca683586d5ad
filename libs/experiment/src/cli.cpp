#include "swarm/experiment/cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <list>
#include <nlohmann/json.hpp>
#include <thread>

#include "swarm/core/error.hpp"
#include "swarm/experiment/advise.hpp"
#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/noise_sweep.hpp"
#include "swarm/experiment/pictures.hpp"
#include "swarm/experiment/report.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/grid_csv.hpp"
#include "swarm/field/synthetic.hpp"

#ifndef SWARM_EXPERIMENTS_DIR
#define SWARM_EXPERIMENTS_DIR "deploy/experiments"
#endif

namespace swarm::experiment {
namespace {

constexpr const char* kName = "swarm-experiment";

struct Options {
  std::vector<std::string> files;
  bool paper = false;
  std::optional<int> runs;
  std::optional<std::uint64_t> seed;
  std::string json_out;
  int threads = 0;
  std::vector<int> only_sets;
  std::string field;
  std::string map;
  std::string export_field;
  double step_mm = 50.0;
  std::string trajectories_svg;
  std::string gbest_svg;
  std::optional<int> picture_set;
  int picture_run = 0;
  bool progress = false;
  bool no_progress = false;
  std::string advise;
  std::string plot_svg;
  std::string noise;
  std::vector<std::string> noise_sweep;
};

std::vector<std::string> paper_files() {
  std::vector<std::string> out;
  for (const char* name :
       {"paper-table1.json", "paper-table2.json", "paper-table3.json", "paper-table4.json"}) {
    std::filesystem::path built_in = std::filesystem::path(SWARM_EXPERIMENTS_DIR) / name;
    std::filesystem::path local = std::filesystem::path("deploy/experiments") / name;
    out.push_back(std::filesystem::exists(built_in) ? built_in.string() : local.string());
  }
  return out;
}

// A progress bar on stderr: "[#####.....] 512/1000 set 3".
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  std::function<void(int, int)> for_set(int id) { return labelled("set " + std::to_string(id)); }
  std::function<void(int, int)> labelled(std::string what) {
    if (!enabled_) return {};
    return [what](int done, int total) {
      constexpr int kWidth = 30;
      const int filled = total > 0 ? done * kWidth / total : kWidth;
      std::fprintf(stderr, "\r[%s%s] %d/%d runs, %s ", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), done, total, what.c_str());
      if (done >= total) std::fprintf(stderr, "\r%*s\r", kWidth + 40, "");
      std::fflush(stderr);
    };
  }

 private:
  bool enabled_;
};

int export_field(const Options& o) {
  const field::FieldPtr f = o.field.empty() ? field::default_map() : field_from_argument(o.field);
  field::write_grid_csv(*f, o.export_field, o.step_mm);
  std::cout << "wrote " << o.export_field << ": " << f->describe() << ", step " << o.step_mm
            << " mm\n";
  return 0;
}

void draw_pictures(const Options& o, const std::vector<ExperimentFile>& files) {
  const ExperimentSet* chosen = nullptr;
  const ExperimentFile* in_file = nullptr;
  for (const auto& f : files) {
    for (const auto& s : f.sets) {
      if (!chosen && (!o.picture_set || s.id == *o.picture_set)) {
        chosen = &s;
        in_file = &f;
      }
    }
  }
  if (!chosen) {
    throw_input_error("--picture-set", "", "no such set in the files given",
                      std::to_string(o.picture_set.value_or(-1)));
  }
  const field::Field& field = *in_file->field;
  // The same seed as run `picture_run` of the Monte Carlo: the picture shows one of the runs.
  const MoverFactory movers = movers_for(*chosen);
  RunWorkspace ws(chosen->params, field, movers ? movers() : nullptr, chosen->rssi_resolution_db,
                  chosen->sensor.get(), chosen->robot_speed_mm_s);
  if (chosen->strongest) ws.judge_against(*chosen->strongest);
  RunTrace trace;
  const RunResult r =
      ws.run(pso::run_seed(chosen->seed, static_cast<std::uint64_t>(o.picture_run)), &trace);
  char title[256];
  std::snprintf(title, sizeof title, "Set %d run %d: %s (Gbest %.2f dB, I = %d)", chosen->id,
                o.picture_run, chosen->label.c_str(), r.gbest_db, r.iterations);
  if (!o.trajectories_svg.empty()) {
    save_trajectories_svg(field, trace, title, o.trajectories_svg, in_file->obstacles.get(),
                          chosen->planning.get(), chosen->strongest);
    std::cout << "wrote " << o.trajectories_svg << "\n";
  }
  if (!o.gbest_svg.empty()) {
    save_gbest_svg(field, trace, title, o.gbest_svg);
    std::cout << "wrote " << o.gbest_svg << "\n";
  }
}

int advise_field(const Options& o) {
  const field::FieldPtr f = field_from_argument(o.advise);
  std::vector<std::filesystem::path> tables;
  const auto paper = paper_files();
  tables.assign(paper.begin(), paper.begin() + 3);  // Tables I-III (the field has no obstacles)
  const auto candidates = advice_candidates(tables, f);
  const int runs = o.runs.value_or(200);
  ProgressBar bar(o.progress || (!o.no_progress && isatty(STDERR_FILENO)));
  const auto started = std::chrono::steady_clock::now();
  const auto rows = advise(candidates, *f, runs, o.seed.value_or(1), 0.5, o.threads,
                           bar.labelled(std::to_string(candidates.size()) + " settings"));
  print_advice(std::cout, rows, *f, runs, 0.5);
  std::printf("%zu settings, %d runs in %.3f s wall time\n", rows.size(),
              runs * static_cast<int>(rows.size()),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (!o.plot_svg.empty()) {
    save_advice_svg(rows, "Advice for " + f->describe(), o.plot_svg);
    std::cout << "wrote " << o.plot_svg << "\n";
  }
  return 0;
}

/// Every set of `files` (those --set names), each file's table printed as it finishes.
std::vector<FileOutcome> run_sets(const Options& o, const std::vector<ExperimentFile>& files,
                                  ProgressBar& bar) {
  std::vector<FileOutcome> outcomes;
  for (const auto& f : files) {
    FileOutcome fo{&f, {}};
    for (const auto& s : f.sets) {
      if (!o.only_sets.empty() &&
          std::find(o.only_sets.begin(), o.only_sets.end(), s.id) == o.only_sets.end()) {
        continue;
      }
      RunOptions ro;
      ro.threads = o.threads;
      ro.progress = bar.for_set(s.id);
      ro.rssi_resolution_db = s.rssi_resolution_db;
      ro.movers = movers_for(s);
      ro.sensor = s.sensor;
      ro.robot_speed_mm_s = s.robot_speed_mm_s;
      ro.strongest = s.strongest;
      const auto t0 = std::chrono::steady_clock::now();
      const auto results = run_many(s.params, *f.field, s.seed, s.runs, ro);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      fo.sets.push_back(
          {&s, summarise(results, s.strongest.value_or(field::strongest_spot(*f.field)),
                         s.success_tolerance_db, seconds)});
    }
    if (!fo.sets.empty()) {
      print_table(std::cout, fo);
      outcomes.push_back(std::move(fo));
    }
  }
  return outcomes;
}

std::vector<ExperimentFile> load_files(const Options& o, const std::vector<std::string>& names,
                                       const field::FieldPtr& field, const std::string& noise) {
  std::vector<ExperimentFile> files;
  for (const auto& name : names) {
    files.push_back(load_experiment(name, {field, noise, o.map}));
    for (auto& s : files.back().sets) {
      if (o.runs) s.runs = *o.runs;
      if (o.seed) s.seed = *o.seed;
    }
  }
  return files;
}

/// --noise-sweep: the sets at each level, then the sweep's table and picture.
std::vector<FileOutcome> sweep_noise(const Options& o, const std::vector<std::string>& names,
                                     const field::FieldPtr& field, ProgressBar& bar,
                                     std::list<std::vector<ExperimentFile>>& keep) {
  std::vector<FileOutcome> all;
  std::vector<SweepSeries> series;
  double tolerance = 0.5;
  for (const auto& level : o.noise_sweep) {
    keep.push_back(load_files(o, names, field, level));
    std::size_t k = 0;
    for (auto& fo : run_sets(o, keep.back(), bar)) {
      for (const auto& so : fo.sets) {
        if (k == series.size()) series.push_back({so.set->id, so.set->label, {}, {}});
        series[k].noise_db.push_back(so.set->sensor->noise_db());
        series[k].summary.push_back(so.summary);
        tolerance = so.set->success_tolerance_db;
        ++k;
      }
      all.push_back(std::move(fo));
    }
  }
  print_sweep_table(std::cout, series, tolerance);
  if (!o.plot_svg.empty()) {
    const auto& f = keep.front().front();
    const std::string field_name = f.field->describe();
    save_sweep_svg(series, "Success against noise: " + field_name.substr(0, field_name.find(" (")),
                   o.plot_svg);
    std::cout << "wrote " << o.plot_svg << "\n";
  }
  return all;
}

int run(const Options& o) {
  if (!o.export_field.empty()) return export_field(o);
  if (!o.advise.empty()) return advise_field(o);
  std::vector<std::string> names = o.files;
  if (o.paper) {
    const auto paper = paper_files();
    names.insert(names.end(), paper.begin(), paper.end());
  }
  if (names.empty()) {
    throw_input_error("command line", "", "name an experiment file, --paper or --export-field");
  }
  if (!o.noise_sweep.empty() && !o.noise.empty()) {
    throw_input_error("command line", "--noise-sweep", "give --noise or --noise-sweep, not both");
  }
  if (o.picture_run < 0) throw_input_error("--picture-run", "", "must be >= 0");
  const field::FieldPtr override_field = o.field.empty() ? nullptr : field_from_argument(o.field);
  // Every level is checked before the first runs: a bad one is refused at once.
  for (const auto& level : o.noise_sweep) {
    sensor::SensorConfig checked;
    sensor::apply_noise_override(checked, level, "--noise-sweep");
  }
  std::list<std::vector<ExperimentFile>> files;  // FileOutcome points into them
  files.push_back(load_files(o, names, override_field, o.noise));
  // Pictures first: cheap, and a bad --picture-set is reported before the long runs.
  if (!o.trajectories_svg.empty() || !o.gbest_svg.empty()) draw_pictures(o, files.front());

  ProgressBar bar(o.progress || (!o.no_progress && isatty(STDERR_FILENO)));
  const auto started = std::chrono::steady_clock::now();
  const std::vector<FileOutcome> outcomes = o.noise_sweep.empty()
                                                ? run_sets(o, files.front(), bar)
                                                : sweep_noise(o, names, override_field, bar, files);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  int sets = 0, runs = 0;
  for (const auto& fo : outcomes) {
    for (const auto& s : fo.sets) {
      ++sets;
      runs += s.summary.runs;
    }
  }
  std::printf("%d sets, %d runs in %.3f s wall time\n", sets, runs, total);
  if (!o.json_out.empty()) {
    std::ofstream out(o.json_out);
    out << to_json(outcomes).dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + o.json_out);
  }
  return 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{
      "Runs PSO source-seeking experiments (the paper's Tables I-IV and your own, with or "
      "without obstacles and measurement noise) in process on an RSSI field and prints "
      "avgGbest, stdGbest, avgI, avgTotalD, the success rate judged by the true field at each "
      "run's estimate of the source (and the paper's, by Gbest), the estimate's distance from "
      "the strongest spot and wall time per set; with a sensor, readings and simulated "
      "duration too.",
      kName};
  Options o;
  app.add_option("files", o.files, "Experiment files (JSON) to run, in order");
  app.add_flag("--paper", o.paper,
               "Run the paper's sets 1-21 (deploy/experiments/paper-table{1,2,3,4}.json; Table "
               "IV on the default obstacle map) and print the paper's values beside ours");
  app.add_option("--runs", o.runs, "Runs per set, overriding the files")
      ->check(CLI::Range(1, 100000000));
  app.add_option("--seed", o.seed, "Seed of every set, overriding the files");
  app.add_option("--json", o.json_out, "Also write the results as JSON, one object per set");
  app.add_option("--threads", o.threads,
                 "Worker threads (default: all cores); the results do not depend on it")
      ->check(CLI::Range(1, 1024));
  app.add_option("--set", o.only_sets, "Run only the sets with these numbers");
  app.add_option("--field", o.field,
                 "Field to run on or export instead of the files' own: \"default\", a survey CSV, "
                 "or a JSON file with a field configuration");
  app.add_option("--map", o.map,
                 "Floor map (ROS map_server YAML + PGM) to run on instead of the files' obstacles: "
                 "its walls and furniture are obstacles robots keep 80 mm from, paths go through "
                 "its doorways, targets in walls go to the nearest reachable free point (sets may "
                 "ask for obstacle_strategy 1), and success is judged at the strongest reachable "
                 "spot; with --field, a survey on its floor");
  app.add_option("--export-field", o.export_field,
                 "Write the field (the default map unless --field names one) as a grid CSV and "
                 "exit");
  app.add_option("--step", o.step_mm, "Grid spacing of --export-field in mm (default 50)")
      ->check(CLI::PositiveNumber);
  app.add_option("--trajectories", o.trajectories_svg,
                 "Write an SVG of one run's trajectories over the field (like Figs. 3-5; with "
                 "the file's obstacles and the detours driven around them)");
  app.add_option("--gbest-plot", o.gbest_svg, "Write an SVG plot of one run's Gbest per iteration");
  app.add_option("--picture-set", o.picture_set,
                 "Set drawn by --trajectories/--gbest-plot (default: the first)");
  app.add_option("--picture-run", o.picture_run,
                 "Run index drawn (default 0; same seed as in the Monte Carlo)");
  app.add_flag("--progress", o.progress,
               "Show a progress bar on stderr (default: when stderr is a terminal)");
  app.add_flag("--no-progress", o.no_progress, "Never show the progress bar");
  app.add_option("--advise", o.advise,
                 "Which settings for this field (\"default\", a survey CSV, e.g. one exported from "
                 "a recording, or a field JSON): runs Tables I-III, the surrogate search and a "
                 "sweep of swarm size and each variant's main parameter (--runs each, default "
                 "200, same seeds), and prints them ranked by success rate with its 95 % "
                 "interval, avgI, distance and the Pareto front");
  app.add_option("--plot", o.plot_svg,
                 "With --advise: write success against distance as SVG; with --noise-sweep: "
                 "success against noise");
  app.add_option("--noise", o.noise,
                 "Read every stop through the sensor model with this noise per reading: dB "
                 "(standard deviation) or \"auto\" (a survey's own within-spot figure); "
                 "overrides the files' sensor.noise_db and gives sets without a sensor one "
                 "(whose other keys keep their defaults: gaussian, 1 reading of 100 ms)");
  app.add_option("--noise-sweep", o.noise_sweep,
                 "Run the sets at each of these noise levels (dB or \"auto\", comma-separated, "
                 "e.g. 0,2,4,6,8) as --noise does, and print the success judged by the truth per "
                 "set and level (--plot OUT.svg draws it)")
      ->delimiter(',');
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", kName, e.what());
    return kExitBadInput;
  }
  try {
    return run(o);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", kName, e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", kName, e.what());
    return kExitRuntime;
  }
}

}  // namespace swarm::experiment

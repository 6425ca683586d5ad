#pragma once
// Experiment files: JSON (comments allowed) describing any number of sets of Monte-Carlo runs.
//   {
//     "title": "Table I ...",                 optional
//     "field": {"type": "default"},           optional (see swarm/field/field_config.hpp);
//                                             a survey "file" is relative to this file
//     "runs": 1000, "seed": 1,                optional; defaults 1000 and 1; a set may override
//     "success_tolerance_db": 0.5,            optional; success: Gbest within this of the max
//     "rssi_resolution_db": 0,                optional; > 0 rounds each reading to a multiple of
//                                             it (1 = whole dBm as an XBee reports); a set may
//                                             override this and success_tolerance_db
//     "defaults": { PSO parameters },         optional; every set starts from these
//     "sets": [ { "set": 1, "label": "...", PSO parameters, "runs", "seed",
//                 "paper": {"avg_gbest": 28.1095, "std_gbest": 0.8095, "avg_iterations": 45.639,
//                           "avg_total_distance_mm": 52017} }, ... ]
//   }
// PSO parameters are the keys of swarm/pso/params_config.hpp (variant, swarm_size, w, phi,
// topology, informants, v_max, stall_iterations, max_iterations, ...).
// Obstacles (the paper's Table IV), all optional; without "obstacles" nothing changes:
//     "obstacles": "../maps/default-obstacles.json"   a map file, relative to this file, or an
//                                             inline map {"arena": ..., "obstacles": [...]}
//                                             (swarm/planning/scenario.hpp parse_obstacle_map);
//                                             the arena must lie within the field's bounds
//     "planning": { planning options },       optional, for every set; a set may override keys
//     sets[i]: "obstacle_strategy": 1 | 2     required when the file has obstacles (1: random
//                                             step, Algorithm 1; 2: Bug 1), an error without
//              "planning": { ... }            point_clearance_mm, strategy1_max_tries,
//                                             boundary_sample_spacing_mm, boundary_max_samples
// The sensor (libs/sensor; without one every reading is the field's value), optional:
//     "sensor": {"noise_db": 3.5 | "auto", "model": "gaussian" | "empirical", "readings": 1,
//                "reading_interval_ms": 100, "quantize_dbm": true}   for every set; a set's own
//                                             "sensor" overrides the keys it names
//     "robot_speed_mm_s": 200                 the robots' speed for the duration (sim gateway's)
// Robots are points (PlanningOptions::collision_avoidance = false), as in the paper's
// simulations. Every problem is an InputError naming the file, the JSON path and the value.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarm/core/config.hpp"
#include "swarm/experiment/runner.hpp"
#include "swarm/field/field.hpp"
#include "swarm/planning/obstacle_map.hpp"
#include "swarm/planning/problem.hpp"
#include "swarm/pso/params.hpp"
#include "swarm/sensor/sensor_model.hpp"

namespace swarm::experiment {

/// The paper's published row for a set, printed beside ours.
struct PaperRow {
  double avg_gbest = 0.0;
  double std_gbest = 0.0;
  double avg_iterations = 0.0;
  double avg_total_distance_mm = 0.0;
};

struct ExperimentSet {
  int id = 0;         ///< the paper's set number (or the position in the file)
  std::string label;  ///< what distinguishes the set, e.g. "w1=2 vmax=500"
  pso::Params params;
  int runs = 1000;
  std::uint64_t seed = 1;
  double success_tolerance_db = 0.5;
  double rssi_resolution_db = 0.0;  ///< readings rounded to multiples of this (0: exact)
  std::optional<PaperRow> paper;
  /// 0: no obstacles (ideal robots), or on a floor map targets moved to the nearest reachable
  /// free point and routed; 1 or 2: the paper's static obstacle strategy.
  int obstacle_strategy = 0;
  /// The file's obstacle map with this set's options, validated and pre-processed once;
  /// null without obstacles.
  std::shared_ptr<const planning::PlanningProblem> planning;
  /// The sensor every stop is read through, resolved against the file's field; null: none (the
  /// field's value, the paper's simulations).
  std::shared_ptr<const sensor::SensorModel> sensor;
  double robot_speed_mm_s = 200.0;
  /// On a floor map: where success is judged, the strongest spot a robot can reach (free after
  /// the robots' clearance, on the floor the robots start on); unset: the field's maximum.
  std::optional<field::StrongestSpot> strongest;
};

struct ExperimentFile {
  std::filesystem::path path;
  std::string title;
  field::FieldPtr field;
  std::shared_ptr<const planning::ObstacleMap> obstacles;  ///< null: an empty floor
  std::vector<ExperimentSet> sets;
};

/// The movers of a set's runs: empty (ideal robots) without obstacles, ObstacleMovers with.
MoverFactory movers_for(const ExperimentSet& set);

/// What the command line changes in a file.
struct ExperimentOverrides {
  field::FieldPtr field;      ///< --field: replaces the file's field
  std::string noise;          ///< --noise DB|auto: every set's sensor noise (a sensor even if none)
  std::filesystem::path map;  ///< --map FILE.yaml: the floor map replaces the file's obstacles
};

/// Reads and checks a file.
ExperimentFile load_experiment(const std::filesystem::path& file,
                               const ExperimentOverrides& overrides = {});
ExperimentFile parse_experiment(const ConfigNode& root, const std::filesystem::path& file,
                                const ExperimentOverrides& overrides = {});

/// A field named on the command line: "default", a survey CSV, or a JSON file holding a field
/// configuration ({"type": ...}).
field::FieldPtr field_from_argument(const std::string& argument);

}  // namespace swarm::experiment

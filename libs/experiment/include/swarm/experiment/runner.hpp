#pragma once
// Monte-Carlo runs of the PSO engine on an RSSI field, in process: per run the loop is
// ask -> move (a Mover) -> sample the field at the executed position -> tell, until the engine
// terminates. Runs are seeded from (set seed, run index), so the results do not depend on how
// many threads run them or in which order.
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "swarm/experiment/mover.hpp"
#include "swarm/field/field.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/pso/engine.hpp"
#include "swarm/sensor/sensor_model.hpp"

namespace swarm::experiment {

/// The search space of a run on `f`: the field's bounds.
pso::Box search_box(const field::Field& f);

/// A reading as the runner takes it: rounded to a multiple of `resolution_db` (an XBee reports
/// whole dBm: 1), or exact when the resolution is 0.
inline double round_reading(double dbm, double resolution_db) {
  return resolution_db > 0.0 ? std::round(dbm / resolution_db) * resolution_db : dbm;
}

struct RunResult {
  double gbest_db = 0.0;  ///< final Gbest as positive dB (the cost -RSSI): 28.1 is -28.1 dBm
  Eigen::Vector2d gbest_mm = Eigen::Vector2d::Zero();
  int iterations = 0;              ///< the paper's I: move iterations until termination
  double total_distance_mm = 0.0;  ///< the paper's TotalD: all robots' paths added up
  int samples = 0;                 ///< RSSI stops (one per robot per iteration + extra)
  pso::StopReason stop = pso::StopReason::kRunning;
  // Judged by the truth: where the search believes the source is (Engine::source_estimate()),
  // the noise-free field there, and how far that is from the field's strongest spot.
  Eigen::Vector2d estimate_mm = Eigen::Vector2d::Zero();
  double field_at_estimate_dbm = 0.0;
  double estimate_error_mm = 0.0;
  /// With a sensor model: the readings taken (stops x readings per stop) and the simulated
  /// duration (per iteration the slowest robot's travel at the robots' speed, plus the readings'
  /// time); -1 on the fast path without one (not measured).
  long readings = -1;
  double duration_s = -1.0;
};

/// One run recorded for pictures: every robot's executed positions, and Gbest per iteration.
struct RunTrace {
  std::vector<std::vector<Eigen::Vector2d>> paths;  ///< paths[robot][iteration]
  std::vector<double> gbest_db;                     ///< gbest_db[iteration], from iteration 0
  /// routes[robot]: the polyline the robot really drove over the whole run, from its placement
  /// through every waypoint of every move (detours included); equal to paths[robot] when the
  /// mover drives straight lines.
  std::vector<std::vector<Eigen::Vector2d>> routes;
};

class LaneRunner;

/// Reusable state of one worker: the engine and the loop's buffers (no allocation per run).
class RunWorkspace {
 public:
  /// rssi_resolution_db > 0 rounds every reading to a multiple of it (an XBee reports whole
  /// dBm: 1); 0 reads the field exactly. mover == nullptr: ideal robots. With a sensor model
  /// (which must outlive the workspace), every stop is read through it, keyed by (run seed,
  /// robot k + 1, iteration), as the rssi service's sim backend reads; runs then take the general
  /// loop (no fast path, no lanes) and report readings and duration at robot_speed_mm_s.
  RunWorkspace(const pso::Params& params, const field::Field& field, std::unique_ptr<Mover> mover,
               double rssi_resolution_db = 0.0, const sensor::SensorModel* sensor = nullptr,
               double robot_speed_mm_s = 200.0);
  ~RunWorkspace();
  /// One complete run; fills `trace` when given.
  RunResult run(std::uint64_t seed, RunTrace* trace = nullptr);
  /// The runs seeded pso::run_seed(set_seed, r) for r in [begin, end), into results[r - begin]:
  /// the same results as run() of each seed. Ideal robots on a grid field run four at a time in
  /// AVX2 lanes when the CPU has them and the variant allows (see src/lane_runner.hpp).
  void run_batch(std::uint64_t set_seed, int begin, int end, RunResult* results);
  /// Judge the estimates against this spot instead of the field's strongest (a floor map's
  /// strongest reachable spot).
  void judge_against(const field::StrongestSpot& strongest) { strongest_ = strongest; }
  /// Whether run_batch() takes the lanes.
  bool uses_lanes() const { return lanes_ != nullptr; }
  const pso::Engine& engine() const { return engine_; }

 private:
  /// The engine's fast path (ideal robots, no trace); false: it stopped on a non-finite reading.
  bool run_ideal(RunResult& result);
  /// The general loop with the mover; `placed`: the placement (iteration 0) was already told.
  void run_with_mover(std::uint64_t seed, RunTrace* trace, bool placed, RunResult& result);
  /// The field's value at p, exact.
  double field_value(const Eigen::Vector2d& p) const;
  /// The field's reading at p, rounded to the resolution.
  double reading(const Eigen::Vector2d& p) const;
  /// The reading of robot k's stop at p in the engine's current iteration: through the sensor
  /// model when there is one, else reading(p).
  double stop_reading(int k, const Eigen::Vector2d& p) const;
  RunResult finish(RunResult& result) const;
  /// The noise-free field at result.estimate_mm and the estimate's distance from the maximum.
  void judge(RunResult& result) const;

  const field::Field& field_;
  field::StrongestSpot strongest_;
  const field::GridField* grid_;  // field_ when it is a grid (no virtual call), else nullptr
  double resolution_db_ = 0.0;
  const sensor::SensorModel* sensor_ = nullptr;
  double speed_mm_s_ = 200.0;
  std::uint64_t run_seed_ = 0;  // the current run's, for the sensor's keys
  pso::Engine engine_;
  std::unique_ptr<Mover> mover_;
  bool ideal_;                            // mover_ is an IdealMover: the fast path applies
  std::vector<Eigen::Vector2d> targets_;  // the placement handed to Mover::begin_run
  MoveOutcome outcome_;
  std::unique_ptr<LaneRunner> lanes_;  // set when run_batch() can take the lanes
  std::vector<std::uint64_t> seeds_;   // run_batch()'s seeds
};

using MoverFactory = std::function<std::unique_ptr<Mover>()>;
/// Makes IdealMovers.
MoverFactory ideal_movers();

struct SetSummary {
  int runs = 0;
  double avg_gbest_db = 0.0;
  double std_gbest_db = 0.0;  ///< sample standard deviation (n - 1)
  double avg_iterations = 0.0;
  double avg_total_distance_mm = 0.0;
  /// Judged by the truth: the fraction of runs whose estimate lies where the noise-free field is
  /// within the tolerance of its maximum.
  double success_rate = 0.0;
  /// The paper's criterion, a statement about the best reading: Gbest within the tolerance.
  double gbest_success_rate = 0.0;
  double avg_estimate_error_mm = 0.0;
  double avg_samples = 0.0;
  double avg_readings = -1.0;    ///< -1: not measured (no sensor model)
  double avg_duration_s = -1.0;  ///< -1: not measured (no sensor model)
  double seconds = 0.0;          ///< wall time of the set
};

struct RunOptions {
  int threads = 0;  ///< 0: std::thread::hardware_concurrency()
  /// Called from the calling thread now and then with (runs done, runs in total).
  std::function<void(int, int)> progress;
  MoverFactory movers;              ///< empty: ideal movers
  double rssi_resolution_db = 0.0;  ///< see RunWorkspace
  /// Every stop read through this sensor model (see RunWorkspace); null: the field's value.
  std::shared_ptr<const sensor::SensorModel> sensor;
  double robot_speed_mm_s = 200.0;  ///< for the duration, with a sensor model
  /// What each run's estimate is judged against (RunResult::estimate_error_mm); unset: the
  /// field's strongest spot. On a floor map: the strongest spot robots can reach.
  std::optional<field::StrongestSpot> strongest;
};

/// `runs` runs of `params` on `field`, run r seeded with pso::run_seed(seed, r). The per-run
/// results are returned in run order (results.size() == runs).
std::vector<RunResult> run_many(const pso::Params& params, const field::Field& field,
                                std::uint64_t seed, int runs, const RunOptions& options = {});

/// Statistics over runs; success means field_at_estimate_dbm >= strongest.dbm - tolerance_db
/// (gbest_success_rate: gbest_db <= -strongest.dbm + tolerance_db).
SetSummary summarise(const std::vector<RunResult>& results, const field::StrongestSpot& strongest,
                     double tolerance_db, double seconds);
/// The same judged against the field's own strongest spot.
inline SetSummary summarise(const std::vector<RunResult>& results, const field::Field& field,
                            double tolerance_db, double seconds) {
  return summarise(results, field::strongest_spot(field), tolerance_db, seconds);
}

}  // namespace swarm::experiment

#include "swarm/experiment/runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "lane_runner.hpp"
#include "swarm/field/grid_field.hpp"

namespace swarm::experiment {
namespace {

// Salt for the mover's seed, so it never shares a random stream with the engine.
constexpr std::uint64_t kMoverSalt = 0x6d6f766572ull;  // "mover"

}  // namespace

pso::Box search_box(const field::Field& f) {
  const field::Bounds b = f.bounds();
  return pso::Box{{b.min_x_mm, b.min_y_mm}, {b.max_x_mm, b.max_y_mm}};
}

RunWorkspace::RunWorkspace(const pso::Params& params, const field::Field& field,
                           std::unique_ptr<Mover> mover, double rssi_resolution_db,
                           const sensor::SensorModel* sensor, double robot_speed_mm_s)
    : field_(field),
      strongest_(field::strongest_spot(field)),
      grid_(dynamic_cast<const field::GridField*>(&field)),
      resolution_db_(rssi_resolution_db),
      sensor_(sensor),
      speed_mm_s_(robot_speed_mm_s),
      engine_(params, search_box(field), 0),
      mover_(mover ? std::move(mover) : std::make_unique<IdealMover>()),
      ideal_(dynamic_cast<const IdealMover*>(mover_.get()) != nullptr) {
  const auto n = static_cast<std::size_t>(params.swarm_size);
  if (auto floor = mover_->floor(); floor.reachable) {
    engine_.set_floor(std::move(floor));
  }
  targets_.resize(n);
  outcome_.executed.resize(n);
  outcome_.distance_mm.resize(n);
  if (ideal_ && sensor_ == nullptr && grid_ != nullptr && LaneRunner::applies(params)) {
    lanes_ = std::make_unique<LaneRunner>(params, *grid_, resolution_db_);
  }
}

RunWorkspace::~RunWorkspace() = default;

void RunWorkspace::run_batch(std::uint64_t set_seed, int begin, int end, RunResult* results) {
  if (lanes_ == nullptr) {
    for (int r = begin; r < end; ++r) {
      results[r - begin] = run(pso::run_seed(set_seed, static_cast<std::uint64_t>(r)));
    }
    return;
  }
  seeds_.clear();
  for (int r = begin; r < end; ++r) {
    seeds_.push_back(pso::run_seed(set_seed, static_cast<std::uint64_t>(r)));
  }
  const int count = end - begin;
  lanes_->run(seeds_.data(), count, results);
  for (int i = 0; i < count; ++i) {
    if (results[i].samples < 0) {
      results[i] = run(seeds_[static_cast<std::size_t>(i)]);
    } else {
      // The lanes run PSO variants only: their estimate of the source is Gbest's position.
      results[i].estimate_mm = results[i].gbest_mm;
      judge(results[i]);
    }
  }
}

double RunWorkspace::field_value(const Eigen::Vector2d& p) const {
  // Surveys and synthetic maps are grids: call their interpolation without the virtual hop.
  return grid_ ? grid_->interpolate(p) : field_.rssi_dbm(p);
}

double RunWorkspace::reading(const Eigen::Vector2d& p) const {
  return round_reading(field_value(p), resolution_db_);
}

double RunWorkspace::stop_reading(int k, const Eigen::Vector2d& p) const {
  if (sensor_ == nullptr) return reading(p);
  const sensor::ReadingKey key{run_seed_, static_cast<std::uint32_t>(k + 1),
                               static_cast<std::uint32_t>(engine_.iteration()), 0};
  return round_reading(sensor_->measure(field_value(p), key).rssi_dbm, resolution_db_);
}

RunResult RunWorkspace::run(std::uint64_t seed, RunTrace* trace) {
  engine_.restart(seed);
  run_seed_ = seed;
  RunResult result;
  // Ideal robots and no pictures: the engine's fast path, the same numbers as the loop below
  // (tests/experiment/fast_path_test.cpp checks every variant and topology). It hands over
  // to the loop only on a non-finite reading, with the placement done.
  bool placed = false;
  if (ideal_ && trace == nullptr && sensor_ == nullptr) {
    placed = true;
    if (run_ideal(result)) return finish(result);
  }
  run_with_mover(seed, trace, placed, result);
  return finish(result);
}

bool RunWorkspace::run_ideal(RunResult& result) {
  const double q = resolution_db_;
  if (grid_) {
    // A local copy of the lookup, so its numbers stay in registers through the loop.
    const field::GridLookup lookup = grid_->lookup();
    if (q > 0.0) {
      return engine_.run_ideal(
          [lookup, q](const Eigen::Vector2d& p) { return -(std::round(lookup(p) / q) * q); },
          result.total_distance_mm, result.samples);
    }
    return engine_.run_ideal([lookup](const Eigen::Vector2d& p) { return -lookup(p); },
                             result.total_distance_mm, result.samples);
  }
  return engine_.run_ideal([this](const Eigen::Vector2d& p) { return -reading(p); },
                           result.total_distance_mm, result.samples);
}

void RunWorkspace::run_with_mover(std::uint64_t seed, RunTrace* trace, bool placed,
                                  RunResult& result) {
  const int n = engine_.size();
  outcome_.record_waypoints = trace != nullptr;
  if (trace) {
    trace->paths.assign(static_cast<std::size_t>(n), {});
    trace->routes.assign(static_cast<std::size_t>(n), {});
    trace->gbest_db.clear();
    outcome_.waypoints.assign(static_cast<std::size_t>(n), {});
  }

  // Iteration 0: the robots are placed at the initial positions (where the mover allows) and
  // sample there.
  if (!placed) {
    for (int k = 0; k < n; ++k) targets_[k] = engine_.target(k);
    mover_->place(targets_);
    mover_->begin_run(pso::run_seed(seed, kMoverSalt), targets_);
    for (int k = 0; k < n; ++k) {
      if (trace) {
        trace->paths[k].push_back(targets_[k]);
        trace->routes[k].push_back(targets_[k]);
      }
      engine_.tell(k, targets_[k], -stop_reading(k, targets_[k]));
    }
    result.samples = n;
    if (sensor_) result.duration_s = sensor_->stop_seconds();
    if (trace) trace->gbest_db.push_back(engine_.gbest_cost());
  }

  while (!engine_.finished()) {
    // The mover reads the engine's own arrays; they change only when the last report is told.
    const pso::Mask active = engine_.awaiting_mask();
    outcome_.extra_samples = 0;
    if (trace) {
      active.for_each([&](int k) { outcome_.waypoints[k].clear(); });
    }
    mover_->move(MoveRequest{engine_.iteration(), &engine_.positions(), &engine_.targets(), active},
                 field_, outcome_);
    result.samples += outcome_.extra_samples;
    double slowest_mm = 0.0;  // the robots drive at once: the iteration lasts the longest drive
    active.for_each([&](int k) {
      const Eigen::Vector2d& at = outcome_.executed[k];
      result.total_distance_mm += outcome_.distance_mm[k];
      slowest_mm = std::max(slowest_mm, outcome_.distance_mm[k]);
      ++result.samples;
      if (trace) {
        trace->paths[k].push_back(at);
        const auto& way = outcome_.waypoints[k];
        auto& route = trace->routes[k];
        if (way.size() >= 2) {
          route.insert(route.end(), way.begin() + 1, way.end());
        } else {
          route.push_back(at);
        }
      }
      engine_.tell(k, at, -stop_reading(k, at));
    });
    if (sensor_) {
      // A walk's own stops (Bug 1) lie on its robot's way, taken one after another.
      result.duration_s +=
          slowest_mm / speed_mm_s_ + sensor_->stop_seconds() * (1 + outcome_.extra_samples);
    }
    if (trace) trace->gbest_db.push_back(engine_.gbest_cost());
  }
}

RunResult RunWorkspace::finish(RunResult& result) const {
  result.gbest_db = engine_.gbest_cost();
  result.gbest_mm = engine_.gbest_position();
  result.iterations = engine_.completed_iterations();
  result.stop = engine_.stop_reason();
  result.estimate_mm = engine_.source_estimate();
  judge(result);
  if (sensor_) result.readings = static_cast<long>(result.samples) * sensor_->config().readings;
  return result;
}

void RunWorkspace::judge(RunResult& result) const {
  const auto judged = field::judge_estimate(field_, strongest_, result.estimate_mm);
  result.field_at_estimate_dbm = judged.field_dbm;
  result.estimate_error_mm = judged.error_mm;
}

MoverFactory ideal_movers() {
  return [] { return std::make_unique<IdealMover>(); };
}

std::vector<RunResult> run_many(const pso::Params& params, const field::Field& field,
                                std::uint64_t seed, int runs, const RunOptions& options) {
  std::vector<RunResult> results(static_cast<std::size_t>(std::max(runs, 0)));
  if (runs <= 0) return results;
  const MoverFactory movers = options.movers ? options.movers : ideal_movers();
  int threads =
      options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, runs);
  pso::validate(params, search_box(field));  // throw here, not inside a worker

  // Runs are handed out in chunks; each result lands at its run index, so the outcome is the same
  // for any number of threads. Chunks are small for the progress bar and the balance between
  // threads, and large enough that the lanes of run_batch() stay filled while runs of different
  // lengths end (a lane idles only at the end of a chunk).
  constexpr int kChunk = 64;
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  std::condition_variable finished;
  int workers_left = threads;
  const auto work = [&] {
    RunWorkspace ws(params, field, movers(), options.rssi_resolution_db, options.sensor.get(),
                    options.robot_speed_mm_s);
    if (options.strongest) ws.judge_against(*options.strongest);
    for (;;) {
      const int begin = next.fetch_add(kChunk);
      if (begin >= runs) break;
      const int end = std::min(begin + kChunk, runs);
      ws.run_batch(seed, begin, end, results.data() + begin);
      done.fetch_add(end - begin, std::memory_order_relaxed);
    }
    std::lock_guard<std::mutex> lock(mutex);
    --workers_left;
    finished.notify_all();
  };

  if (threads == 1 && !options.progress) {
    work();
    return results;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads));
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(100),
                              [&] { return workers_left == 0; })) {
      if (options.progress) {
        lock.unlock();
        options.progress(done.load(std::memory_order_relaxed), runs);
        lock.lock();
      }
    }
  }
  for (auto& t : pool) t.join();
  if (options.progress) options.progress(runs, runs);
  return results;
}

SetSummary summarise(const std::vector<RunResult>& results, const field::StrongestSpot& strongest,
                     double tolerance_db, double seconds) {
  SetSummary s;
  s.runs = static_cast<int>(results.size());
  s.seconds = seconds;
  if (results.empty()) return s;
  const double n = static_cast<double>(results.size());
  const double reference_db = -strongest.dbm;
  double gbest = 0.0, iterations = 0.0, distance = 0.0, samples = 0.0, error = 0.0;
  double readings = 0.0, duration = 0.0;
  int successes = 0, gbest_successes = 0;
  bool measured = true;
  for (const auto& r : results) {
    gbest += r.gbest_db;
    iterations += r.iterations;
    distance += r.total_distance_mm;
    samples += r.samples;
    error += r.estimate_error_mm;
    measured = measured && r.readings >= 0;
    readings += static_cast<double>(r.readings);
    duration += r.duration_s;
    if (r.gbest_db <= reference_db + tolerance_db) ++gbest_successes;
    if (r.field_at_estimate_dbm >= strongest.dbm - tolerance_db) ++successes;
  }
  s.gbest_success_rate = gbest_successes / n;
  s.avg_estimate_error_mm = error / n;
  if (measured) {
    s.avg_readings = readings / n;
    s.avg_duration_s = duration / n;
  }
  s.avg_gbest_db = gbest / n;
  s.avg_iterations = iterations / n;
  s.avg_total_distance_mm = distance / n;
  s.avg_samples = samples / n;
  s.success_rate = successes / n;
  double squares = 0.0;
  for (const auto& r : results)
    squares += (r.gbest_db - s.avg_gbest_db) * (r.gbest_db - s.avg_gbest_db);
  s.std_gbest_db = results.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  return s;
}

}  // namespace swarm::experiment

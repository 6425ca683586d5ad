#include "swarm/optimizer/core.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "point.hpp"
#include "swarm/core/error.hpp"
#include "swarm/optimizer/belief.hpp"
#include "swarm/pso/floor_of.hpp"

namespace swarm::optimizer {
namespace {

constexpr const char* kWhere = "optimizer";

/// -cost as dBm; a cost that was never measured (infinite) stays -inf.
double dbm_of(double cost) { return -cost; }

using detail::point;

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::kAccepted:
      return "accepted";
    case Verdict::kUnknownRobot:
      return "unknown robot";
    case Verdict::kWrongIteration:
      return "not the current iteration";
    case Verdict::kNotFinite:
      return "position or rssi not finite";
    case Verdict::kDuplicate:
      return "second sample of this robot in this iteration";
    case Verdict::kRobotLost:
      return "robot already marked lost";
    case Verdict::kOutsideArena:
      return "position outside the arena";
    case Verdict::kOtherRun:
      return "another run's message";
    case Verdict::kRunFinished:
      return "run finished";
  }
  return "?";
}

bool is_rejection(Verdict v) { return v != Verdict::kAccepted && v != Verdict::kRunFinished; }

swarm::msg::TerminationReason termination_of(pso::StopReason r) {
  switch (r) {
    case pso::StopReason::kRunning:
      return swarm::msg::TERMINATION_RUNNING;
    case pso::StopReason::kStalled:
      return swarm::msg::TERMINATION_STALLED;
    case pso::StopReason::kIterationCap:
      return swarm::msg::TERMINATION_MAX_ITERATIONS;
    case pso::StopReason::kNoParticles:
      return swarm::msg::TERMINATION_NO_ROBOTS;
  }
  return swarm::msg::TERMINATION_ABORTED;
}

void OptimizerCore::attach_floor() {
  if (!options_.floor) return;
  engine_.set_floor(pso::floor_of(options_.floor));
}

CoreOptions core_options(const OptimizerConfig& config, const std::string& run_id) {
  CoreOptions co;
  co.params = config.params;
  co.box = config.box();
  co.seed = config.engine_seed();
  for (const auto& r : config.world.robots) {
    co.robot_ids.push_back(r.id);
    co.starts.push_back(r.start_mm);
  }
  co.barrier_timeout_ns = static_cast<std::int64_t>(config.barrier_timeout_s * 1e9);
  co.robot_speed_mm_s = config.robot_speed_mm_s;
  co.plan_time_factor = config.plan_time_factor;
  co.run_id = run_id;
  if (config.world.obstacles && config.world.obstacles->floor()) {
    planning::PlanningOptions floor_options;
    floor_options.strategy = planning::StaticStrategy::kNone;
    floor_options.robot_radius_mm = config.world.robot_radius_mm;
    co.floor =
        std::make_shared<const planning::PlanningProblem>(*config.world.obstacles, floor_options);
  }
  return co;
}

OptimizerCore::OptimizerCore(CoreOptions options)
    : options_(std::move(options)), engine_(options_.params, options_.box, options_.seed) {
  attach_floor();
  const auto n = static_cast<std::size_t>(engine_.size());
  if (options_.robot_ids.size() != n) {
    throw_input_error(kWhere, "robots",
                      fmt::format("the swarm has {} particles but {} robots are given", n,
                                  options_.robot_ids.size()));
  }
  std::set<std::uint32_t> ids(options_.robot_ids.begin(), options_.robot_ids.end());
  if (ids.size() != n) throw_input_error(kWhere, "robots", "a robot id is used twice");
  if (!options_.starts.empty() && options_.starts.size() != n) {
    throw_input_error(kWhere, "robots",
                      fmt::format("{} robots but {} starts are given", n, options_.starts.size()));
  }
  if (options_.barrier_timeout_ns <= 0) {
    throw_input_error(kWhere, "barrier_timeout_s", "must be positive",
                      std::to_string(seconds(options_.barrier_timeout_ns)));
  }
  pending_.assign(n, std::nullopt);
  lost_at_.assign(n, -1);
}

int OptimizerCore::index_of(std::uint32_t robot_id) const {
  for (std::size_t k = 0; k < options_.robot_ids.size(); ++k) {
    if (options_.robot_ids[k] == robot_id) return static_cast<int>(k);
  }
  return -1;
}

int OptimizerCore::live_count() const {
  int live = 0;
  for (int k = 0; k < engine_.size(); ++k) live += engine_.live(k) ? 1 : 0;
  return live;
}

int OptimizerCore::reported_count() const {
  int n = 0;
  for (const auto& p : pending_) n += p ? 1 : 0;
  return n;
}

bool OptimizerCore::foreign_run(const std::string& run_id) const {
  // Hand-started services may leave the run id empty; only two different names disagree.
  return !run_id.empty() && !options_.run_id.empty() && run_id != options_.run_id;
}

std::optional<std::string> OptimizerCore::resume(const swarm::msg::SwarmState& state) {
  if (state.header().run_id() != options_.run_id) {
    return fmt::format("it belongs to run \"{}\", not \"{}\"", state.header().run_id().to_string(),
                       options_.run_id);
  }
  nlohmann::json snapshot;
  try {
    snapshot = nlohmann::json::parse(state.engine_state_json());
  } catch (const nlohmann::json::exception& e) {
    return fmt::format("engine_state_json is not JSON: {}", e.what());
  }
  std::optional<pso::Engine> restored;
  try {
    restored.emplace(pso::Engine::restore(snapshot));
  } catch (const std::exception& e) {
    return fmt::format("engine_state_json cannot be restored: {}", e.what());
  }
  const nlohmann::json ours = engine_.snapshot();
  const nlohmann::json theirs = restored->snapshot();
  if (ours["params"] != theirs["params"]) {
    return fmt::format("its PSO parameters {} differ from the configured {}",
                       theirs["params"].dump(), ours["params"].dump());
  }
  if (ours["box"] != theirs["box"]) return "its search box differs from this world's arena";
  const auto& particles = state.particles();
  if (particles.size() != options_.robot_ids.size()) return "its robots differ from this world's";
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (particles[k].robot_id() != options_.robot_ids[k]) {
      return "its robots differ from this world's (order or ids)";
    }
    if (particles[k].alive() != restored->live(static_cast<int>(k))) {
      return fmt::format("particle {} is alive in one part of the state and lost in the other", k);
    }
  }
  const bool says_running = state.termination() == swarm::msg::TERMINATION_RUNNING;
  if (says_running == restored->finished()) return "its termination and its engine disagree";

  engine_ = std::move(*restored);
  attach_floor();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    lost_at_[k] = particles[k].alive() ? -1 : static_cast<int>(particles[k].lost_at_iteration());
    pending_[k].reset();
  }
  termination_detail_ = state.termination_detail().to_string();
  barrier_armed_ = false;
  barrier_start_ns_.reset();
  resumed_ = true;
  return std::nullopt;
}

void OptimizerCore::start_barrier(ClockReading now) {
  barrier_armed_ = !engine_.finished();
  barrier_start_ns_ = now;
  last_progress_ns_.reset();
  plan_moves_ns_.reset();
}

std::int64_t plan_moves_ns(const swarm::msg::IterationPlan& plan, double speed_mm_s) {
  constexpr double kSecondPerSamplePoint = 1.0;
  std::map<std::uint32_t, double> slot_s;  // the longest move of each slot
  for (const auto& rp : plan.plans()) {
    const double s = rp.path_length_mm() / speed_mm_s +
                     kSecondPerSamplePoint * static_cast<double>(rp.sample_points().size());
    double& longest = slot_s[plan.sequential() ? rp.move_slot() : 0];
    longest = std::max(longest, s);
  }
  double total_s = 0.0;
  for (const auto& [slot, s] : slot_s) total_s += s;
  return static_cast<std::int64_t>(total_s * 1e9);
}

Verdict OptimizerCore::on_plan(const swarm::msg::IterationPlan& plan) {
  if (engine_.finished()) return Verdict::kRunFinished;
  if (foreign_run(plan.header().run_id().to_string())) return Verdict::kOtherRun;
  if (static_cast<std::int64_t>(plan.iteration()) != engine_.iteration()) {
    return Verdict::kWrongIteration;
  }
  // The deadline counts from the barrier's start (on_time), not from when the plan came.
  if (options_.robot_speed_mm_s > 0.0 && barrier_armed_) {
    plan_moves_ns_ = plan_moves_ns(plan, options_.robot_speed_mm_s);
  }
  return Verdict::kAccepted;
}

swarm::msg::IterationTargets OptimizerCore::issue_targets(ClockReading now) {
  swarm::msg::IterationTargets msg;
  msg.header().stamp_ns(now.value_or(0));
  msg.header().run_id(options_.run_id);
  msg.iteration(static_cast<std::uint32_t>(engine_.iteration()));
  for (int k = 0; k < engine_.size(); ++k) {
    if (!engine_.live(k)) continue;
    swarm::msg::RobotTarget t;
    t.robot_id(options_.robot_ids[k]);
    t.target(point(engine_.target(k)));
    // The engine's position is the executed one once the robot has sampled (iteration > 0).
    if (engine_.iteration() > 0) {
      t.start(point(engine_.position(k)));
      t.has_start(true);
    } else if (!options_.starts.empty()) {
      t.start(point(options_.starts[k]));
      t.has_start(true);
    }
    msg.targets().push_back(t);
  }
  start_barrier(now);
  return msg;
}

Verdict OptimizerCore::on_sample(const swarm::msg::RssiSample& sample, ClockReading now,
                                 Output& out) {
  if (engine_.finished()) return Verdict::kRunFinished;
  if (foreign_run(sample.header().run_id().to_string())) return Verdict::kOtherRun;
  const int k = index_of(sample.robot_id());
  if (k < 0) return Verdict::kUnknownRobot;
  if (static_cast<std::int64_t>(sample.iteration()) != engine_.iteration()) {
    return Verdict::kWrongIteration;
  }
  Eigen::Vector2d at(sample.position().x_mm(), sample.position().y_mm());
  if (!std::isfinite(at.x()) || !std::isfinite(at.y()) || !std::isfinite(sample.rssi_dbm())) {
    return Verdict::kNotFinite;
  }
  if (!engine_.live(k)) return Verdict::kRobotLost;
  if (pending_[k]) return Verdict::kDuplicate;
  const pso::Box& box = options_.box;
  const double slack = options_.arena_slack_mm;
  for (int d = 0; d < 2; ++d) {
    if (at[d] < box.lo[d] - slack || at[d] > box.hi[d] + slack) return Verdict::kOutsideArena;
    at[d] = std::min(std::max(at[d], box.lo[d]), box.hi[d]);
  }
  pending_[k] = Pending{at, -sample.rssi_dbm()};
  try_complete(now, out);
  return Verdict::kAccepted;
}

Verdict OptimizerCore::on_status(const swarm::msg::RobotStatus& status, ClockReading now,
                                 Output& out) {
  if (engine_.finished()) return Verdict::kRunFinished;
  if (foreign_run(status.header().run_id().to_string())) return Verdict::kOtherRun;
  const int k = index_of(status.robot_id());
  if (k < 0) return Verdict::kUnknownRobot;
  if (!engine_.live(k)) return Verdict::kAccepted;
  if (status.state() != swarm::msg::ROBOT_FAULT) {
    const bool progress =
        status.state() == swarm::msg::ROBOT_WAITING || status.state() == swarm::msg::ROBOT_MOVING ||
        status.state() == swarm::msg::ROBOT_SAMPLING || status.state() == swarm::msg::ROBOT_ARRIVED;
    if (progress && now && static_cast<std::int64_t>(status.iteration()) == engine_.iteration()) {
      last_progress_ns_ = std::max(last_progress_ns_.value_or(*now), *now);
    }
    return Verdict::kAccepted;
  }
  lose(k,
       fmt::format(
           "robot {} reported ROBOT_FAULT ({})", status.robot_id(),
           status.detail().size() == 0 ? std::string("no detail") : status.detail().to_string()),
       out);
  try_complete(now, out);
  return Verdict::kAccepted;
}

void OptimizerCore::on_time(ClockReading now, Output& out) {
  if (!now || !barrier_armed_ || engine_.finished()) return;
  if (!barrier_start_ns_) {  // the clock started after the targets went out
    barrier_start_ns_ = now;
    return;
  }
  const std::int64_t since =
      std::max(*barrier_start_ns_, last_progress_ns_.value_or(*barrier_start_ns_));
  std::optional<std::int64_t> plan_deadline;
  if (plan_moves_ns_) {
    plan_deadline = *barrier_start_ns_ +
                    static_cast<std::int64_t>(options_.plan_time_factor *
                                              static_cast<double>(*plan_moves_ns_)) +
                    options_.barrier_timeout_ns;
  }
  const bool overdue = plan_deadline && *now >= *plan_deadline;
  if (*now - since < options_.barrier_timeout_ns && !overdue) return;
  std::string progress =
      last_progress_ns_
          ? fmt::format(", the swarm's last progress at t={:.3f} s", seconds(*last_progress_ns_))
          : std::string(", no progress reported");
  if (overdue) {
    progress += fmt::format("; the plan's moves were due by t={:.3f} s", seconds(*plan_deadline));
  }
  for (int k = 0; k < engine_.size(); ++k) {
    if (!engine_.live(k) || pending_[k]) continue;
    lose(k,
         fmt::format("robot {} lost at iteration {}: no sample within {:g} s of the run's clock "
                     "(barrier from t={:.3f} s to t={:.3f} s{})",
                     options_.robot_ids[k], engine_.iteration(),
                     seconds(options_.barrier_timeout_ns), seconds(*barrier_start_ns_),
                     seconds(*now), progress),
         out);
  }
  try_complete(now, out);
}

void OptimizerCore::lose(int k, const std::string& why, Output& out) {
  lost_at_[k] = engine_.iteration();
  pending_[k].reset();
  engine_.mark_lost(k);
  out.losses.push_back(why);
}

void OptimizerCore::try_complete(ClockReading now, Output& out) {
  if (!engine_.finished()) {
    for (int k = 0; k < engine_.size(); ++k) {
      if (engine_.live(k) && !pending_[k]) return;  // still waiting for robot k
    }
    // Every live robot has reported: tell the engine in particle order, as the experiment
    // runner does (the per-particle updates do not depend on it, but the definition does).
    for (int k = 0; k < engine_.size(); ++k) {
      if (!pending_[k]) continue;
      const pso::TellStatus s = engine_.tell(k, pending_[k]->position, pending_[k]->cost);
      if (s != pso::TellStatus::kAccepted) {
        out.events.push_back(fmt::format("engine refused robot {}'s sample: {}",
                                         options_.robot_ids[k], pso::to_string(s)));
      }
    }
  } else if (!barrier_armed_) {
    return;  // already finished before this call: the final state is out
  }
  after_iteration(now, out);
}

void OptimizerCore::after_iteration(ClockReading now, Output& out) {
  for (auto& p : pending_) p.reset();
  barrier_armed_ = false;
  if (engine_.finished()) {
    const Eigen::Vector2d g = engine_.gbest_position();
    std::string gbest = engine_.gbest_particle() >= 0
                            ? fmt::format("Gbest {:.2f} dBm at ({:.0f}, {:.0f}) mm",
                                          dbm_of(engine_.gbest_cost()), g.x(), g.y())
                            : std::string("no Gbest (no sample was ever told)");
    if (engine_.params().variant == pso::Variant::kSurrogate && engine_.gbest_particle() >= 0) {
      // The surrogate's own estimate of the source (its best-mean sample), beside the best reading.
      const Eigen::Vector2d m = engine_.source_estimate();
      gbest += fmt::format("; model's estimate at ({:.0f}, {:.0f}) mm", m.x(), m.y());
    }
    switch (engine_.stop_reason()) {
      case pso::StopReason::kStalled:
        termination_detail_ =
            fmt::format("Gbest unchanged for {} iterations, after {} iterations; {}",
                        engine_.params().stall_iterations, engine_.completed_iterations(), gbest);
        break;
      case pso::StopReason::kIterationCap:
        termination_detail_ =
            fmt::format("max_iterations ({}) reached; {}", engine_.params().max_iterations, gbest);
        break;
      case pso::StopReason::kNoParticles:
        termination_detail_ =
            fmt::format("every robot lost (at iteration {}); {}", engine_.iteration(), gbest);
        break;
      case pso::StopReason::kRunning:
        break;
    }
    out.state = state(now);
    out.belief = belief(now);
    out.events.push_back("run over: " + termination_detail_);
    return;
  }
  out.state = state(now);
  out.belief = belief(now);
  out.targets = issue_targets(now);
}

swarm::msg::Belief OptimizerCore::belief(ClockReading now) const {
  return make_belief(engine_, options_.robot_ids, options_.run_id, now.value_or(0));
}

swarm::msg::SwarmState OptimizerCore::state(ClockReading now) const {
  swarm::msg::SwarmState s;
  s.header().stamp_ns(now.value_or(0));
  s.header().run_id(options_.run_id);
  s.iteration(static_cast<std::uint32_t>(std::max(engine_.completed_iterations(), 0)));
  s.variant(std::string(pso::to_string(engine_.params().variant)));
  s.topology(std::string(pso::to_string(engine_.params().topology)));
  const nlohmann::json snapshot = engine_.snapshot();
  nlohmann::json params = snapshot.at("params");
  if (engine_.params().variant == pso::Variant::kConstriction) {
    params["K"] = pso::constriction_k(engine_.params().c1 + engine_.params().c2);
  }
  s.parameters_json(params.dump());
  s.gbest(point(engine_.gbest_position()));
  s.gbest_dbm(dbm_of(engine_.gbest_cost()));
  s.stall_count(static_cast<std::uint32_t>(engine_.stall_count()));
  for (int k = 0; k < engine_.size(); ++k) {
    swarm::msg::ParticleState p;
    p.robot_id(options_.robot_ids[k]);
    p.alive(engine_.live(k));
    p.lost_at_iteration(static_cast<std::uint32_t>(std::max(lost_at_[k], 0)));
    p.position(point(engine_.position(k)));
    p.velocity(point(engine_.velocity(k)));
    p.pbest(point(engine_.pbest_position(k)));
    p.pbest_dbm(dbm_of(engine_.pbest_cost(k)));
    s.particles().push_back(p);
  }
  s.termination(termination_of(engine_.stop_reason()));
  s.termination_detail(engine_.finished() ? termination_detail_ : std::string());
  s.engine_state_json(snapshot.dump());
  return s;
}

}  // namespace swarm::optimizer

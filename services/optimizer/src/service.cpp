#include "swarm/optimizer/service.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <variant>

#include "swarm/core/log_throttle.hpp"
#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/optimizer/belief.hpp"
#include "swarm/optimizer/core.hpp"
#include "swarm/optimizer/state_file.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/inbox.hpp"
#include "swarm/service/launcher_watch.hpp"
#include "swarm/service/service_context.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::optimizer {
namespace {

using namespace std::chrono_literals;
using swarm::msg::IterationPlan;
using swarm::msg::RobotStatus;
using swarm::msg::RssiSample;
using swarm::msg::SwarmState;

/// How long to look for a swarm state to resume from (the transient-local history of a live
/// writer arrives within a few hundred ms of discovery). Not on a launcher's first start of the
/// run: there is nothing of the run to resume then, and the look was most of a fast search's
/// start-up (the state file is still read).
constexpr auto kResumeWindow = 1500ms;
/// How long to wait for a reader of the targets before publishing them anyway (they are transient
/// local: a late planner still gets them; the wait only makes the first log lines sensible).
constexpr auto kReaderWait = 2000ms;
/// Time the final state gets to reach its readers before the process exits.
constexpr auto kFinalDelivery = 300ms;
/// How long the final state's acknowledgement is waited for: a thousand robots' state is about
/// 80 KB, which a loaded host took over a second to deliver.
constexpr auto kFinalAckWait = 10s;
/// The loop's longest wait for an input.
constexpr auto kIdleWait = 10ms;

/// What the DDS threads hand to the loop thread.
using Input = std::variant<RssiSample, RobotStatus, IterationPlan>;

/// Swarm states seen during the resume window.
class StateCollector {
 public:
  void add(const SwarmState& s) {
    std::lock_guard<std::mutex> lock(mutex_);
    states_.push_back(s);
  }
  bool has_run(const std::string& run_id) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : states_) {
      if (s.header().run_id() == run_id) return true;
    }
    return false;
  }
  std::vector<SwarmState> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::move(states_);
  }

 private:
  std::mutex mutex_;
  std::vector<SwarmState> states_;
};

std::string describe_targets(const swarm::msg::IterationTargets& t) {
  return fmt::format("targets of iteration {} for {} robot(s)", t.iteration(), t.targets().size());
}

/// Swarm states of run `run_id` to resume from, latest first (the most completed iterations; a
/// finished one wins a tie): those on the bus when `look_on_bus` (within kResumeWindow), and the
/// state file's.
std::vector<SwarmState> resume_candidates(swarm::dds::Participant& participant,
                                          const std::string& run_id, const OptimizerConfig& config,
                                          bool look_on_bus,
                                          const std::function<bool()>& should_stop,
                                          spdlog::logger& log) {
  std::vector<SwarmState> candidates;
  if (look_on_bus) {
    StateCollector collector;
    auto state_reader = std::make_unique<swarm::dds::Reader<SwarmState>>(
        participant, swarm::dds::topics::kSwarmState,
        [&](const SwarmState& s, const eprosima::fastdds::dds::SampleInfo&) { collector.add(s); });
    swarm::dds::wait_until([&] { return collector.has_run(run_id) || should_stop(); },
                           std::chrono::duration_cast<std::chrono::milliseconds>(kResumeWindow));
    state_reader.reset();  // from here on the only swarm states are our own
    for (auto& s : collector.take()) {
      if (s.header().run_id() == run_id) candidates.push_back(std::move(s));
    }
  }
  if (!config.state_file.empty()) {
    std::string problem;
    if (auto s = load_state_file(config.state_file, &problem)) {
      candidates.push_back(std::move(*s));
    } else if (!problem.empty()) {
      log.warn("state file not used: {}", problem);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const SwarmState& a, const SwarmState& b) {
                     if (a.iteration() != b.iteration()) return a.iteration() > b.iteration();
                     return a.termination() != swarm::msg::TERMINATION_RUNNING &&
                            b.termination() == swarm::msg::TERMINATION_RUNNING;
                   });
  return candidates;
}

}  // namespace

class OptimizerService::Impl {
 public:
  Impl(const OptimizerConfig& config, const swarm::service::CommonOptions& options)
      : config_(config),
        started_(std::chrono::steady_clock::now()),
        context_(options, config.domain, config.run_id, config.world.clock, "optimizer", ""),
        core_(swarm::optimizer::core_options(config, context_.run_id)),
        targets_writer_(context_.participant, swarm::dds::topics::kTargets),
        state_writer_(context_.participant, swarm::dds::topics::kSwarmState),
        belief_writer_(context_.participant, swarm::dds::topics::kBelief),
        belief_grid_writer_(context_.participant, swarm::dds::topics::kBeliefGrid),
        rssi_reader_(context_.participant, swarm::dds::topics::kRssi, inbox_),
        status_reader_(context_.participant, swarm::dds::topics::kRobotStatus, inbox_),
        plan_reader_(context_.participant, swarm::dds::topics::kPlans, inbox_),
        start_number_(swarm::service::launcher_start_number()) {
    context_.health.set(swarm::service::HealthLevel::kOk,
                        "starting: looking for a swarm state to resume");
  }

  OptimizerSummary run();
  void stop() {
    context_.stop.request();
    inbox_.wake();
  }

 private:
  ClockReading now() const {
    if (!context_.clock->running()) return std::nullopt;
    return context_.clock->now_ns();
  }
  void resume();
  void wait_for_readers();
  void start_search();
  void step();
  void handle(const Input& input, ClockReading t, Output& out);
  void publish(const Output& out);
  void publish_state(const SwarmState& s);
  void publish_targets(const swarm::msg::IterationTargets& t);
  void publish_belief(const swarm::msg::Belief& b);
  void update_health();
  void deliver_final_state(std::chrono::steady_clock::time_point finished_at);
  void idle_after_end();
  void log_end() const;

  const OptimizerConfig config_;
  const std::chrono::steady_clock::time_point started_;
  swarm::service::ServiceContext context_;  // participant, run id, clock, health, stop
  OptimizerCore core_;
  swarm::dds::Writer<swarm::msg::IterationTargets> targets_writer_;
  swarm::dds::Writer<SwarmState> state_writer_;
  swarm::dds::Writer<swarm::msg::Belief> belief_writer_;
  swarm::dds::Writer<::foxglove::Grid> belief_grid_writer_;  // the belief's grid, for Foxglove
  swarm::service::Inbox<Input> inbox_;
  swarm::service::QueuedReader<RssiSample, Input> rssi_reader_;
  swarm::service::QueuedReader<RobotStatus, Input> status_reader_;
  swarm::service::QueuedReader<IterationPlan, Input> plan_reader_;  // times the barrier
  const std::optional<int> start_number_;
  swarm::LogThrottle rejects_;  // one kind per verdict
  OptimizerSummary summary_;
  std::uint32_t last_state_iteration_ = 0;
};

// The latest swarm state of this run, from the bus or the state file. Not looked for on the bus
// on a launcher's first start (see kResumeWindow).
void OptimizerService::Impl::resume() {
  const bool look_on_bus = !(start_number_ && *start_number_ == 0);
  const auto candidates = resume_candidates(
      context_.participant, context_.run_id, config_, look_on_bus,
      [this] { return context_.stop.requested(); }, *spdlog::default_logger());
  for (const auto& s : candidates) {
    if (auto why = core_.resume(s)) {
      spdlog::warn("not resuming from the swarm state of iteration {}: {}", s.iteration(), *why);
      continue;
    }
    spdlog::info("resuming run \"{}\" after iteration {} ({} of {} robots live{})", context_.run_id,
                 s.iteration(), core_.live_count(), core_.robot_ids().size(),
                 core_.finished() ? ", run already over" : "");
    break;
  }
  summary_.resumed = core_.resumed();
}

// Readers of the targets (the planner) and of the swarm state (under a launcher: as many as it
// names in kStateReadersEnv, every host's launcher and the recorder; a lab's other launchers
// could otherwise fill the count before the recorder matched, which then only got the last
// state). Without a resume window (a launcher's first start), a search of instant robots can be
// over before discovery has matched the launcher's reader; the final state then never reaches it
// (this process has exited with its history), and the launcher waits out its timeout. A reader
// matched later than this bounded wait still gets the history while the optimizer runs.
void OptimizerService::Impl::wait_for_readers() {
  const auto wait_left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
        kReaderWait - (std::chrono::steady_clock::now() - started_));
  };
  if (wait_left() > 0ms && !context_.stop.requested())
    targets_writer_.wait_for_readers(1, wait_left());
  const std::size_t state_readers =
      start_number_ ? static_cast<std::size_t>(swarm::service::launcher_state_readers().value_or(2))
                    : 1;
  if (wait_left() > 0ms && !context_.stop.requested()) {
    state_writer_.wait_for_readers(state_readers, wait_left());
  }
  spdlog::info(
      "optimizing with {} robot(s) on domain {}: {}, seed {} (world seed {}, run {}), "
      "barrier {:g} s on the {} clock{}; {} reader(s) of the targets, {} of {} of the swarm state",
      core_.robot_ids().size(), context_.participant_options.domain_id,
      pso::describe(config_.params), config_.engine_seed(), config_.world.seed, config_.run_index,
      config_.barrier_timeout_s, swarm::world::to_string(config_.world.clock.mode),
      config_.robot_speed_mm_s > 0
          ? fmt::format(", at most {:g} x the plan's moves at {:g} mm/s before it",
                        config_.plan_time_factor, config_.robot_speed_mm_s)
          : std::string(),
      targets_writer_.matched(), state_writer_.matched(), state_readers);
}

void OptimizerService::Impl::publish_state(const SwarmState& s) {
  // File first: whatever a reader has seen is on disk, so a kill right after is resumable.
  if (!config_.state_file.empty() && !save_state_file(config_.state_file, s)) {
    spdlog::error("could not write the state file {}", config_.state_file);
  }
  if (state_writer_.write(s)) {
    ++summary_.states_published;
    context_.health.count_out();
  } else {
    spdlog::error("could not publish the swarm state of iteration {}", s.iteration());
  }
  last_state_iteration_ = s.iteration();
  summary_.iterations = s.iteration();
  summary_.termination = s.termination();
  summary_.gbest_dbm = s.gbest_dbm();
}

// What the search believes goes out after the state it belongs to; a failure costs a picture,
// never the run.
void OptimizerService::Impl::publish_belief(const swarm::msg::Belief& b) {
  if (belief_writer_.write(b)) {
    context_.health.count_out();
  } else {
    spdlog::error("could not publish the belief of iteration {}", b.iteration());
  }
  if (const auto grid = swarm::optimizer::belief_grid(b)) {
    if (!belief_grid_writer_.write(*grid)) {
      spdlog::error("could not publish the belief grid of iteration {}", b.iteration());
    }
  }
}

void OptimizerService::Impl::publish_targets(const swarm::msg::IterationTargets& t) {
  if (targets_writer_.write(t)) {
    ++summary_.targets_published;
    context_.health.count_out();
    spdlog::debug("published {}", describe_targets(t));
  } else {
    spdlog::error("could not publish {}", describe_targets(t));
  }
}

void OptimizerService::Impl::update_health() {
  const int live = core_.live_count();
  const int n = static_cast<int>(core_.robot_ids().size());
  const auto level =
      live < n ? swarm::service::HealthLevel::kWarn : swarm::service::HealthLevel::kOk;
  const double gbest = -core_.engine().gbest_cost();
  context_.health.set(level, core_.finished()
                                 ? fmt::format("run over after iteration {}: Gbest {:.2f} dBm",
                                               last_state_iteration_, gbest)
                                 : fmt::format("iteration {}: {}/{} robots live, Gbest {:.2f} dBm",
                                               core_.iteration(), live, n, gbest));
}

// A resumed run's state goes out again; an unfinished run's first targets.
void OptimizerService::Impl::start_search() {
  if (core_.resumed()) {
    publish_state(core_.state(now()));
    publish_belief(core_.belief(now()));
  }
  if (!core_.finished()) {
    const auto t = core_.issue_targets(now());
    publish_targets(t);
    spdlog::info("published {}", describe_targets(t));
  }
  update_health();
}

void OptimizerService::Impl::handle(const Input& input, ClockReading t, Output& out) {
  context_.health.count_in();
  Verdict v;
  std::string what;
  if (const auto* s = std::get_if<RssiSample>(&input)) {
    v = core_.on_sample(*s, t, out);
    if (v == Verdict::kAccepted) ++summary_.samples_accepted;
    if (is_rejection(v)) {
      what = fmt::format("sample of robot {} for iteration {} (current {}, rssi {} dBm)",
                         s->robot_id(), s->iteration(), core_.iteration(), s->rssi_dbm());
    }
  } else if (const auto* st = std::get_if<RobotStatus>(&input)) {
    v = core_.on_status(*st, t, out);
    if (is_rejection(v)) what = fmt::format("status of robot {}", st->robot_id());
  } else {
    const auto& plan = std::get<IterationPlan>(input);
    v = core_.on_plan(plan);
    // A plan of an iteration already over (or not yet begun) is not the planner's fault.
    if (v == Verdict::kWrongIteration) return;
    if (is_rejection(v)) what = fmt::format("plan of iteration {}", plan.iteration());
  }
  if (!is_rejection(v)) return;
  ++summary_.rejected;
  context_.health.count_rejected();
  if (auto quiet = rejects_.admit(to_string(v))) {
    spdlog::warn("rejected {} ({}){}", what, to_string(v), swarm::LogThrottle::more(*quiet));
  }
}

void OptimizerService::Impl::publish(const Output& out) {
  for (const auto& e : out.losses) spdlog::warn("{}", e);
  for (const auto& e : out.events) spdlog::info("{}", e);
  if (out.state) publish_state(*out.state);
  if (out.belief) publish_belief(*out.belief);
  if (out.targets) publish_targets(*out.targets);
  if (out.state && out.state->termination() == swarm::msg::TERMINATION_RUNNING) {
    spdlog::info("iteration {} done: Gbest {:.2f} dBm, stall {}, {} robot(s) live",
                 out.state->iteration(), out.state->gbest_dbm(), out.state->stall_count(),
                 core_.live_count());
    update_health();
  }
}

// Everything that arrived, then the barrier's clock.
void OptimizerService::Impl::step() {
  const auto inputs = inbox_.take(kIdleWait);
  Output out;
  const ClockReading t = now();
  for (const auto& input : inputs) handle(input, t, out);
  core_.on_time(t, out);
  publish(out);
  if (core_.finished()) update_health();
}

// Gives the final state time to be delivered (and acknowledged) before leaving: with the
// process, the state leaves the bus.
void OptimizerService::Impl::deliver_final_state(
    std::chrono::steady_clock::time_point finished_at) {
  state_writer_.get()->wait_for_acknowledgments(
      eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(kFinalAckWait.count()), 0));
  const auto left = kFinalDelivery - (std::chrono::steady_clock::now() - finished_at);
  if (left > 0ns) swarm::Shutdown::wait_for(left);
}

// Without exit_when_done: idle until stopped; inputs after the end are not rejections.
void OptimizerService::Impl::idle_after_end() {
  while (!context_.stop.requested()) {
    swarm::Shutdown::wait_for(context_.stop.remaining(100ms));
    inbox_.take(0ms);
  }
}

void OptimizerService::Impl::log_end() const {
  spdlog::info(
      "stopping: {} iteration(s) completed, {} state(s) and {} target set(s) published, "
      "{} sample(s) accepted, {} input(s) rejected{}",
      summary_.iterations, summary_.states_published, summary_.targets_published,
      summary_.samples_accepted, summary_.rejected,
      summary_.finished ? ", run over" : ", run not over (a restart resumes it)");
}

OptimizerSummary OptimizerService::Impl::run() {
  resume();
  wait_for_readers();
  start_search();
  while (!context_.stop.requested() && !core_.finished()) step();
  if (core_.finished()) {
    const auto finished_at = std::chrono::steady_clock::now();
    if (config_.exit_when_done) {
      if (!context_.stop.requested()) deliver_final_state(finished_at);
    } else {
      idle_after_end();
    }
  }
  summary_.finished = core_.finished();
  if (summary_.finished) summary_.termination = termination_of(core_.engine().stop_reason());
  log_end();
  return summary_;
}

OptimizerService::OptimizerService(const OptimizerConfig& config,
                                   const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}
OptimizerService::~OptimizerService() = default;
OptimizerSummary OptimizerService::run() { return impl_->run(); }
void OptimizerService::stop() { impl_->stop(); }

}  // namespace swarm::optimizer

#include "swarm/optimizer/service.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <variant>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/optimizer/core.hpp"
#include "swarm/optimizer/state_file.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/launcher_watch.hpp"

namespace swarm::optimizer {
namespace {

using namespace std::chrono_literals;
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

/// What the DDS threads hand to the loop thread.
class Inbox {
 public:
  using Item = std::variant<RssiSample, RobotStatus>;
  void push(Item item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(item));
    }
    cv_.notify_one();
  }
  std::deque<Item> take(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, wait, [&] { return !items_.empty(); });
    std::deque<Item> out;
    out.swap(items_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> items_;
};

/// Logs the first rejection of each kind at once, then at most one line per kind per second with
/// the count of the ones it kept quiet about.
class RejectLog {
 public:
  void note(Verdict v, const std::string& what) {
    auto& e = entries_[v];
    const auto now = std::chrono::steady_clock::now();
    if (e.last.time_since_epoch().count() != 0 && now - e.last < 1s) {
      ++e.suppressed;
      return;
    }
    if (e.suppressed > 0) {
      spdlog::warn("rejected {} ({}), and {} more like it", what, to_string(v), e.suppressed);
    } else {
      spdlog::warn("rejected {} ({})", what, to_string(v));
    }
    e.last = now;
    e.suppressed = 0;
  }

 private:
  struct Entry {
    std::chrono::steady_clock::time_point last{};
    std::uint64_t suppressed = 0;
  };
  std::map<Verdict, Entry> entries_;
};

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

RunSummary run(const OptimizerConfig& config, const swarm::service::CommonOptions& options,
               const std::atomic<bool>* stop) {
  auto log = spdlog::default_logger();
  const auto started = std::chrono::steady_clock::now();
  swarm::Deadline deadline(options.duration_s);
  const auto should_stop = [&] {
    return swarm::Shutdown::requested() || deadline.expired() || (stop && stop->load());
  };

  const auto po = swarm::service::participant_options(options, config.domain, "swarm-optimizer");
  swarm::dds::Participant participant(po);
  const std::string run_id = swarm::service::resolve_run_id(options, config.run_id);
  const auto clock = swarm::service::make_clock(config.world.clock, participant);
  const auto now = [&]() -> ClockReading {
    if (!clock->running()) return std::nullopt;
    return clock->now_ns();
  };

  CoreOptions co;
  co.params = config.params;
  co.box = config.box();
  co.seed = config.engine_seed();
  for (const auto& r : config.world.robots) {
    co.robot_ids.push_back(r.id);
    co.starts.push_back(r.start_mm);
  }
  co.barrier_timeout_ns = static_cast<std::int64_t>(config.barrier_timeout_s * 1e9);
  co.run_id = run_id;
  OptimizerCore core(co);

  swarm::dds::Writer<swarm::msg::IterationTargets> targets_writer(participant,
                                                                  swarm::dds::topics::kTargets);
  swarm::dds::Writer<SwarmState> state_writer(participant, swarm::dds::topics::kSwarmState);
  swarm::service::HealthReporter health(participant, "optimizer", "", run_id);
  health.set(swarm::service::HealthLevel::Ok, "starting: looking for a swarm state to resume");

  Inbox inbox;
  swarm::dds::Reader<RssiSample> rssi_reader(
      participant, swarm::dds::topics::kRssi,
      [&](const RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) { inbox.push(s); });
  swarm::dds::Reader<RobotStatus> status_reader(
      participant, swarm::dds::topics::kRobotStatus,
      [&](const RobotStatus& s, const eprosima::fastdds::dds::SampleInfo&) { inbox.push(s); });

  // --- resume: the latest swarm state of this run, from the bus or the state file ----------
  // Not looked for on the bus on a launcher's first start (see kResumeWindow).
  const auto start_number = swarm::service::launcher_start_number();
  const auto candidates = resume_candidates(
      participant, run_id, config, !(start_number && *start_number == 0), should_stop, *log);
  for (const auto& s : candidates) {
    if (auto why = core.resume(s)) {
      log->warn("not resuming from the swarm state of iteration {}: {}", s.iteration(), *why);
      continue;
    }
    log->info("resuming run \"{}\" after iteration {} ({} of {} robots live{})", run_id,
              s.iteration(), core.live_count(), core.robot_ids().size(),
              core.finished() ? ", run already over" : "");
    break;
  }

  RunSummary summary;
  summary.resumed = core.resumed();
  RejectLog rejects;
  std::uint32_t last_state_iteration = 0;
  const auto publish_state = [&](const SwarmState& s) {
    // File first: whatever a reader has seen is on disk, so a kill right after is resumable.
    if (!config.state_file.empty() && !save_state_file(config.state_file, s)) {
      log->error("could not write the state file {}", config.state_file);
    }
    if (state_writer.write(s)) {
      ++summary.states_published;
      health.count_out();
    } else {
      log->error("could not publish the swarm state of iteration {}", s.iteration());
    }
    last_state_iteration = s.iteration();
    summary.iterations = s.iteration();
    summary.termination = s.termination();
    summary.gbest_dbm = s.gbest_dbm();
  };
  const auto publish_targets = [&](const swarm::msg::IterationTargets& t) {
    if (targets_writer.write(t)) {
      ++summary.targets_published;
      health.count_out();
      log->debug("published {}", describe_targets(t));
    } else {
      log->error("could not publish {}", describe_targets(t));
    }
  };
  const auto update_health = [&] {
    const int live = core.live_count();
    const int n = static_cast<int>(core.robot_ids().size());
    const auto level =
        live < n ? swarm::service::HealthLevel::Warn : swarm::service::HealthLevel::Ok;
    const double gbest = -core.engine().gbest_cost();
    health.set(level, core.finished()
                          ? fmt::format("run over after iteration {}: Gbest {:.2f} dBm",
                                        last_state_iteration, gbest)
                          : fmt::format("iteration {}: {}/{} robots live, Gbest {:.2f} dBm",
                                        core.iteration(), live, n, gbest));
  };

  // Readers of the targets (the planner) and of the swarm state (under a launcher: as many as it
  // names in kStateReadersEnv, every host's launcher and the recorder; a lab's other launchers
  // could otherwise fill the count before the recorder matched, which then only got the last
  // state). Without a resume window (a launcher's first start), a search of instant robots can be
  // over before discovery has matched the launcher's reader; the final state then never reaches it
  // (this process has exited with its history), and the launcher waits out its timeout. A reader
  // matched later than this bounded wait still gets the history while the optimizer runs.
  const auto wait_left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
        kReaderWait - (std::chrono::steady_clock::now() - started));
  };
  if (wait_left() > 0ms && !should_stop()) targets_writer.wait_for_readers(1, wait_left());
  const std::size_t state_readers =
      start_number ? static_cast<std::size_t>(swarm::service::launcher_state_readers().value_or(2))
                   : 1;
  if (wait_left() > 0ms && !should_stop()) {
    state_writer.wait_for_readers(state_readers, wait_left());
  }
  log->info(
      "optimizing with {} robot(s) on domain {}: {}, seed {} (world seed {}, run {}), "
      "barrier {:g} s on the {} clock; {} reader(s) of the targets, {} of {} of the swarm state",
      core.robot_ids().size(), po.domain_id, pso::describe(config.params), config.engine_seed(),
      config.world.seed, config.run_index, config.barrier_timeout_s,
      swarm::world::to_string(config.world.clock.mode), targets_writer.matched(),
      state_writer.matched(), state_readers);

  bool done_at_start = core.finished();
  if (core.resumed()) publish_state(core.state(now()));
  if (!done_at_start) {
    const auto t = core.issue_targets(now());
    publish_targets(t);
    log->info("published {}", describe_targets(t));
  }
  update_health();

  std::optional<std::chrono::steady_clock::time_point> finished_at;
  if (done_at_start) finished_at = std::chrono::steady_clock::now();
  while (!should_stop()) {
    if (finished_at) {
      if (config.exit_when_done) {
        // Give the final state time to be delivered (and acknowledged) before leaving: with
        // it, the state leaves the bus. A thousand robots' state is about 80 KB, which a loaded
        // host took over a second to deliver (the call returns once every reader has it).
        state_writer.get()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
        const auto left = kFinalDelivery - (std::chrono::steady_clock::now() - *finished_at);
        if (left > 0ns) swarm::Shutdown::wait_for(left);
        break;
      }
      swarm::Shutdown::wait_for(deadline.remaining(100ms));
      // Inputs after the end are not rejections; drop them.
      inbox.take(0ms);
      continue;
    }
    auto items = inbox.take(10ms);
    Output out;
    const ClockReading t = now();
    for (const auto& item : items) {
      health.count_in();
      Verdict v;
      std::string what;
      if (const auto* s = std::get_if<RssiSample>(&item)) {
        v = core.on_sample(*s, t, out);
        if (v == Verdict::accepted) ++summary.samples_accepted;
        if (is_rejection(v)) {
          what = fmt::format("sample of robot {} for iteration {} (current {}, rssi {} dBm)",
                             s->robot_id(), s->iteration(), core.iteration(), s->rssi_dbm());
        }
      } else {
        const auto& st = std::get<RobotStatus>(item);
        v = core.on_status(st, t, out);
        if (is_rejection(v)) what = fmt::format("status of robot {}", st.robot_id());
      }
      if (is_rejection(v)) {
        ++summary.rejected;
        health.count_rejected();
        rejects.note(v, what);
      }
    }
    core.on_time(t, out);
    for (const auto& e : out.losses) log->warn("{}", e);
    for (const auto& e : out.events) log->info("{}", e);
    if (out.state) publish_state(*out.state);
    if (out.targets) publish_targets(*out.targets);
    if (out.state && out.state->termination() == swarm::msg::TERMINATION_RUNNING) {
      log->info("iteration {} done: Gbest {:.2f} dBm, stall {}, {} robot(s) live",
                out.state->iteration(), out.state->gbest_dbm(), out.state->stall_count(),
                core.live_count());
      update_health();
    }
    if (core.finished()) {
      finished_at = std::chrono::steady_clock::now();
      update_health();
    }
  }
  summary.finished = core.finished();
  if (summary.finished) summary.termination = termination_of(core.engine().stop_reason());
  log->info(
      "stopping: {} iteration(s) completed, {} state(s) and {} target set(s) published, "
      "{} sample(s) accepted, {} input(s) rejected{}",
      summary.iterations, summary.states_published, summary.targets_published,
      summary.samples_accepted, summary.rejected,
      summary.finished ? ", run over" : ", run not over (a restart resumes it)");
  return summary;
}

}  // namespace swarm::optimizer

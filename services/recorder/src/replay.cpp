// swarm-recorder replay: a recording back onto its topics, paced by libs/recording's Player and
// steered from the terminal it runs in (keys) and over DDS (rt/swarm/replay/command, what the
// dashboard's replay bar sends); where it is goes out on rt/swarm/replay/status.
#include "swarm/recorder/replay.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "swarm/core/error.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/recorder/terminal_keys.hpp"
#include "swarm/recorder/topic_names.hpp"
#include "swarm/recording/player.hpp"
#include "swarm/recording/recording.hpp"
#include "swarm/service/health.hpp"

namespace swarm::recorder {
namespace {

using swarm::recording::Player;
using swarm::recording::TimeBase;

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Index of the first message of each iteration: the first rt/swarm/targets of that iteration
/// (the moment its targets went out).
std::vector<std::size_t> iteration_starts(const std::vector<swarm::recording::MessageRow>& rows) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].topic != swarm::dds::topics::kTargets.name) continue;
    const auto j = nlohmann::json::parse(rows[i].payload_json, nullptr, false);
    if (!j.is_object() || !j.contains("iteration") || !j["iteration"].is_number_unsigned())
      continue;
    const auto k = j["iteration"].get<std::size_t>();
    if (k == starts.size()) starts.push_back(i);  // the first of each, in order
  }
  return starts;
}

/// One command to the player, from a key or from the bus; false when it was not understood.
bool apply(Player& p, swarm::msg::ReplayCommandKind kind, double value, std::int64_t now) {
  switch (kind) {
    case swarm::msg::REPLAY_PAUSE:
      p.pause(now);
      return true;
    case swarm::msg::REPLAY_RESUME:
      p.resume(now);
      return true;
    case swarm::msg::REPLAY_TOGGLE:
      p.toggle(now);
      return true;
    case swarm::msg::REPLAY_RATE:
      return p.set_rate(value, now);
    case swarm::msg::REPLAY_SEEK_ITERATION:
      return value >= 0 && std::isfinite(value) &&
             p.seek_iteration(static_cast<std::size_t>(value), now);
    case swarm::msg::REPLAY_STEP_ITERATION: {
      if (!std::isfinite(value)) return false;
      const double k = static_cast<double>(p.iteration()) + std::round(value);
      return p.seek_iteration(static_cast<std::size_t>(std::max(k, 0.0)), now);
    }
    case swarm::msg::REPLAY_TIME_BASE:
      if (value != 0 && value != 1) return false;
      p.set_time_base(value == 1 ? TimeBase::kSource : TimeBase::kReceive, now);
      return true;
  }
  return false;
}

/// Keys: space pause/resume, n / p next / previous iteration, + / - twice / half the rate,
/// t the other time base, digits then Enter go to that iteration, q stop.
struct KeyPad {
  std::string digits;
  bool quit = false;
  bool on_key(Player& p, char c, std::int64_t now) {
    if (c >= '0' && c <= '9') {
      digits += c;
      return false;
    }
    const std::string typed = digits;
    digits.clear();
    switch (c) {
      case ' ':
        return apply(p, swarm::msg::REPLAY_TOGGLE, 0, now);
      case 'n':
        return apply(p, swarm::msg::REPLAY_STEP_ITERATION, 1, now);
      case 'p':
        return apply(p, swarm::msg::REPLAY_STEP_ITERATION, -1, now);
      case '+':
        return apply(p, swarm::msg::REPLAY_RATE, p.rate() == 0 ? 1 : p.rate() * 2, now);
      case '-':
        return apply(p, swarm::msg::REPLAY_RATE, p.rate() == 0 ? 1 : p.rate() / 2, now);
      case 't':
        return apply(p, swarm::msg::REPLAY_TIME_BASE, p.time_base() == TimeBase::kReceive ? 1 : 0,
                     now);
      case '\n':
      case '\r':
        return !typed.empty() && apply(p, swarm::msg::REPLAY_SEEK_ITERATION, std::stod(typed), now);
      case 'q':
        quit = true;
        return false;
      default:
        return false;
    }
  }
};

std::string describe(const Player& p, std::int64_t now) {
  return fmt::format("{} · iteration {}/{} · {} · {} time · {:.1f} of {:.1f} s · message {}/{}",
                     p.finished() ? "at the end"
                     : p.paused() ? "paused"
                                  : "playing",
                     p.iteration(), p.iterations(),
                     p.rate() == 0 ? std::string("no waiting") : fmt::format("{:g}x", p.rate()),
                     swarm::recording::to_string(p.time_base()),
                     static_cast<double>(p.media_ns(now)) / 1e9,
                     static_cast<double>(p.length_ns()) / 1e9, p.position(), p.size());
}

/// Waits, before the first message, for the bus's readers to match: the first samples of volatile
/// topics go to no one until discovery has matched their readers, and on a busy host that can
/// take seconds. Done when every replayed topic has a subscriber, or a second after the last new
/// match (a viewer's readers are matched in one burst; topics it does not read never will be), or
/// at `timeout_s` with no subscriber at all. Which topics nobody reads is named in the log.
void wait_for_subscribers(
    const std::map<std::string, std::unique_ptr<swarm::dds::DynamicWriter>>& writers,
    double timeout_s) {
  constexpr auto kSettled = std::chrono::seconds(1);
  const auto started = std::chrono::steady_clock::now();
  const auto deadline =
      started + std::chrono::milliseconds(static_cast<std::int64_t>(timeout_s * 1000));
  std::size_t matched = 0, topics_heard = 0;
  auto last_change = started;
  while (!swarm::Shutdown::requested()) {
    std::size_t now_matched = 0, now_heard = 0;
    for (const auto& [topic, w] : writers) {
      const auto m = w->matched();
      now_matched += m;
      now_heard += m > 0 ? 1 : 0;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now_matched != matched) last_change = now;
    matched = now_matched;
    topics_heard = now_heard;
    if (topics_heard == writers.size() || now >= deadline) break;
    if (matched > 0 && now - last_change >= kSettled) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::vector<std::string> unheard;
  for (const auto& [topic, w] : writers) {
    if (w->matched() == 0) unheard.push_back(topic);
  }
  if (unheard.empty()) {
    spdlog::info("every topic has a subscriber after {:.2f} s", waited);
  } else if (topics_heard > 0) {
    spdlog::info("{} of {} topics have a subscriber after {:.2f} s; nobody reads {}", topics_heard,
                 writers.size(), waited, fmt::join(unheard, ", "));
  } else {
    spdlog::warn("no subscriber after {:.1f} s: replaying anyway (--wait-for-subscribers)", waited);
  }
}

}  // namespace

std::int64_t replay(const ReplayOptions& options, const swarm::service::CommonOptions& common) {
  if (options.speed < 0)
    throw_input_error("--speed", "", "must be >= 0", std::to_string(options.speed));
  if (!(options.wait_for_subscribers_s >= 0) || options.wait_for_subscribers_s > 3600) {
    throw_input_error("--wait-for-subscribers", "", "must be 0 to 3600 seconds",
                      std::to_string(options.wait_for_subscribers_s));
  }
  if (options.time_base != "receive" && options.time_base != "source") {
    throw_input_error("--time-base", "", "must be receive or source", options.time_base);
  }
  swarm::recording::Recording recording(options.recording,
                                        swarm::recording::Recording::Mode::kReadOnly);
  const auto topics = full_topic_names(options.topics);
  std::vector<swarm::recording::MessageRow> rows;
  recording.for_each_message(options.run_id, topics,
                             [&](const swarm::recording::MessageRow& r) { rows.push_back(r); });
  if (rows.empty()) {
    spdlog::warn("nothing to replay in {}", options.recording.string());
    return 0;
  }
  swarm::dds::Participant participant(
      swarm::service::participant_options(common, 0, "swarm-recorder-replay"));
  std::map<std::string, std::unique_ptr<swarm::dds::DynamicWriter>> writers;
  for (const auto& r : rows) {
    if (writers.count(r.topic)) continue;
    const auto* spec = swarm::dds::find_topic(r.topic);
    // A topic this build does not know is skipped (reported below); so are replay commands and
    // statuses recorded from another replay: this one speaks for itself.
    if (!spec || r.topic == swarm::dds::topics::kReplayCommand.name ||
        r.topic == swarm::dds::topics::kReplayStatus.name) {
      continue;
    }
    writers[r.topic] = std::make_unique<swarm::dds::DynamicWriter>(participant, *spec);
  }
  std::mutex commands_mutex;
  std::deque<swarm::msg::ReplayCommand> commands;
  const std::string run_id = rows.front().run_id;
  swarm::dds::Reader<swarm::msg::ReplayCommand> command_reader(
      participant, swarm::dds::topics::kReplayCommand,
      [&](const swarm::msg::ReplayCommand& c, const eprosima::fastdds::dds::SampleInfo&) {
        const std::string for_run = c.header().run_id().to_string();
        if (!for_run.empty() && for_run != run_id) return;  // another replay's
        std::lock_guard<std::mutex> lock(commands_mutex);
        if (commands.size() < 256) commands.push_back(c);
      });
  swarm::dds::Writer<swarm::msg::ReplayStatus> status_writer(participant,
                                                             swarm::dds::topics::kReplayStatus);
  wait_for_subscribers(writers, options.wait_for_subscribers_s);

  std::vector<std::int64_t> receive, source;
  for (const auto& r : rows) {
    receive.push_back(r.receive_stamp_ns);
    source.push_back(r.source_stamp_ns);
  }
  Player player(receive, source, iteration_starts(rows), options.speed,
                options.time_base == "source" ? TimeBase::kSource : TimeBase::kReceive,
                steady_ns());
  TerminalKeys keys;
  KeyPad pad;
  if (keys.active()) {
    spdlog::info(
        "keys: space pause/resume, n/p next/previous iteration, +/- rate, t time base, "
        "digits+Enter go to iteration, q stop");
  }
  auto publish_status = [&](std::int64_t now) {
    swarm::msg::ReplayStatus s;
    s.header().stamp_ns(swarm::service::wall_ns());
    s.header().run_id(run_id);
    s.recording(options.recording.string().substr(0, 256));
    s.paused(player.paused());
    s.finished(player.finished());
    s.rate(player.rate());
    s.time_base(swarm::recording::to_string(player.time_base()));
    s.iteration(static_cast<std::uint32_t>(player.iteration()));
    s.iterations(static_cast<std::uint32_t>(player.iterations()));
    s.position(player.position());
    s.messages(player.size());
    s.media_s(static_cast<double>(player.media_ns(now)) / 1e9);
    s.length_s(static_cast<double>(player.length_ns()) / 1e9);
    status_writer.write(s);
  };

  std::int64_t written = 0, skipped = 0;
  std::int64_t next_status = 0;
  while (!swarm::Shutdown::requested() && !pad.quit) {
    auto now = steady_ns();
    bool changed = false;
    {
      std::deque<swarm::msg::ReplayCommand> batch;
      {
        std::lock_guard<std::mutex> lock(commands_mutex);
        batch.swap(commands);
      }
      for (const auto& c : batch) {
        if (apply(player, c.command(), c.value(), now)) {
          changed = true;
          spdlog::info("{} (asked by {})", describe(player, now), c.from().to_string());
        } else {
          spdlog::warn("replay command {} with value {} from {} not applied", c.command(),
                       c.value(), c.from().to_string());
        }
      }
    }
    while (auto i = player.take_due(now)) {
      const auto& r = rows[*i];
      auto it = writers.find(r.topic);
      if (it == writers.end() || !it->second->write_cdr(r.payload_cdr)) {
        ++skipped;
      } else {
        ++written;
      }
      if (swarm::Shutdown::requested()) break;
    }
    if (changed || now >= next_status) {
      publish_status(now);
      next_status = now + 500'000'000;
    }
    if (player.finished() && !options.hold) break;
    // Sleep until the next message is due, a key comes, or 50 ms (commands from the bus).
    now = steady_ns();
    const auto due = player.next_due_ns(now);
    const auto wait = std::chrono::milliseconds(
        due ? std::clamp<std::int64_t>((*due - now) / 1'000'000, 0, 50) : 50);
    if (wait.count() == 0) continue;
    if (auto key = keys.next(wait)) {
      if (pad.on_key(player, *key, steady_ns())) {
        const auto at = steady_ns();
        spdlog::info("{}", describe(player, at));
        publish_status(at);
      }
    }
  }
  publish_status(steady_ns());
  if (skipped) spdlog::warn("replay: {} message(s) could not be replayed", skipped);
  // Let reliable writers deliver what is still in flight before the participant goes.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return written;
}

}  // namespace swarm::recorder

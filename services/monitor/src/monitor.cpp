#include "swarm/monitor/monitor.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/raw_reader.hpp"
#include "swarm/service/health.hpp"

namespace swarm::monitor {
namespace {

swarm::dds::ParticipantOptions participant_options(const swarm::service::CommonOptions& common) {
  return swarm::service::participant_options(common, 0, "swarm-monitor");
}

const swarm::dds::TopicSpec& topic_or_fail(const std::string& name) {
  const auto* spec = swarm::dds::find_topic(name);
  if (!spec) {
    std::string known;
    for (const auto& t : swarm::dds::all_topics()) {
      known += known.empty() ? "" : ", ";
      known += t.name;
    }
    throw_input_error("topic", "", "unknown topic (known: " + known + ")", name);
  }
  return *spec;
}

/// Calls `report(seconds)` at the end of every window of `window_s` until --duration or SIGINT;
/// returns the seconds watched.
double each_window(const swarm::service::CommonOptions& common, double window_s,
                   const std::function<void(double)>& report) {
  if (!(window_s > 0)) throw_input_error("--window", "", "must be > 0", std::to_string(window_s));
  swarm::Deadline deadline(common.duration_s);
  const auto start = std::chrono::steady_clock::now();
  const auto window =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(window_s));
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    const auto begin = std::chrono::steady_clock::now();
    swarm::Shutdown::wait_for(deadline.remaining(window));
    report(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double per_second(double n, double secs) { return secs > 0 ? n / secs : 0.0; }

}  // namespace

void print_topic_table(std::ostream& out) {
  for (const auto& t : swarm::dds::all_topics()) {
    out << std::left << std::setw(28) << t.name << std::setw(40) << t.type_name
        << swarm::dds::writer_profile(t.qos) << "  " << t.summary << '\n';
  }
}

int list_topics(const swarm::service::CommonOptions& common, double wait_s, std::ostream& out) {
  swarm::dds::Participant participant(participant_options(common));
  swarm::Shutdown::wait_for(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(wait_s)));
  struct Counts {
    std::string type;
    int writers = 0, readers = 0;
  };
  std::map<std::string, Counts> topics;
  for (const auto& e : participant.discovered()) {
    if (!e.alive) continue;
    auto& c = topics[e.topic];
    c.type = e.type_name;
    (e.is_writer ? c.writers : c.readers)++;
  }
  out << std::left << std::setw(28) << "TOPIC" << std::setw(40) << "TYPE"
      << "WRITERS READERS\n";
  for (const auto& [name, c] : topics) {
    out << std::left << std::setw(28) << name << std::setw(40) << c.type << std::setw(8)
        << c.writers << c.readers << '\n';
  }
  return static_cast<int>(topics.size());
}

std::uint64_t echo(const swarm::service::CommonOptions& common, const std::string& topic,
                   std::optional<std::uint64_t> count, std::ostream& out) {
  const auto& spec = topic_or_fail(topic);
  swarm::dds::Participant participant(participant_options(common));
  // The listener only queues the bytes; this thread decodes and prints, so a slow terminal or
  // pipe never holds up a DDS thread.
  std::mutex mutex;
  std::vector<swarm::dds::RawSample> queued;
  swarm::dds::RawReader reader(participant, spec, [&](swarm::dds::RawSample&& s) {
    std::lock_guard<std::mutex> lock(mutex);
    queued.push_back(std::move(s));
  });
  swarm::dds::CdrDecoder decoder(spec);
  std::uint64_t printed = 0;
  auto print_queued = [&] {
    std::vector<swarm::dds::RawSample> batch;
    {
      std::lock_guard<std::mutex> lock(mutex);
      batch.swap(queued);
    }
    for (const auto& s : batch) {
      if (count && printed >= *count) break;
      try {
        out << swarm::dds::json_line(decoder.to_json(s.cdr)) << '\n';
        ++printed;
      } catch (const swarm::dds::DdsError& e) {
        spdlog::warn("{}", e.what());  // bytes that do not decode: reported, not printed
      }
    }
    out << std::flush;
    if (count && printed >= *count) swarm::Shutdown::request();
  };
  swarm::Deadline deadline(common.duration_s);
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    swarm::Shutdown::wait_for(deadline.remaining(std::chrono::milliseconds(20)));
    print_queued();
  }
  print_queued();
  return printed;
}

double rate(const swarm::service::CommonOptions& common, const std::string& topic, double window_s,
            std::ostream& out) {
  const auto& spec = topic_or_fail(topic);
  swarm::dds::Participant participant(participant_options(common));
  std::mutex mutex;
  std::map<std::int64_t, std::uint64_t> per_robot;  // -1: messages without robot_id
  std::uint64_t window_total = 0, total = 0;
  swarm::dds::CdrDecoder decoder(spec);  // a few microseconds a sample: cheap enough here
  swarm::dds::RawReader reader(participant, spec, [&](swarm::dds::RawSample&& s) {
    std::lock_guard<std::mutex> lock(mutex);
    nlohmann::json json;
    try {
      json = decoder.to_json(s.cdr);
    } catch (const swarm::dds::DdsError&) {
      json = nlohmann::json::object();  // counted, without a robot
    }
    auto id = json.find("robot_id");
    per_robot[id != json.end() && id->is_number_integer() ? id->get<std::int64_t>() : -1]++;
    ++window_total;
    ++total;
  });
  const double elapsed = each_window(common, window_s, [&](double secs) {
    std::lock_guard<std::mutex> lock(mutex);
    nlohmann::json line{{"topic", spec.name},
                        {"window_s", secs},
                        {"rate_hz", per_second(static_cast<double>(window_total), secs)},
                        {"lost", reader.drops().lost()}};
    nlohmann::json robots = nlohmann::json::object();
    for (const auto& [id, n] : per_robot) {
      if (id >= 0) robots[std::to_string(id)] = per_second(static_cast<double>(n), secs);
    }
    if (!robots.empty()) line["per_robot_hz"] = robots;
    out << line.dump() << '\n' << std::flush;
    per_robot.clear();
    window_total = 0;
  });
  return elapsed > 0 ? static_cast<double>(total) / elapsed : 0.0;
}

double bandwidth(const swarm::service::CommonOptions& common, const std::string& topic,
                 double window_s, std::ostream& out) {
  const auto& spec = topic_or_fail(topic);
  swarm::dds::Participant participant(participant_options(common));
  std::mutex mutex;
  std::uint64_t messages = 0, bytes = 0, min_size = 0, max_size = 0, total_bytes = 0;
  swarm::dds::RawReader reader(participant, spec, [&](swarm::dds::RawSample&& s) {
    std::lock_guard<std::mutex> lock(mutex);
    const std::uint64_t size = s.cdr.size();
    min_size = messages == 0 ? size : std::min(min_size, size);
    max_size = std::max(max_size, size);
    ++messages;
    bytes += size;
    total_bytes += size;
  });
  const double elapsed = each_window(common, window_s, [&](double secs) {
    std::lock_guard<std::mutex> lock(mutex);
    nlohmann::json line{{"topic", spec.name},
                        {"window_s", secs},
                        {"bytes_per_s", per_second(static_cast<double>(bytes), secs)},
                        {"messages", messages},
                        {"lost", reader.drops().lost()}};
    if (messages > 0) {
      line["size_bytes"] = {{"mean", static_cast<double>(bytes) / static_cast<double>(messages)},
                            {"min", min_size},
                            {"max", max_size}};
    }
    out << line.dump() << '\n' << std::flush;
    messages = bytes = min_size = max_size = 0;
  });
  return per_second(static_cast<double>(total_bytes), elapsed);
}

double delay(const swarm::service::CommonOptions& common, const std::string& topic, double window_s,
             std::ostream& out) {
  const auto& spec = topic_or_fail(topic);
  swarm::dds::Participant participant(participant_options(common));
  std::mutex mutex;
  std::vector<double> window_ms;
  double total_ms = 0;
  std::uint64_t total = 0;
  swarm::dds::RawReader reader(participant, spec, [&](swarm::dds::RawSample&& s) {
    const double ms = static_cast<double>(s.receive_stamp_ns - s.source_stamp_ns) / 1e6;
    std::lock_guard<std::mutex> lock(mutex);
    window_ms.push_back(ms);
    total_ms += ms;
    ++total;
  });
  each_window(common, window_s, [&](double secs) {
    std::lock_guard<std::mutex> lock(mutex);
    nlohmann::json line{{"topic", spec.name}, {"window_s", secs}, {"messages", window_ms.size()}};
    if (!window_ms.empty()) {
      double sum = 0, lo = window_ms.front(), hi = window_ms.front();
      for (double v : window_ms) {
        sum += v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      const double mean = sum / static_cast<double>(window_ms.size());
      double var = 0;
      for (double v : window_ms) var += (v - mean) * (v - mean);
      line["delay_ms"] = {{"mean", mean},
                          {"min", lo},
                          {"max", hi},
                          {"std_dev", std::sqrt(var / static_cast<double>(window_ms.size()))}};
    }
    out << line.dump() << '\n' << std::flush;
    window_ms.clear();
  });
  return total > 0 ? total_ms / static_cast<double>(total) : 0.0;
}

std::uint64_t drops(const swarm::service::CommonOptions& common,
                    const std::vector<std::string>& topics, double window_s, std::ostream& out) {
  std::vector<const swarm::dds::TopicSpec*> specs;
  for (const auto& t : topics) specs.push_back(&topic_or_fail(t));
  if (specs.empty()) {
    for (const auto& t : swarm::dds::all_topics()) specs.push_back(&t);
  }
  swarm::dds::Participant participant(participant_options(common));
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;
  for (const auto* spec : specs) {
    readers.push_back(std::make_unique<swarm::dds::RawReader>(participant, *spec,
                                                              [](swarm::dds::RawSample&&) {}));
  }
  std::uint64_t lost = 0;
  each_window(common, window_s, [&](double secs) {
    lost = 0;
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const auto counts = readers[i]->drops();
      lost += counts.lost();
      auto line = swarm::dds::to_json(counts);
      line["topic"] = specs[i]->name;
      line["window_s"] = secs;
      out << line.dump() << '\n';
    }
    out << std::flush;
  });
  return lost;
}

}  // namespace swarm::monitor

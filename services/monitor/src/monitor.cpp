#include "swarm/monitor/monitor.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <iomanip>
#include <map>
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
        out << decoder.to_json(s.cdr).dump() << '\n';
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
  if (!(window_s > 0)) throw_input_error("--window", "", "must be > 0", std::to_string(window_s));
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
  swarm::Deadline deadline(common.duration_s);
  const auto start = std::chrono::steady_clock::now();
  const auto window =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(window_s));
  while (!swarm::Shutdown::requested() && !deadline.expired()) {
    const auto begin = std::chrono::steady_clock::now();
    swarm::Shutdown::wait_for(deadline.remaining(window));
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::lock_guard<std::mutex> lock(mutex);
    nlohmann::json line{{"topic", spec.name},
                        {"window_s", secs},
                        {"rate_hz", secs > 0 ? static_cast<double>(window_total) / secs : 0.0}};
    nlohmann::json robots = nlohmann::json::object();
    for (const auto& [id, n] : per_robot) {
      if (id >= 0) robots[std::to_string(id)] = secs > 0 ? static_cast<double>(n) / secs : 0.0;
    }
    if (!robots.empty()) line["per_robot_hz"] = robots;
    out << line.dump() << '\n' << std::flush;
    per_robot.clear();
    window_total = 0;
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return elapsed > 0 ? static_cast<double>(total) / elapsed : 0.0;
}

}  // namespace swarm::monitor

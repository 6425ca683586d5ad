#pragma once
// swarm-monitor: look at a running system from any machine on its DDS domain.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "swarm/dds/drop_counter.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::monitor {

/// The system's topics (from the topic table), one per line.
void print_topic_table(std::ostream& out);

/// Waits `wait_s` for discovery, then prints every topic seen with its type and the number of
/// writers and readers. Returns the number of topics seen.
int list_topics(const swarm::service::CommonOptions& common, double wait_s, std::ostream& out);

/// Prints each sample of `topic` as one JSON line until `count` samples, the --duration deadline or
/// SIGINT. Returns the number of samples printed.
std::uint64_t echo(const swarm::service::CommonOptions& common, const std::string& topic,
                   std::optional<std::uint64_t> count, std::ostream& out);

/// Prints the rate of `topic` (total and per robot) every `window_s` until --duration or SIGINT.
/// Returns the overall mean rate in Hz.
double rate(const swarm::service::CommonOptions& common, const std::string& topic, double window_s,
            std::ostream& out);

/// Prints the bandwidth of `topic` every `window_s`, like `ros2 topic bw`: bytes per second,
/// messages and their serialized sizes (mean, min, max) in the window, and the samples lost so far.
/// Returns the overall mean in bytes per second.
double bandwidth(const swarm::service::CommonOptions& common, const std::string& topic,
                 double window_s, std::ostream& out);

/// Prints the delay of `topic` every `window_s`, like `ros2 topic delay`: receive time minus the
/// writer's DDS source timestamp, in ms (mean, min, max, standard deviation) over the window.
/// Returns the overall mean delay in ms (0 without samples).
double delay(const swarm::service::CommonOptions& common, const std::string& topic, double window_s,
             std::ostream& out);

/// Prints, every `window_s`, one line per topic of `topics` (every topic when empty): samples
/// received and lost per writer (sequence gaps, swarm/dds/drop_counter.hpp) and Fast DDS's
/// sample-lost count. Returns the samples lost over all topics.
std::uint64_t drops(const swarm::service::CommonOptions& common,
                    const std::vector<std::string>& topics, double window_s, std::ostream& out);

}  // namespace swarm::monitor

#pragma once
// swarm-monitor: look at a running system from any machine on its DDS domain.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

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

}  // namespace swarm::monitor

#pragma once
// `swarm-recorder replay`: a recording written back onto its topics, paced by
// swarm::recording::Player and steered from the terminal's keys and over rt/swarm/replay/command.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "swarm/service/cli.hpp"

namespace swarm::recorder {

struct ReplayOptions {
  std::filesystem::path recording;
  std::string run_id;
  std::vector<std::string> topics;
  double speed = 1.0;                   ///< 1 = recorded timing, 0 = as fast as possible
  double wait_for_subscribers_s = 5.0;  ///< at most this long for every topic's first reader
  std::string time_base = "receive";    ///< pace by "receive" or "source" stamps
  bool hold = false;  ///< stay at the end (steerable) until q or SIGINT instead of exiting
};
/// Returns the number of messages replayed.
std::int64_t replay(const ReplayOptions& options, const swarm::service::CommonOptions& common);

}  // namespace swarm::recorder

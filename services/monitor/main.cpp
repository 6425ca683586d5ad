// swarm-monitor: list topics, echo any of them as JSON lines, measure rates, bandwidth, delay
// and lost samples.
#include <CLI/CLI.hpp>
#include <iostream>

#include "swarm/core/logging.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/log_bridge.hpp"
#include "swarm/monitor/monitor.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-monitor: watch a running swarm on its DDS domain (every type in idl/ is "
      "decoded from its TypeObject)."};
  app.require_subcommand(1);
  app.fallthrough();  // common options (--domain, --duration, ...) may follow the subcommand
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);

  auto* topics_cmd = app.add_subcommand("topics", "print the system's topic table (no DDS needed)");
  double wait_s = 2.0;
  auto* list_cmd = app.add_subcommand("list", "list the topics discovered on the domain");
  list_cmd->add_option("--wait", wait_s, "seconds to listen for discovery")->capture_default_str();
  std::string topic;
  std::optional<std::uint64_t> count;
  auto* echo_cmd = app.add_subcommand("echo", "print each sample of a topic as one JSON line");
  echo_cmd->add_option("topic", topic, "topic name, e.g. rt/swarm/poses or poses")->required();
  echo_cmd->add_option("-n,--count", count, "stop after this many samples");
  double window_s = 1.0;
  auto* rate_cmd =
      app.add_subcommand("rate", "print a topic's rate (total and per robot) as JSON lines");
  rate_cmd->add_option("topic", topic, "topic name")->required();
  rate_cmd->add_option("--window", window_s, "seconds per measurement")->capture_default_str();

  auto* bw_cmd = app.add_subcommand(
      "bw", "print a topic's bandwidth (bytes/s, message sizes) as JSON lines, like ros2 topic bw");
  bw_cmd->add_option("topic", topic, "topic name")->required();
  bw_cmd->add_option("--window", window_s, "seconds per measurement")->capture_default_str();
  auto* delay_cmd = app.add_subcommand(
      "delay",
      "print the delay of a topic's samples (receive time minus the writer's source timestamp, ms) "
      "as JSON lines, like ros2 topic delay");
  delay_cmd->add_option("topic", topic, "topic name")->required();
  delay_cmd->add_option("--window", window_s, "seconds per measurement")->capture_default_str();
  std::vector<std::string> drop_topics;
  auto* drops_cmd = app.add_subcommand(
      "drops",
      "print, per topic and per writer, the samples received and lost (sequence gaps) and Fast "
      "DDS's sample-lost count, as JSON lines");
  drops_cmd->add_option("topics", drop_topics, "topic names (default: every topic)");
  drops_cmd->add_option("--window", window_s, "seconds between reports")->capture_default_str();

  return swarm::service::guarded_main("swarm-monitor", app, [&] {
    app.parse(argc, argv);
    auto log = swarm::make_logger("monitor", options.log_level);
    swarm::dds::forward_fastdds_log(log);
    swarm::Shutdown::install_signal_handlers();
    if (*topics_cmd) {
      swarm::monitor::print_topic_table(std::cout);
    } else if (*list_cmd) {
      swarm::monitor::list_topics(options, wait_s, std::cout);
    } else if (*echo_cmd) {
      swarm::monitor::echo(options, topic, count, std::cout);
    } else if (*rate_cmd) {
      swarm::monitor::rate(options, topic, window_s, std::cout);
    } else if (*bw_cmd) {
      swarm::monitor::bandwidth(options, topic, window_s, std::cout);
    } else if (*delay_cmd) {
      swarm::monitor::delay(options, topic, window_s, std::cout);
    } else if (*drops_cmd) {
      swarm::monitor::drops(options, drop_topics, window_s, std::cout);
    }
    return 0;
  });
}

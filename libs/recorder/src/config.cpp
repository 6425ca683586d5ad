#include "swarm/recorder/config.hpp"

#include <nlohmann/json.hpp>

#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/dds/topics.hpp"

namespace swarm::recorder {

RecorderConfig parse_config(const swarm::ConfigNode& root) {
  // "world" is accepted (the launcher gives every service the run's world) and not needed here.
  swarm::reject_unknown_service_keys(
      root, {"output", "format", "topics", "batch_ms", "clock_hz", "queue_mb"});
  RecorderConfig c;
  c.output = root.string("output", std::string());
  c.format = root.string("format", std::string("sqlite"));
  if (c.format != "sqlite" && c.format != "mcap" && c.format != "both") {
    root.fail("format", "must be sqlite, mcap or both (got " + c.format + ")");
  }
  c.clock_hz = root.number("clock_hz", 1.0, 0.0, 1e6);
  c.queue_mb = static_cast<int>(root.integer("queue_mb", 256, 1, 65536));
  c.batch_ms = static_cast<int>(root.integer("batch_ms", 50, 1, 10000));
  const auto service = swarm::parse_service_keys(root);
  c.domain = service.domain;
  c.run_id = service.run_id;
  if (root.has("topics")) {
    const auto list = root.child("topics");
    if (!list.is_array()) root.fail("topics", "must be an array of topic names");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& v = list.json()[i];
      const std::string field = "topics[" + std::to_string(i) + "]";
      if (!v.is_string()) root.fail(field, "must be a topic name");
      const auto* spec = swarm::dds::find_topic(v.get<std::string>());
      if (!spec) root.fail(field, "unknown topic (see swarm-monitor topics)");
      c.topics.push_back(spec->name);
    }
  }
  return c;
}

void check_format(const std::string& format, const std::string& where) {
  if (format != "sqlite" && format != "mcap" && format != "both") {
    throw_input_error(where, "", "must be sqlite, mcap or both", format);
  }
}

}  // namespace swarm::recorder

#include "swarm/dds/topics.hpp"
#include "swarm/recorder/recorder.hpp"

namespace swarm::recorder {

RecorderConfig parse_config(const swarm::ConfigNode& root) {
  // "world" is accepted (the launcher gives every service the run's world) and not needed here.
  root.reject_unknown_keys({"output", "topics", "batch_ms", "domain", "run_id", "world"});
  RecorderConfig c;
  c.output = root.string("output", std::string());
  c.batch_ms = static_cast<int>(root.integer("batch_ms", 50, 1, 10000));
  c.domain = static_cast<int>(root.integer("domain", 0, 0, 232));
  c.run_id = root.string("run_id", std::string());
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

}  // namespace swarm::recorder

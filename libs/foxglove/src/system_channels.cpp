#include "swarm/dds/idl_schema.hpp"
#include "swarm/dds/topics.hpp"
#include "swarm/foxglove/session.hpp"

namespace swarm::foxglove {

std::vector<Channel> system_channels() {
  std::vector<Channel> channels;
  std::uint32_t id = 1;
  for (const auto& spec : swarm::dds::all_topics()) {
    const auto& schema = swarm::dds::idl_schema(spec);
    // The DDS topic name, as swarm-monitor and the recordings name it, so a Foxglove layout made
    // on a live run opens a recording of it too.
    channels.push_back(Channel{id++, spec.name, "cdr", schema.name, schema.text, "omgidl"});
  }
  return channels;
}

}  // namespace swarm::foxglove

#include "swarm/dds/endpoints.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace swarm::dds {

using eprosima::fastrtps::types::ReturnCode_t;

eprosima::fastdds::dds::DataWriter* create_writer(Participant& participant,
                                                  eprosima::fastdds::dds::Topic* topic,
                                                  const TopicSpec& spec) {
  auto* writer =
      participant.publisher()->create_datawriter_with_profile(topic, writer_profile(spec.qos));
  if (!writer) {
    throw DdsError(std::string("cannot create writer for ") + spec.name + " with profile " +
                   writer_profile(spec.qos));
  }
  return writer;
}

eprosima::fastdds::dds::DataReader* create_reader(Participant& participant,
                                                  eprosima::fastdds::dds::Topic* topic,
                                                  const TopicSpec& spec,
                                                  eprosima::fastdds::dds::DataReaderListener* listener) {
  auto* reader = participant.subscriber()->create_datareader_with_profile(
      topic, reader_profile(spec.qos), listener);
  if (!reader) {
    throw DdsError(std::string("cannot create reader for ") + spec.name + " with profile " +
                   reader_profile(spec.qos));
  }
  return reader;
}

bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace swarm::dds

#include "swarm/dds/endpoints.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "swarm/core/log_throttle.hpp"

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

void delete_writer_delivered(Participant& participant, eprosima::fastdds::dds::DataWriter* writer) {
  // A reader that died without saying so holds this up to the bound, never longer.
  if (writer->get_qos().reliability().kind == eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS) {
    const auto ms = kDeliveryOnDelete.count();
    writer->wait_for_acknowledgments(
        eprosima::fastrtps::Duration_t(0, static_cast<std::uint32_t>(ms * 1000000)));
  }
  participant.publisher()->delete_datawriter(writer);
}

eprosima::fastdds::dds::DataReader* create_reader(
    Participant& participant, eprosima::fastdds::dds::Topic* topic, const TopicSpec& spec,
    eprosima::fastdds::dds::DataReaderListener* listener, bool observer) {
  const char* profile = observer ? observer_reader_profile(spec.qos) : reader_profile(spec.qos);
  auto* reader = participant.subscriber()->create_datareader_with_profile(topic, profile, listener);
  if (!reader) {
    throw DdsError(std::string("cannot create reader for ") + spec.name + " with profile " +
                   profile);
  }
  return reader;
}

void note_write_failure(const TopicSpec& spec, const std::exception& e) {
  static std::atomic<std::uint64_t> failures{0};
  static swarm::LogThrottle throttle;
  const auto n = ++failures;
  if (auto quiet = throttle.admit(spec.name)) {
    spdlog::error("{}: write failed inside Fast DDS ({} so far): {}{}", spec.name, n, e.what(),
                  swarm::LogThrottle::more(*quiet));
  }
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

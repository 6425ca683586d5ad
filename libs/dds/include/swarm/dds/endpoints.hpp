#pragma once
// Typed RAII writers and readers. A Reader calls a callback (on a DDS thread) for every valid
// sample; the callback must not throw (tier three of the error rules: report and degrade), so
// exceptions that escape it are caught, counted and logged here.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <string>
#include <thread>

#include "swarm/dds/participant.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::dds {

/// Maps a generated message class to its generated PubSubType.
template <typename Msg>
struct PubSubTypeOf;
#define SWARM_DDS_PUBSUB(ns, Msg)     \
  template <>                         \
  struct PubSubTypeOf<ns::Msg> {      \
    using type = ns::Msg##PubSubType; \
  };
SWARM_FOR_EACH_TOPIC_TYPE(SWARM_DDS_PUBSUB)
#undef SWARM_DDS_PUBSUB

eprosima::fastdds::dds::DataWriter* create_writer(Participant& participant,
                                                  eprosima::fastdds::dds::Topic* topic,
                                                  const TopicSpec& spec);
/// Deletes a writer once its reliable samples are acknowledged by every matched reader (at most
/// kDeliveryOnDelete): a service's last words (the gateway's halted robots, a final health) reach
/// the recorder before the process ends, with no fixed sleep in whoever stops it.
void delete_writer_delivered(Participant& participant, eprosima::fastdds::dds::DataWriter* writer);
constexpr std::chrono::milliseconds kDeliveryOnDelete{100};

eprosima::fastdds::dds::DataReader* create_reader(
    Participant& participant, eprosima::fastdds::dds::Topic* topic, const TopicSpec& spec,
    eprosima::fastdds::dds::DataReaderListener* listener, bool observer = false);

/// Polls `done` until it returns true or `timeout` passes (discovery has no blocking wait in 2.9
/// that covers every case). Returns done().
bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout);

/// Logs (through a LogThrottle: the first of a topic, then at most one a second) a write that threw
/// inside Fast DDS.
void note_write_failure(const TopicSpec& spec, const std::exception& e);

template <typename Msg>
class Writer {
 public:
  Writer(Participant& participant, const TopicSpec& spec) : participant_(participant), spec_(spec) {
    auto* topic = participant.topic(
        spec, eprosima::fastdds::dds::TypeSupport(new typename PubSubTypeOf<Msg>::type()));
    writer_ = create_writer(participant, topic, spec);
  }
  ~Writer() { delete_writer_delivered(participant_, writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Publishes a sample; false (and nothing thrown) when DDS refuses it. Fast DDS's shared-memory
  /// transport throws boost::interprocess exceptions when a reader process was killed while it
  /// held a lock of its port ("owner died"): that reader is gone, not this service, so the write
  /// is counted as failed and the service goes on (the dead reader is dropped at its lease end).
  bool write(const Msg& msg) {
    try {
      return writer_->write(const_cast<Msg*>(&msg));
    } catch (const std::exception& e) {
      note_write_failure(spec_, e);
      return false;
    }
  }

  /// Number of matched remote readers.
  std::size_t matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }
  bool wait_for_readers(std::size_t count, std::chrono::milliseconds timeout) const {
    return wait_until([&] { return matched() >= count; }, timeout);
  }
  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }
  const TopicSpec& spec() const { return spec_; }

 private:
  Participant& participant_;
  const TopicSpec& spec_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <typename Msg>
class Reader {
 public:
  using Callback = std::function<void(const Msg&, const eprosima::fastdds::dds::SampleInfo&)>;

  Reader(Participant& participant, const TopicSpec& spec, Callback callback)
      : participant_(participant), listener_(std::move(callback), spec.name) {
    auto* topic = participant.topic(
        spec, eprosima::fastdds::dds::TypeSupport(new typename PubSubTypeOf<Msg>::type()));
    reader_ = create_reader(participant, topic, spec, &listener_);
  }
  ~Reader() {
    // Detach the listener first so no callback runs while the reader is being deleted.
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  std::size_t matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }
  bool wait_for_writers(std::size_t count, std::chrono::milliseconds timeout) const {
    return wait_until([&] { return matched() >= count; }, timeout);
  }
  std::uint64_t received() const { return listener_.received.load(); }
  std::uint64_t callback_failures() const { return listener_.failures.load(); }

 private:
  struct Listener : eprosima::fastdds::dds::DataReaderListener {
    Listener(Callback cb, std::string topic)
        : callback(std::move(cb)), topic_name(std::move(topic)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      Msg msg;
      eprosima::fastdds::dds::SampleInfo info;
      while (reader->take_next_sample(&msg, &info) == ReturnCodeOk()) {
        if (!info.valid_data) continue;
        ++received;
        try {
          callback(msg, info);
        } catch (const std::exception& e) {
          ++failures;
          spdlog::error("{}: sample handler failed: {}", topic_name, e.what());
        }
      }
    }
    static eprosima::fastrtps::types::ReturnCode_t ReturnCodeOk() {
      return eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
    }
    Callback callback;
    std::string topic_name;
    std::atomic<std::uint64_t> received{0};
    std::atomic<std::uint64_t> failures{0};
  };

  Participant& participant_;
  Listener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace swarm::dds

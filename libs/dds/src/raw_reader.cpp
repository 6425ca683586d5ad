#include "swarm/dds/raw_reader.hpp"

#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <mutex>
#include <sstream>

#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"

namespace swarm::dds {
namespace {

namespace t = eprosima::fastrtps::types;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

/// The sample type of a raw reader: the payload bytes as they came off the wire.
struct RawBytes {
  std::vector<std::uint8_t> bytes;
};

/// A type support registered under the topic's type name whose samples are RawBytes: deserialize
/// copies the payload. Keyed topics stay keyed (topic kind WITH_KEY, so they match keyed writers);
/// the key of a sample that came without a key hash is computed by the dynamic type support.
class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawPubSubType(const TopicSpec& spec) : type_(dynamic_type_for(spec.type_name)) {
    if (!type_) throw DdsError(std::string("no TypeObject for ") + spec.type_name);
    dynamic_ = std::make_unique<t::DynamicPubSubType>(type_);
    setName(spec.type_name);
    m_typeSize = dynamic_->m_typeSize;
    m_isGetKeyDefined = dynamic_->m_isGetKeyDefined;
    // As in dynamic.cpp: the TypeObject is registered under its IDL name already.
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }

  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawBytes*>(data)->bytes;
    if (bytes.size() > payload->max_size) return false;
    std::copy(bytes.begin(), bytes.end(), payload->data);
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    static_cast<RawBytes*>(data)->bytes.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return
        [data] { return static_cast<std::uint32_t>(static_cast<RawBytes*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawBytes(); }
  void deleteData(void* data) override { delete static_cast<RawBytes*>(data); }

  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override {
    if (!m_isGetKeyDefined) return false;
    auto& bytes = static_cast<RawBytes*>(data)->bytes;
    std::lock_guard<std::mutex> lock(key_mutex_);
    SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
    std::copy(bytes.begin(), bytes.end(), payload.data);
    payload.length = static_cast<std::uint32_t>(bytes.size());
    t::DynamicData_ptr sample(t::DynamicDataFactory::get_instance()->create_data(type_));
    try {
      if (!dynamic_->deserialize(&payload, sample.get())) return false;
    } catch (const std::exception&) {
      return false;  // bytes that do not decode have no key
    }
    return dynamic_->getKey(sample.get(), handle, force_md5);
  }

 private:
  t::DynamicType_ptr type_;
  std::unique_ptr<t::DynamicPubSubType> dynamic_;
  std::mutex key_mutex_;
};

std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::int64_t to_ns(const eprosima::fastrtps::rtps::Time_t& time) {
  return static_cast<std::int64_t>(time.seconds()) * 1000000000LL + time.nanosec();
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

struct RawReader::Impl : eprosima::fastdds::dds::DataReaderListener {
  Participant* participant = nullptr;
  const TopicSpec* spec = nullptr;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  Callback callback;
  std::atomic<std::uint64_t> received{0};

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    RawBytes data;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received;
      RawSample sample;
      sample.topic = spec;
      sample.receive_stamp_ns = now_ns();
      sample.source_stamp_ns = to_ns(info.source_timestamp);
      sample.writer_guid = guid_text(info.sample_identity.writer_guid());
      sample.cdr = std::move(data.bytes);
      data.bytes = {};
      try {
        callback(std::move(sample));
      } catch (const std::exception& e) {
        spdlog::error("{}: sample handler failed: {}", spec->name, e.what());
      }
    }
  }
};

RawReader::RawReader(Participant& participant, const TopicSpec& spec, Callback callback)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->spec = &spec;
  impl_->callback = std::move(callback);
  auto* topic =
      participant.topic(spec, eprosima::fastdds::dds::TypeSupport(new RawPubSubType(spec)));
  // Observers (recorder, monitor) must not lose a sample: keep-all reader QoS.
  impl_->reader = create_reader(participant, topic, spec, impl_.get(), /*observer=*/true);
}

RawReader::~RawReader() {
  impl_->reader->set_listener(nullptr);
  impl_->participant->subscriber()->delete_datareader(impl_->reader);
}

std::uint64_t RawReader::received() const { return impl_->received.load(); }

std::size_t RawReader::matched() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

}  // namespace swarm::dds

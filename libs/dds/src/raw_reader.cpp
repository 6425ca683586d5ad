#include "swarm/dds/raw_reader.hpp"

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

#include "sample_stamps.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

/// The sample type of a raw reader: the payload bytes as they came off the wire.
struct RawBytes {
  std::vector<std::uint8_t> bytes;
};

/// The generated type support of a registered type name (its getKey is the cheap one); nullptr
/// for a type that is not one of idl/.
std::unique_ptr<eprosima::fastdds::dds::TopicDataType> generated_support(const std::string& name) {
  std::vector<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>> all;
#define SWARM_RAW_GENERATED(ns, Msg) all.push_back(std::make_unique<ns::Msg##PubSubType>());
  SWARM_FOR_EACH_TOPIC_TYPE(SWARM_RAW_GENERATED)
#undef SWARM_RAW_GENERATED
  for (auto& support : all) {
    if (name == support->getName()) return std::move(support);
  }
  return nullptr;
}

/// A type support registered under the topic's type name whose samples are RawBytes: deserialize
/// copies the payload. Keyed topics stay keyed (topic kind WITH_KEY, so they match keyed writers).
/// Fast DDS writers send no key hash with ordinary samples, so the reader asks getKey for every
/// sample of a keyed topic: it deserializes into the generated type and asks its getKey (about a
/// microsecond; through DynamicData it was slower than the rest of the listener together).
class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit RawPubSubType(const TopicSpec& spec) : generated_(generated_support(spec.type_name)) {
    if (!generated_) throw DdsError(std::string("no generated type support for ") + spec.type_name);
    setName(spec.type_name);
    m_typeSize = generated_->m_typeSize;
    m_isGetKeyDefined = generated_->m_isGetKeyDefined;
    key_sample_ = generated_->createData();
    // As in dynamic.cpp: the TypeObject is registered under its IDL name already.
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }
  ~RawPubSubType() override { generated_->deleteData(key_sample_); }
  RawPubSubType(const RawPubSubType&) = delete;
  RawPubSubType& operator=(const RawPubSubType&) = delete;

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
    SerializedPayload_t payload;
    payload.data = bytes.data();  // borrowed for the call: no copy
    payload.length = payload.max_size = static_cast<std::uint32_t>(bytes.size());
    bool ok = false;
    try {
      ok = generated_->deserialize(&payload, key_sample_) &&
           generated_->getKey(key_sample_, handle, force_md5);
    } catch (const std::exception&) {
      ok = false;  // bytes that do not decode have no key
    }
    payload.data = nullptr;  // not ours to free
    return ok;
  }

 private:
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> generated_;
  void* key_sample_ = nullptr;  // reused under key_mutex_
  std::mutex key_mutex_;
};

using detail::guid_text;
using detail::now_ns;
using detail::to_ns;

}  // namespace

struct RawReader::Impl : eprosima::fastdds::dds::DataReaderListener {
  Participant* participant = nullptr;
  const TopicSpec* spec = nullptr;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  Callback callback;
  std::atomic<std::uint64_t> received{0};
  eprosima::fastrtps::rtps::GUID_t last_guid;  // listener thread only
  std::string last_guid_text;
  std::int64_t created_ns = now_ns();  // samples written before this are a late joiner's history
  mutable std::mutex drops_mutex;
  DropCounter drops;

  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    std::lock_guard<std::mutex> lock(drops_mutex);
    drops.on_sample_lost_status(static_cast<std::uint64_t>(status.total_count));
  }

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
      // Formatting a GUID costs more than copying the sample; a topic has few writers.
      const auto& guid = info.sample_identity.writer_guid();
      if (guid != last_guid || last_guid_text.empty()) {
        last_guid = guid;
        last_guid_text = guid_text(guid);
      }
      sample.writer_guid = last_guid_text;
      {
        std::lock_guard<std::mutex> lock(drops_mutex);
        drops.on_sample(last_guid_text, info.sample_identity.sequence_number().to64long(),
                        sample.source_stamp_ns < created_ns);
      }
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

DropCounter RawReader::drops() const {
  std::lock_guard<std::mutex> lock(impl_->drops_mutex);
  return impl_->drops;
}

std::size_t RawReader::matched() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

}  // namespace swarm::dds

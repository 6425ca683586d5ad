#include "swarm/dds/dynamic.hpp"

#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <sstream>

#include "sample_stamps.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/msg/types.hpp"

namespace swarm::dds {

namespace t = eprosima::fastrtps::types;
using eprosima::fastrtps::types::ReturnCode_t;

std::string idl_type_name(const std::string& registered_name) {
  const std::string marker = "::dds_::";
  const auto pos = registered_name.rfind(marker);
  if (pos == std::string::npos || registered_name.back() != '_') return registered_name;
  return registered_name.substr(0, pos) + "::" +
         registered_name.substr(pos + marker.size(),
                                registered_name.size() - pos - marker.size() - 1);
}

t::DynamicType_ptr dynamic_type_for(const std::string& registered_name) {
  swarm::msg::register_all_type_objects();
  const std::string name = idl_type_name(registered_name);
  auto* factory = t::TypeObjectFactory::get_instance();
  const t::TypeIdentifier* id = factory->get_type_identifier(name, true);
  const t::TypeObject* object = factory->get_type_object(name, true);
  if (!id || !object) return t::DynamicType_ptr(nullptr);
  return factory->build_dynamic_type(name, id, object);
}

namespace {

t::DynamicType_ptr resolved(t::DynamicType_ptr type) {
  while (type && type->get_kind() == t::TK_ALIAS) type = type->get_descriptor()->get_base_type();
  return type;
}

nlohmann::json member_to_json(t::DynamicData* data, t::MemberId id, t::DynamicType_ptr type) {
  type = resolved(type);
  switch (type->get_kind()) {
    case t::TK_BOOLEAN:
      return data->get_bool_value(id);
    case t::TK_BYTE:
      return data->get_byte_value(id);
    case t::TK_INT16:
      return data->get_int16_value(id);
    case t::TK_UINT16:
      return data->get_uint16_value(id);
    case t::TK_INT32:
      return data->get_int32_value(id);
    case t::TK_UINT32:
      return data->get_uint32_value(id);
    case t::TK_INT64:
      return data->get_int64_value(id);
    case t::TK_UINT64:
      return data->get_uint64_value(id);
    case t::TK_FLOAT32:
      return data->get_float32_value(id);
    case t::TK_FLOAT64:
      return data->get_float64_value(id);
    case t::TK_CHAR8:
      return std::string(1, data->get_char8_value(id));
    case t::TK_STRING8:
      return data->get_string_value(id);
    case t::TK_ENUM: {
      std::string name;
      data->get_enum_value(name, id);
      return name;
    }
    case t::TK_STRUCTURE: {
      t::DynamicData* inner = data->loan_value(id);
      if (!inner) return nullptr;
      nlohmann::json j = to_json(inner, type);
      data->return_loaned_value(inner);
      return j;
    }
    case t::TK_SEQUENCE:
    case t::TK_ARRAY: {
      t::DynamicData* seq = data->loan_value(id);
      if (!seq) return nullptr;
      nlohmann::json arr = nlohmann::json::array();
      const auto element = type->get_descriptor()->get_element_type();
      const uint32_t n = seq->get_item_count();
      // Elements of a collection are addressed by their index.
      for (uint32_t i = 0; i < n; ++i) arr.push_back(member_to_json(seq, i, element));
      data->return_loaned_value(seq);
      return arr;
    }
    default:
      return "<unsupported kind " + std::to_string(type->get_kind()) + ">";
  }
}

using detail::guid_text;
using detail::now_ns;
using detail::to_ns;

eprosima::fastdds::dds::TypeSupport make_support(const TopicSpec& spec, t::DynamicType_ptr& type) {
  type = dynamic_type_for(spec.type_name);
  if (!type) throw DdsError(std::string("no TypeObject for ") + spec.type_name);
  auto* pst = new t::DynamicPubSubType(type);
  pst->setName(spec.type_name);
  // The TypeObject is already registered under its IDL name; without these, Fast DDS tries to
  // register it again under the ROS 2 name and logs an error on every dynamic endpoint.
  pst->auto_fill_type_object(false);
  pst->auto_fill_type_information(false);
  return eprosima::fastdds::dds::TypeSupport(pst);
}

}  // namespace

nlohmann::json to_json(t::DynamicData* data, const t::DynamicType_ptr& type) {
  nlohmann::json j = nlohmann::json::object();
  std::map<t::MemberId, t::DynamicTypeMember*> members;
  resolved(type)->get_all_members(members);
  for (const auto& [id, member] : members) {
    j[member->get_name()] = member_to_json(data, id, member->get_descriptor()->get_type());
  }
  return j;
}

struct DynamicReader::Impl : eprosima::fastdds::dds::DataReaderListener {
  Participant* participant = nullptr;
  std::string topic_name;
  t::DynamicType_ptr type;
  eprosima::fastdds::dds::TypeSupport support;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  Callback callback;
  std::atomic<std::uint64_t> received{0};

  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (true) {
      // A fresh DynamicData per sample: Fast DDS 2.9 keeps a sequence's stale elements beyond the
      // new length in a reused one (test DynamicJson.FastDdsKeepsStaleSequenceElements...).
      t::DynamicData_ptr data(t::DynamicDataFactory::get_instance()->create_data(type));
      if (r->take_next_sample(data.get(), &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      ++received;
      DynamicSample sample;
      sample.topic = &topic_name;
      sample.receive_stamp_ns = now_ns();
      sample.source_stamp_ns = to_ns(info.source_timestamp);
      sample.writer_guid = guid_text(info.sample_identity.writer_guid());
      try {
        sample.json = to_json(data.get(), type);
        eprosima::fastrtps::rtps::SerializedPayload_t payload(
            support->getSerializedSizeProvider(data.get())());
        if (support->serialize(data.get(), &payload)) {
          sample.cdr.assign(payload.data, payload.data + payload.length);
        }
        callback(sample);
      } catch (const std::exception& e) {
        spdlog::error("{}: sample handler failed: {}", topic_name, e.what());
      }
    }
  }
};

DynamicReader::DynamicReader(Participant& participant, const TopicSpec& spec, Callback callback)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->topic_name = spec.name;
  impl_->callback = std::move(callback);
  impl_->support = make_support(spec, impl_->type);
  auto* topic = participant.topic(spec, impl_->support);
  // Dynamic readers serve the recorder and the monitor: observers that must not lose a sample.
  impl_->reader = create_reader(participant, topic, spec, impl_.get(), /*observer=*/true);
}

DynamicReader::~DynamicReader() {
  impl_->reader->set_listener(nullptr);
  impl_->participant->subscriber()->delete_datareader(impl_->reader);
}

std::uint64_t DynamicReader::received() const { return impl_->received.load(); }

std::size_t DynamicReader::matched() const {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  impl_->reader->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

struct DynamicWriter::Impl {
  Participant* participant = nullptr;
  const TopicSpec* spec = nullptr;
  t::DynamicType_ptr type;
  eprosima::fastdds::dds::TypeSupport support;
  eprosima::fastdds::dds::DataWriter* writer = nullptr;
};

DynamicWriter::DynamicWriter(Participant& participant, const TopicSpec& spec)
    : impl_(std::make_unique<Impl>()) {
  impl_->participant = &participant;
  impl_->spec = &spec;
  impl_->support = make_support(spec, impl_->type);
  auto* topic = participant.topic(spec, impl_->support);
  impl_->writer = create_writer(participant, topic, spec);
}

DynamicWriter::~DynamicWriter() {
  impl_->participant->publisher()->delete_datawriter(impl_->writer);
}

bool DynamicWriter::write_cdr(const std::vector<std::uint8_t>& cdr) {
  if (cdr.empty() || cdr.size() > 16u * 1024u * 1024u) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<uint32_t>(cdr.size());
  t::DynamicData_ptr data(t::DynamicDataFactory::get_instance()->create_data(impl_->type));
  try {
    if (!impl_->support->deserialize(&payload, data.get())) return false;
  } catch (const std::exception&) {
    return false;  // truncated or foreign bytes: fastcdr throws NotEnoughMemoryException
  }
  try {
    return impl_->writer->write(data.get());
  } catch (const std::exception& e) {  // see Writer::write: a killed reader's shared-memory lock
    note_write_failure(*impl_->spec, e);
    return false;
  }
}

std::size_t DynamicWriter::matched() const {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  impl_->writer->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

}  // namespace swarm::dds

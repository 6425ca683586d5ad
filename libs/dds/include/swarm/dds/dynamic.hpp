#pragma once
// Generic access to every topic type through the TypeObjects that fastddsgen -typeobject generates:
// the monitor and the recorder read and write any topic of idl/ without a line of per-type code.
//
// Found while checking -typeros2 with -typeobject on Fast DDS 2.9: the TypeObjects are registered
// under the IDL names ("swarm::msg::RobotPose") while the topics carry the ROS 2 style names
// ("swarm::msg::dds_::RobotPose_"). idl_type_name() maps one to the other, and the dynamic type
// support is registered under the ROS 2 name so it matches the generated writers and readers.
#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>

#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarm/dds/participant.hpp"

namespace swarm::dds {

/// "swarm::msg::dds_::RobotPose_" -> "swarm::msg::RobotPose"; other names are returned unchanged.
std::string idl_type_name(const std::string& registered_name);

/// The DynamicType of a registered topic type name, built from its TypeObject; nullptr if the type
/// is not one of idl/.
eprosima::fastrtps::types::DynamicType_ptr dynamic_type_for(const std::string& registered_name);

/// A whole sample as JSON: struct members by name, enums by their IDL name, sequences as arrays.
nlohmann::json to_json(eprosima::fastrtps::types::DynamicData* data,
                       const eprosima::fastrtps::types::DynamicType_ptr& type);

/// One received sample of a dynamically typed topic.
struct DynamicSample {
  const std::string* topic = nullptr;
  nlohmann::json json;                ///< the sample as JSON
  std::vector<std::uint8_t> cdr;      ///< the serialized payload (CDR with encapsulation)
  std::int64_t source_stamp_ns = 0;   ///< the writer's source timestamp
  std::int64_t receive_stamp_ns = 0;  ///< when this process took it
  std::string writer_guid;
};

/// Reads any topic of idl/ by name and hands out each sample as JSON and CDR.
class DynamicReader {
 public:
  using Callback = std::function<void(const DynamicSample&)>;
  DynamicReader(Participant& participant, const TopicSpec& spec, Callback callback);
  ~DynamicReader();
  DynamicReader(const DynamicReader&) = delete;
  DynamicReader& operator=(const DynamicReader&) = delete;
  std::uint64_t received() const;
  std::size_t matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes serialized samples (as recorded) back onto a topic of idl/.
class DynamicWriter {
 public:
  DynamicWriter(Participant& participant, const TopicSpec& spec);
  ~DynamicWriter();
  DynamicWriter(const DynamicWriter&) = delete;
  DynamicWriter& operator=(const DynamicWriter&) = delete;
  /// false when the bytes do not deserialize into the topic's type or DDS refuses the sample.
  bool write_cdr(const std::vector<std::uint8_t>& cdr);
  std::size_t matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dds

#pragma once
// RAII over a Fast DDS DomainParticipant: QoS from the XML profiles in deploy/dds, topics created
// once and shared, discovery of remote endpoints kept in a table. Destruction deletes every
// contained entity, then the participant. Creation failures throw naming the entity.
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "swarm/dds/topics.hpp"

namespace swarm::dds {

/// Thrown when a DDS entity cannot be created (a run-time failure, not bad input).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
  int domain_id = 0;
  std::string name = "swarm";                 ///< participant name, shown in discovery
  std::string profile = "swarm_participant";  ///< participant profile in the XML file
  /// XML profiles file; empty: $FASTRTPS_DEFAULT_PROFILES_FILE, else deploy/dds/loopback.xml.
  std::filesystem::path profiles_file;
};

/// A writer or reader seen through discovery.
struct DiscoveredEndpoint {
  std::string topic;
  std::string type_name;
  bool is_writer = false;
  bool alive = true;
  std::string guid;
};

/// The XML profiles file that will be used for `requested` (see ParticipantOptions::profiles_file).
std::filesystem::path resolve_profiles_file(const std::filesystem::path& requested);

/// Loads an XML profiles file into the participant factory (once per file per process); a missing
/// or malformed file is an InputError naming it.
void load_profiles(const std::filesystem::path& file);

/// Domain id from $SWARM_DOMAIN when set (tests give each run its own), else `fallback`.
int domain_from_env(int fallback);

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  int domain_id() const { return domain_id_; }

  /// The topic for `spec`, created on first use with the given type support (registered under
  /// spec.type_name). Later calls return the same topic.
  eprosima::fastdds::dds::Topic* topic(const TopicSpec& spec,
                                       eprosima::fastdds::dds::TypeSupport type);

  /// Remote writers and readers discovered so far (alive and gone).
  std::vector<DiscoveredEndpoint> discovered() const;
  /// Called (from a DDS thread) for each discovery event after it is set.
  void on_discovery(std::function<void(const DiscoveredEndpoint&)> callback);

 private:
  class Listener;
  void record(DiscoveredEndpoint endpoint);

  int domain_id_;
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  mutable std::mutex discovery_mutex_;
  std::map<std::string, DiscoveredEndpoint> discovered_;  // by guid
  std::function<void(const DiscoveredEndpoint&)> discovery_callback_;
};

}  // namespace swarm::dds

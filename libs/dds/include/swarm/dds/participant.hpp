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
  /// The participant must come up secured (see secure_participant_required): set by the launcher
  /// for its own participant; services learn it from $SWARM_SECURE or from their profile.
  bool require_security = false;
  /// false: no discovery at all (the participant announces itself to nobody and finds nobody):
  /// for checking that a profile makes a participant without joining the run on its domain.
  bool discovery = true;
};

/// $SWARM_DDS_PEERS: comma-separated IPv4 addresses that a participant announces itself to by
/// unicast instead of by multicast (its initial peers; it still hears multicast announcements).
/// swarm-launch sets it for a secured run over a manifest (lab_run.hpp says why).
inline constexpr const char* kPeersEnv = "SWARM_DDS_PEERS";

/// The DDS Security plugins a secured participant must come up with, by property name.
inline constexpr const char* kSecurityPluginProperties[] = {
    "dds.sec.auth.plugin", "dds.sec.access.plugin", "dds.sec.crypto.plugin"};

/// Whether a participant made with `options` from `profiles_file` must be secured: asked for in
/// the options, by $SWARM_SECURE=1 (the launcher's secured runs set it for every program they
/// start), or by the profile itself naming a DDS Security plugin. Such a participant fails closed:
/// any error in its XML profiles, or a participant without all three plugins, is an InputError
/// naming the profile file, never an unsecured participant.
bool secure_participant_required(const ParticipantOptions& options,
                                 const std::filesystem::path& profiles_file);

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
/// or malformed file is an InputError naming it. `strict` (a secured participant): so is any error
/// Fast DDS logs while loading it or the default profiles file (a transport or profile that could
/// not be added because another file took its name), with the first such error in the message.
void load_profiles(const std::filesystem::path& file, bool strict = false);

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
  /// A secured participant has all three security plugins in its properties; else it is deleted
  /// and an InputError names the profile.
  void check_secured(const std::filesystem::path& profiles_file, const std::string& profile);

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

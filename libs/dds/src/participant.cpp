#include "swarm/dds/participant.hpp"

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <set>
#include <sstream>
#include <typeinfo>

#include "swarm/core/error.hpp"
#include "swarm/msg/types.hpp"

#ifndef SWARM_DEFAULT_PROFILES_FILE
#define SWARM_DEFAULT_PROFILES_FILE "deploy/dds/loopback.xml"
#endif

namespace swarm::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {
std::string guid_text(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}
}  // namespace

class Participant::Listener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit Listener(Participant& owner) : owner_(owner) {}

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    DiscoveredEndpoint e;
    e.topic = info.info.topicName().to_string();
    e.type_name = info.info.typeName().to_string();
    e.is_writer = true;
    e.alive = info.status == S::DISCOVERED_WRITER || info.status == S::CHANGED_QOS_WRITER;
    e.guid = guid_text(info.info.guid());
    owner_.record(std::move(e));
  }

  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    DiscoveredEndpoint e;
    e.topic = info.info.topicName().to_string();
    e.type_name = info.info.typeName().to_string();
    e.is_writer = false;
    e.alive = info.status == S::DISCOVERED_READER || info.status == S::CHANGED_QOS_READER;
    e.guid = guid_text(info.info.guid());
    owner_.record(std::move(e));
  }

 private:
  Participant& owner_;
};

std::filesystem::path resolve_profiles_file(const std::filesystem::path& requested) {
  if (!requested.empty()) return requested;
  if (const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE"); env && *env) return env;
  return SWARM_DEFAULT_PROFILES_FILE;
}

void load_profiles(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string key = std::filesystem::absolute(file).lexically_normal().string();
  if (loaded.count(key)) return;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw_input_error(file.string(), "", "DDS profiles file does not exist");
  }
  // Load the factory's own profiles first (lazy in 2.9), then ours on top, so the XML really
  // applies.
  DomainParticipantFactory::get_instance()->load_profiles();
  if (DomainParticipantFactory::get_instance()->load_XML_profiles_file(file.string()) !=
      ReturnCode_t::RETCODE_OK) {
    throw_input_error(file.string(), "", "not a valid Fast DDS XML profiles file");
  }
  loaded.insert(key);
}

int domain_from_env(int fallback) {
  const char* env = std::getenv("SWARM_DOMAIN");
  if (!env || !*env) return fallback;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 232) {
    throw_input_error("$SWARM_DOMAIN", "", "must be a DDS domain id in [0, 232]", env);
  }
  return static_cast<int>(v);
}

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id), listener_(std::make_unique<Listener>(*this)) {
  if (options.domain_id < 0 || options.domain_id > 232) {
    throw_input_error("domain", "", "must be a DDS domain id in [0, 232]",
                      std::to_string(options.domain_id));
  }
  // TypeObjects before any type is registered: discovery announces them (generated constructors
  // no longer register them; see idl/strip_constructor_registration.cmake).
  swarm::msg::register_all_type_objects();
  load_profiles(resolve_profiles_file(options.profiles_file));
  auto* factory = DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw_input_error(resolve_profiles_file(options.profiles_file).string(), options.profile,
                      "no such participant profile");
  }
  qos.name(options.name);
  eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::none();
  participant_ = factory->create_participant(options.domain_id, qos, listener_.get(), mask);
  if (!participant_) {
    throw DdsError("cannot create DDS participant '" + options.name + "' on domain " +
                   std::to_string(options.domain_id));
  }
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create DDS publisher/subscriber for '" + options.name + "'");
  }
}

Participant::~Participant() {
  {
    std::lock_guard<std::mutex> lock(discovery_mutex_);
    discovery_callback_ = nullptr;
  }
  if (participant_) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

eprosima::fastdds::dds::Topic* Participant::topic(const TopicSpec& spec,
                                                  eprosima::fastdds::dds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  if (auto it = topics_.find(spec.name); it != topics_.end()) {
    // One topic, one type support per participant: a typed writer on a topic this participant
    // reads dynamically would hand a generated struct to the dynamic serializer.
    auto registered = participant_->find_type(spec.type_name);
    if (registered.get() && type.get() && typeid(*registered.get()) != typeid(*type.get())) {
      throw DdsError(std::string("topic ") + spec.name +
                     " is already used with another type support in this participant");
    }
    return it->second;
  }
  // Register under the system-wide type name, whatever name the type support carries.
  if (type.register_type(participant_, spec.type_name) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(std::string("cannot register type ") + spec.type_name);
  }
  auto* topic = participant_->create_topic(spec.name, spec.type_name,
                                           eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError(std::string("cannot create topic ") + spec.name);
  topics_[spec.name] = topic;
  return topic;
}

void Participant::record(DiscoveredEndpoint endpoint) {
  std::function<void(const DiscoveredEndpoint&)> callback;
  {
    std::lock_guard<std::mutex> lock(discovery_mutex_);
    discovered_[endpoint.guid] = endpoint;
    callback = discovery_callback_;
  }
  if (callback) callback(endpoint);
}

std::vector<DiscoveredEndpoint> Participant::discovered() const {
  std::lock_guard<std::mutex> lock(discovery_mutex_);
  std::vector<DiscoveredEndpoint> out;
  for (const auto& [guid, e] : discovered_) out.push_back(e);
  return out;
}

void Participant::on_discovery(std::function<void(const DiscoveredEndpoint&)> callback) {
  std::lock_guard<std::mutex> lock(discovery_mutex_);
  discovery_callback_ = std::move(callback);
}

}  // namespace swarm::dds

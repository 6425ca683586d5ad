#include "swarm/dds/participant.hpp"

#include <fastrtps/config.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fstream>
#include <set>
#include <sstream>
#include <typeinfo>

#include "sample_stamps.hpp"
#include "swarm/core/error.hpp"
#include "swarm/core/service_keys.hpp"
#include "swarm/dds/fastdds_errors.hpp"
#include "swarm/msg/types.hpp"

#ifndef SWARM_DEFAULT_PROFILES_FILE
#define SWARM_DEFAULT_PROFILES_FILE "deploy/dds/loopback.xml"
#endif

namespace swarm::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

const std::string kDomainRange =
    "must be a DDS domain id in [0, " + std::to_string(swarm::kMaxDomainId) + "]";

/// "; Fast DDS: <first error>" for the errors logged since `mark`, or "".
std::string fastdds_said(std::size_t mark) {
  const auto errors = fastdds_errors_since(mark);
  if (errors.empty()) return "";
  std::string text = "; Fast DDS: " + errors.front();
  if (errors.size() > 1) text += " (and " + std::to_string(errors.size() - 1) + " more)";
  return text;
}

/// A hint when the environment names a default profiles file: Fast DDS loads it before ours, and
/// a secure profile made over the same base profile then clashes with it.
std::string default_file_hint(const std::filesystem::path& file) {
  const char* env = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (!env || !*env || std::filesystem::path(env) == file) return "";
  return std::string(" ($FASTRTPS_DEFAULT_PROFILES_FILE=") + env +
         " is loaded first; a secured participant takes its transport from its own profile, so "
         "unset it)";
}

/// The initial peers of $SWARM_DDS_PEERS (empty when unset); a bad address is an InputError.
eprosima::fastrtps::rtps::LocatorList_t peers_from_env() {
  using eprosima::fastrtps::rtps::IPLocator;
  eprosima::fastrtps::rtps::LocatorList_t peers;
  const char* env = std::getenv(kPeersEnv);
  if (!env || !*env) return peers;
  std::stringstream list(env);
  for (std::string address; std::getline(list, address, ',');) {
    eprosima::fastrtps::rtps::Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    peer.port = 0;  // 0: the well-known metatraffic ports of every participant id (as in XML)
    if (!IPLocator::isIPv4(address) || !IPLocator::setIPv4(peer, address)) {
      throw_input_error(std::string("$") + kPeersEnv, "",
                        "must be IPv4 addresses separated by commas", env);
    }
    peers.push_back(peer);
  }
  return peers;
}

bool names_a_security_plugin(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  for (const char* property : kSecurityPluginProperties) {
    if (text.str().find(std::string("<name>") + property + "</name>") != std::string::npos)
      return true;
  }
  return false;
}
}  // namespace

bool secure_participant_required(const ParticipantOptions& options,
                                 const std::filesystem::path& profiles_file) {
  if (options.require_security) return true;
  if (const char* env = std::getenv("SWARM_SECURE"); env && std::string(env) == "1") return true;
  return names_a_security_plugin(profiles_file);
}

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
    e.guid = detail::guid_text(info.info.guid());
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
    e.guid = detail::guid_text(info.info.guid());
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

void load_profiles(const std::filesystem::path& file, bool strict) {
  using eprosima::fastrtps::xmlparser::XMLP_ret;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string key = std::filesystem::absolute(file).lexically_normal().string();
  if (loaded.count(key)) return;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw_input_error(file.string(), "", "DDS profiles file does not exist");
  }
  capture_fastdds_errors();
  const auto mark = fastdds_error_mark();
  // Load the factory's own profiles first (lazy in 2.9), then ours on top, so the XML really
  // applies.
  auto* factory = DomainParticipantFactory::get_instance();
  factory->load_profiles();
  // The profile manager's own answer: the factory's load_XML_profiles_file takes "some profiles
  // could not be added" (XML_NOK) for success, and the participant would then be made from
  // whatever profile of that name was there before.
  const XMLP_ret parsed = XMLProfileManager::loadXMLFile(file.string());
  if (parsed == XMLP_ret::XML_ERROR) {
    throw_input_error(file.string(), "",
                      "not a valid Fast DDS XML profiles file" + fastdds_said(mark));
  }
  if (strict && (parsed != XMLP_ret::XML_OK || fastdds_error_mark() != mark)) {
    throw_input_error(file.string(), "",
                      "secured participant refused: Fast DDS could not load these profiles "
                      "cleanly" +
                          fastdds_said(mark) + default_file_hint(file));
  }
  // Already parsed: this only makes the factory take its default participant profile.
  if (parsed == XMLP_ret::XML_OK) factory->load_XML_profiles_file(file.string());
  loaded.insert(key);
}

int domain_from_env(int fallback) {
  const char* env = std::getenv("SWARM_DOMAIN");
  if (!env || !*env) return fallback;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > swarm::kMaxDomainId) {
    throw_input_error("$SWARM_DOMAIN", "", kDomainRange, env);
  }
  return static_cast<int>(v);
}

Participant::Participant(const ParticipantOptions& options)
    : domain_id_(options.domain_id), listener_(std::make_unique<Listener>(*this)) {
  if (options.domain_id < 0 || options.domain_id > swarm::kMaxDomainId) {
    throw_input_error("domain", "", kDomainRange, std::to_string(options.domain_id));
  }
  // TypeObjects before any type is registered: discovery announces them (generated constructors
  // no longer register them; see idl/strip_constructor_registration.cmake).
  swarm::msg::register_all_type_objects();
  const auto profiles_file = resolve_profiles_file(options.profiles_file);
  const bool secure = secure_participant_required(options, profiles_file);
  load_profiles(profiles_file, secure);
  auto* factory = DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw_input_error(profiles_file.string(), options.profile, "no such participant profile");
  }
  qos.name(options.name);
  if (const auto peers = peers_from_env(); !peers.empty()) {
    qos.wire_protocol().builtin.initialPeersList = peers;
  }
  if (!options.discovery) {
    qos.wire_protocol().builtin.discovery_config.discoveryProtocol =
        eprosima::fastrtps::rtps::DiscoveryProtocol_t::NONE;
  }
  eprosima::fastdds::dds::StatusMask mask = eprosima::fastdds::dds::StatusMask::none();
  const auto mark = fastdds_error_mark();
  participant_ = factory->create_participant(options.domain_id, qos, listener_.get(), mask);
  if (!participant_ && secure) {
    // Fast DDS refuses to create a participant whose security plugins fail to start (a
    // certificate, key, governance or permissions document it does not accept).
    throw_input_error(
        profiles_file.string(), options.profile,
        "secured participant refused: Fast DDS could not start its security" + fastdds_said(mark));
  }
  if (!participant_) {
    throw DdsError("cannot create DDS participant '" + options.name + "' on domain " +
                   std::to_string(options.domain_id));
  }
  if (secure) check_secured(profiles_file, options.profile);
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("cannot create DDS publisher/subscriber for '" + options.name + "'");
  }
}

// Checked on the participant as created, not on what was meant to be passed to it.
void Participant::check_secured(const std::filesystem::path& profiles_file,
                                const std::string& profile) {
  std::string missing;
#if !HAVE_SECURITY
  missing = "DDS Security (this Fast DDS was built without it)";
#endif
  const auto& properties = participant_->get_qos().properties().properties();
  for (const char* wanted : kSecurityPluginProperties) {
    const auto it = std::find_if(
        properties.begin(), properties.end(),
        [&](const eprosima::fastrtps::rtps::Property& p) { return p.name() == wanted; });
    if (it == properties.end() || it->value().empty())
      missing += (missing.empty() ? "" : ", ") + std::string(wanted);
  }
  if (missing.empty()) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
  // Fast DDS prints its log on a thread of its own: drain it now, so the refusal is the last
  // line a person (or a launcher reading the child's last line) sees.
  eprosima::fastdds::dds::Log::Flush();
  throw_input_error(profiles_file.string(), profile,
                    "secured participant refused: it came up without " + missing +
                        default_file_hint(profiles_file));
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

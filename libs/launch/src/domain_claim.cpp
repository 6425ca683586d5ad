#include "swarm/launch/domain_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <thread>

#include "comma_list.hpp"
#include "swarm/core/error.hpp"
#include "swarm/dds/participant.hpp"

namespace swarm::launch {
namespace {

constexpr int kFirstAuto = 100;
constexpr int kAutoCount = 100;

std::filesystem::path lock_folder(const DomainRequest& request) {
  if (!request.lock_dir.empty()) return request.lock_dir;
  if (const char* env = std::getenv("SWARM_LOCK_DIR"); env && *env) return env;
  return "/tmp/swarm-domains";
}

// The lock file's fd when this process now holds the domain's lock, else -1 (another launcher on
// this host holds it).
int lock_domain(const std::filesystem::path& folder, int domain) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  // Every user's launchers share the folder: let them all create lock files in it.
  ::chmod(folder.c_str(), 01777);
  const auto file = folder / ("domain-" + std::to_string(domain) + ".lock");
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw swarm::dds::DdsError("cannot open the domain lock " + file.string());
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::write(fd, pid.data(), pid.size());
  return fd;
}

// Counts the run participants that discovery reports alive on the probe's domain.
class ProbeListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      eprosima::fastdds::dds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::string name = info.info.m_participantName.to_string();
    if (!is_run_participant(name)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == S::DISCOVERED_PARTICIPANT || info.status == S::CHANGED_QOS_PARTICIPANT) {
      alive_[info.info.m_guid] = name;
    } else {
      alive_.erase(info.info.m_guid);
    }
  }
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> out;
    for (const auto& [guid, name] : alive_) out.push_back(name);
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::string> alive_;
};

// Names of the run participants discovery finds on the domain within the probe time. A bare
// participant with the run's profile: it announces itself, hears the others, and is gone again.
std::vector<std::string> run_participants_on(int domain, const DomainRequest& request) {
  using eprosima::fastdds::dds::DomainParticipantFactory;
  const auto profiles = swarm::dds::resolve_profiles_file(request.profiles);
  swarm::dds::load_profiles(profiles);
  auto* factory = DomainParticipantFactory::get_instance();
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("swarm_participant", qos) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    swarm::throw_input_error(profiles.string(), "swarm_participant", "no such participant profile");
  }
  qos.name("swarm-launch-probe");
  ProbeListener listener;
  auto* probe = factory->create_participant(domain, qos, &listener,
                                            eprosima::fastdds::dds::StatusMask::none());
  if (!probe) throw swarm::dds::DdsError("cannot probe DDS domain " + std::to_string(domain));
  const auto end = std::chrono::steady_clock::now() + request.probe_time;
  std::vector<std::string> found;
  while (found.empty() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    found = listener.names();
  }
  probe->set_listener(nullptr);
  factory->delete_participant(probe);
  return found;
}

}  // namespace

bool is_run_participant(const std::string& name) {
  for (const char* run :
       {"swarm-launch", "swarm-gateway", "swarm-localization", "swarm-optimizer", "swarm-planner",
        "swarm-rssi", "swarm-recorder", "swarm-recorder-replay"}) {
    if (name == run) return true;
  }
  return false;
}

DomainClaim DomainClaim::claim(const DomainRequest& request) {
  const auto folder = lock_folder(request);
  if (request.requested) {
    const int domain = *request.requested;
    const int fd = lock_domain(folder, domain);
    if (fd < 0) {
      swarm::throw_input_error("--domain", "", "is in use by another swarm-launch on this host",
                               std::to_string(domain));
    }
    DomainClaim claim(domain, fd);
    if (request.probe) {
      const auto others = run_participants_on(domain, request);
      if (!others.empty()) {
        swarm::throw_input_error(
            "--domain", "",
            "already carries another run's participants (" + detail::comma_list(others) + ")",
            std::to_string(domain));
      }
    }
    return claim;
  }
  const int start = ((request.first_candidate - kFirstAuto) % kAutoCount + kAutoCount) % kAutoCount;
  for (int i = 0; i < kAutoCount; ++i) {
    const int domain = kFirstAuto + (start + i) % kAutoCount;
    const int fd = lock_domain(folder, domain);
    if (fd < 0) continue;
    DomainClaim claim(domain, fd);
    if (!request.probe || run_participants_on(domain, request).empty()) return claim;
  }
  throw swarm::dds::DdsError(
      "no free DDS domain in [100, 199]: every one is locked by a launcher "
      "on this host or carries another run");
}

DomainClaim::DomainClaim(DomainClaim&& other) noexcept
    : domain_(other.domain_), lock_fd_(other.lock_fd_) {
  other.lock_fd_ = -1;
}

DomainClaim& DomainClaim::operator=(DomainClaim&& other) noexcept {
  if (this != &other) {
    if (lock_fd_ >= 0) ::close(lock_fd_);
    domain_ = other.domain_;
    lock_fd_ = other.lock_fd_;
    other.lock_fd_ = -1;
  }
  return *this;
}

DomainClaim::~DomainClaim() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing the last fd releases the flock
}

}  // namespace swarm::launch

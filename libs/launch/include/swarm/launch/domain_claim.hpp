#pragma once
// A DDS domain of the run's own. Two searches on one bus would mix their topics (every service
// filters by run id, but QoS history, instance limits and the recorder are per domain), so the
// launcher claims its domain before it starts anything:
//  - on this host, with an exclusive lock file per domain (held for the whole run, released by the
//    kernel however the launcher ends), so launchers started in the same instant never pick the
//    same one;
//  - on the bus, with a short discovery probe: a domain on which another run's participants are
//    already present (another launcher, a service, a replay) is refused.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace swarm::launch {

struct DomainRequest {
  std::optional<int> requested;    ///< --domain or $SWARM_DOMAIN: this one or none
  int first_candidate = 100;       ///< else the search starts here (wrapping within [100, 199])
  std::filesystem::path profiles;  ///< the launcher's DDS profiles for the probe ("" = default)
  bool probe = true;               ///< false for a lab host's part: the other hosts are expected
  std::chrono::milliseconds probe_time{250};
  std::filesystem::path lock_dir;  ///< "" = $SWARM_LOCK_DIR, else /tmp/swarm-domains
};

/// Participant names that belong to a run (the launcher and the services it starts); observers
/// such as swarm-monitor or swarm-dashboard may share a run's domain.
bool is_run_participant(const std::string& name);

class DomainClaim {
 public:
  /// Claims a domain as the request says. Throws InputError naming --domain and the value when the
  /// requested domain is taken, and DdsError when every candidate is.
  static DomainClaim claim(const DomainRequest& request);
  DomainClaim(DomainClaim&& other) noexcept;
  DomainClaim& operator=(DomainClaim&& other) noexcept;
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;
  ~DomainClaim();

  int domain() const { return domain_; }

 private:
  DomainClaim(int domain, int lock_fd) : domain_(domain), lock_fd_(lock_fd) {}
  int domain_ = -1;
  int lock_fd_ = -1;
};

}  // namespace swarm::launch

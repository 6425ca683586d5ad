#pragma once
// A lab run's launchers watch each other over DDS. On one host no service outlives its launcher
// (the kernel's parent-death signal, supervisor.cpp), but a lab's hosts each run their own
// swarm-launch, and when one of them dies (SIGKILL, a crash, a host that loses power) the others
// would drive on: the gateway's host would keep its robots going until timeout_s. So every
// launcher of a manifest renews a lease on the bus (a ServiceHealth "launch@<host>" every
// kLeaseRenewal, from a thread of its own, whatever the launcher's main thread is doing), and a
// launcher that has seen another's lease and then hears nothing of it for kLeaseDuration stops its
// own services as on Ctrl-C (the gateway halts every robot) and exits 1. A launcher that ends in
// order says so (HEALTH_STOPPING) before it stops its services: its silence after that is no loss.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "swarm/dds/endpoints.hpp"

namespace swarm::launch {

/// How long another launcher may stay silent before it counts as gone (the receiving side's
/// clock: hosts' clocks need not agree). Ten renewals: a lossy link or a busy host does not end
/// a run, and a killed launcher's hosts still stop their robots within about 1.5 s.
inline constexpr std::chrono::milliseconds kLeaseDuration{1000};
inline constexpr std::chrono::milliseconds kLeaseRenewal{100};

/// The service name of a launcher's lease on the health topic.
std::string lease_name(const std::string& host);

class LauncherLease {
 public:
  /// Starts renewing this host's lease for `run_id` and watching the other launchers' leases.
  LauncherLease(swarm::dds::Participant& participant, std::string run_id, std::string host);
  /// Says "stopping" (if not said yet) and stops renewing.
  ~LauncherLease();
  LauncherLease(const LauncherLease&) = delete;
  LauncherLease& operator=(const LauncherLease&) = delete;

  /// From now on this launcher ends in order: its silence is no loss to the others.
  void stopping();
  /// A launcher of this run that was seen renewing and then went silent for kLeaseDuration
  /// without saying it stops: its host's name. Nothing while every launcher seen is there.
  std::optional<std::string> lost() const;

 private:
  struct Seen {
    std::chrono::steady_clock::time_point last;
    bool stopping = false;
  };
  void on_lease(const swarm::msg::ServiceHealth& h);
  void renew(swarm::msg::HealthLevel level);
  void renew_until_stopped();

  const std::string run_id_;
  const std::string host_;
  swarm::dds::Writer<swarm::msg::ServiceHealth> writer_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::map<std::string, Seen> seen_;  // by host; guarded by mutex_
  swarm::dds::Reader<swarm::msg::ServiceHealth> reader_;
  std::thread renewer_;
};

}  // namespace swarm::launch

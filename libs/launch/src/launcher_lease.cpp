#include "swarm/launch/launcher_lease.hpp"

#include <unistd.h>

#include "swarm/service/health.hpp"

namespace swarm::launch {
namespace {

constexpr const char* kLeasePrefix = "launch@";

}  // namespace

std::string lease_name(const std::string& host) { return kLeasePrefix + host; }

LauncherLease::LauncherLease(swarm::dds::Participant& participant, std::string run_id,
                             std::string host)
    : run_id_(std::move(run_id)),
      host_(std::move(host)),
      writer_(participant, swarm::dds::topics::kHealth),
      reader_(participant, swarm::dds::topics::kHealth,
              [this](const swarm::msg::ServiceHealth& h,
                     const eprosima::fastdds::dds::SampleInfo&) { on_lease(h); }),
      renewer_([this] { renew_until_stopped(); }) {}

LauncherLease::~LauncherLease() {
  stopping();
  renewer_.join();
}

void LauncherLease::stopping() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  wake_.notify_all();
}

std::optional<std::string> LauncherLease::lost() const {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [host, seen] : seen_) {
    if (!seen.stopping && now - seen.last > kLeaseDuration) return host;
  }
  return std::nullopt;
}

void LauncherLease::on_lease(const swarm::msg::ServiceHealth& h) {
  const std::string service = h.service().to_string();
  if (service.rfind(kLeasePrefix, 0) != 0 || h.header().run_id().to_string() != run_id_) return;
  const std::string host = service.substr(std::char_traits<char>::length(kLeasePrefix));
  if (host == host_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto& seen = seen_[host];
  seen.last = std::chrono::steady_clock::now();
  seen.stopping = seen.stopping || h.level() == swarm::msg::HEALTH_STOPPING;
}

void LauncherLease::renew(swarm::msg::HealthLevel level) {
  swarm::msg::ServiceHealth h;
  h.header().stamp_ns(swarm::service::wall_ns());
  h.header().run_id(run_id_);
  h.service(lease_name(host_).substr(0, 63));
  h.pid(static_cast<std::uint32_t>(getpid()));
  h.host(host_.substr(0, 63));
  h.level(level);
  h.message(level == swarm::msg::HEALTH_STOPPING ? "launcher stopping the run in order"
                                                 : "launcher lease");
  writer_.write(h);
}

void LauncherLease::renew_until_stopped() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    renew(swarm::msg::HEALTH_OK);
    lock.lock();
    wake_.wait_for(lock, kLeaseRenewal, [this] { return stopping_; });
  }
  lock.unlock();
  renew(swarm::msg::HEALTH_STOPPING);
}

}  // namespace swarm::launch

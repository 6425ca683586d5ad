#include "swarm/service/health.hpp"

#include <unistd.h>

#include <chrono>

namespace swarm::service {

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

namespace {
std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

swarm::msg::HealthLevel to_msg(HealthLevel level) {
  switch (level) {
    case HealthLevel::kOk:
      return swarm::msg::HEALTH_OK;
    case HealthLevel::kWarn:
      return swarm::msg::HEALTH_WARN;
    case HealthLevel::kError:
      return swarm::msg::HEALTH_ERROR;
    case HealthLevel::kStopping:
      return swarm::msg::HEALTH_STOPPING;
  }
  return swarm::msg::HEALTH_ERROR;
}
}  // namespace

HealthReporter::HealthReporter(swarm::dds::Participant& participant, std::string service,
                               std::string backend, std::string run_id)
    : writer_(participant, swarm::dds::topics::kHealth),
      service_(std::move(service)),
      backend_(std::move(backend)),
      run_id_(std::move(run_id)),
      host_(host_name()) {
  publish();
  thread_ = std::thread([this] { loop(); });
}

HealthReporter::~HealthReporter() {
  set(HealthLevel::kStopping, "stopping");
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void HealthReporter::set(HealthLevel level, const std::string& message) {
  bool changed;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    changed = level != level_ || message != message_;
    level_ = level;
    message_ = message;
  }
  if (changed) publish();
}

void HealthReporter::loop() {
  while (!stop_) {
    for (int i = 0; i < 20 && !stop_; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!stop_) publish();
  }
}

void HealthReporter::publish() {
  swarm::msg::ServiceHealth h;
  const std::int64_t now = wall_ns();
  std::lock_guard<std::mutex> lock(mutex_);
  h.header().stamp_ns(now);
  h.header().run_id(run_id_);
  h.service(service_);
  h.backend(backend_);
  h.pid(static_cast<uint32_t>(getpid()));
  h.host(host_.substr(0, 63));
  h.level(to_msg(level_));
  h.message(message_.substr(0, 255));
  h.messages_in(in_.load());
  const std::uint64_t out = out_.load();
  h.messages_out(out);
  h.rejected(rejected_.load());
  if (last_publish_ns_ > 0 && now > last_publish_ns_) {
    h.rate_hz(static_cast<double>(out - last_out_) * 1e9 /
              static_cast<double>(now - last_publish_ns_));
  }
  last_out_ = out;
  last_publish_ns_ = now;
  writer_.write(h);
}

}  // namespace swarm::service

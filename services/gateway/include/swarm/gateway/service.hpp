#pragma once
// The DDS shell of swarm-gateway: reads rt/swarm/plans and rt/swarm/poses, drives the backend
// through the PlanExecutor, publishes rt/swarm/robot_status, and with the sim backend
// rt/swarm/sim/ground_truth and (clock modes scaled/afap) rt/swarm/clock.
#include <cstdint>
#include <memory>

#include "swarm/gateway/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::gateway {

struct GatewaySummary {
  std::uint64_t plans_started = 0;
  std::uint64_t plans_ignored = 0;         ///< not newer than the newest iteration started
  std::uint64_t robot_plans_rejected = 0;  ///< per robot: unknown, outside the arena, not finite
  std::uint64_t statuses = 0;
  std::uint64_t clock_ticks = 0;
  std::uint64_t ground_truth = 0;
  std::uint64_t safety_stops = 0;     ///< times every robot was stopped for stale poses
  std::uint64_t readings_missed = 0;  ///< walk sample points left without a reading (timeout)
  std::int64_t sim_time_ns = 0;       ///< the clock at the end
};

class GatewayService {
 public:
  /// Joins the bus and opens the backend (serial ports, say); throws when it cannot.
  GatewayService(const GatewayConfig& config, const swarm::service::CommonOptions& options);
  ~GatewayService();
  /// Runs until SIGINT/SIGTERM, the --duration deadline or stop() (from any thread).
  GatewaySummary run();
  void stop();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::gateway

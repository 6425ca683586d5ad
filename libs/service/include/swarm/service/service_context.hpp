#pragma once
// What every DDS service holds before its own endpoints: its participant, the run id it stamps,
// the run's clock, its health reporter and its stop signal, in the order they must be built and
// (reversed) destroyed: health publishes HEALTH_STOPPING through the participant when it goes,
// and the clock's reader lives on the participant. A service declares its ServiceContext before
// its writers and readers, so those are destroyed first, while health and participant still exist.
#include <memory>
#include <optional>
#include <string>

#include "swarm/dds/participant.hpp"
#include "swarm/service/cli.hpp"
#include "swarm/service/clock.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/stop_signal.hpp"
#include "swarm/world/world.hpp"

namespace swarm::service {

struct ServiceContext {
  /// `role` names the participant ("swarm-<role>") and the health instance ("<role>"); `backend`
  /// goes into health ("" for none). `clock`: the run's clock settings (the world's), or none for
  /// a service that reads no clock (the gateway is the clock master; the localization's sim
  /// backend follows the clock itself). `configured_domain` and `configured_run_id` are the
  /// configuration's, which --domain / $SWARM_DOMAIN and --run-id override.
  ServiceContext(const CommonOptions& options, int configured_domain,
                 const std::string& configured_run_id,
                 const std::optional<swarm::world::ClockSettings>& clock, const std::string& role,
                 const std::string& backend);
  ServiceContext(const ServiceContext&) = delete;
  ServiceContext& operator=(const ServiceContext&) = delete;

  const swarm::dds::ParticipantOptions participant_options;
  swarm::dds::Participant participant;
  const std::string run_id;
  const std::unique_ptr<Clock> clock;  ///< null when constructed without clock settings
  HealthReporter health;
  StopSignal stop;
};

}  // namespace swarm::service

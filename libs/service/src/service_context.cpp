#include "swarm/service/service_context.hpp"

namespace swarm::service {

ServiceContext::ServiceContext(const CommonOptions& options, int configured_domain,
                               const std::string& configured_run_id,
                               const std::optional<swarm::world::ClockSettings>& clock_settings,
                               const std::string& role, const std::string& backend)
    : participant_options(
          swarm::service::participant_options(options, configured_domain, "swarm-" + role)),
      participant(participant_options),
      run_id(resolve_run_id(options, configured_run_id)),
      clock(clock_settings ? make_clock(*clock_settings, participant) : nullptr),
      health(participant, role, backend, run_id),
      stop(options.duration_s) {}

}  // namespace swarm::service

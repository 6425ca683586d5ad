#pragma once
// The keys every service's configuration shares, read in one place: the DDS domain and the run id
// (the command line's --domain / $SWARM_DOMAIN and --run-id override them), and "world", the run's
// world that the launcher gives every service (each service reads the parts it needs).
#include <initializer_list>
#include <string>
#include <string_view>

#include "swarm/core/config.hpp"

namespace swarm {

/// The highest DDS domain id: RTPS puts a domain's ports at 7400 + 250 * domain + ..., which must
/// stay below 65536. Every domain a configuration, a command line or $SWARM_DOMAIN gives is
/// checked against it.
inline constexpr int kMaxDomainId = 232;

struct ServiceKeys {
  int domain = 0;
  std::string run_id;  ///< "" = none configured
};

/// The shared keys of `root`; a domain outside [0, kMaxDomainId] is an InputError naming it.
ServiceKeys parse_service_keys(const ConfigNode& root);

/// reject_unknown_keys for a service's top level: `own` and the shared keys.
void reject_unknown_service_keys(const ConfigNode& root,
                                 std::initializer_list<std::string_view> own);

}  // namespace swarm

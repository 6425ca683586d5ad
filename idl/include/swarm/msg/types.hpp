#pragma once
// Every generated topic type, and a one-call registration of their TypeObjects.
#include "swarm/msg/BeliefPubSubTypes.h"
#include "swarm/msg/CommonPubSubTypes.h"
#include "swarm/msg/FoxglovePubSubTypes.h"
#include "swarm/msg/IterationPubSubTypes.h"
#include "swarm/msg/PosePubSubTypes.h"
#include "swarm/msg/ReplayPubSubTypes.h"
#include "swarm/msg/RobotPubSubTypes.h"
#include "swarm/msg/RssiPubSubTypes.h"
#include "swarm/msg/RunPubSubTypes.h"
#include "swarm/msg/SwarmPubSubTypes.h"
#include "swarm/msg/topic_types.hpp"

namespace swarm::msg {

/// Registers the TypeObjects of every type in idl/ with Fast DDS's TypeObjectFactory (idempotent,
/// thread-safe). Needed before a DynamicType can be built from a type name.
void register_all_type_objects();

}  // namespace swarm::msg

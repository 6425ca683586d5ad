#pragma once
// Every top-level topic type of idl/, once: X(namespace, Type) per type. Whatever must list them
// all (the typed endpoints' PubSubType map, the raw reader's generated type supports) expands this
// list, so a new topic type is added here and nowhere else.
#define SWARM_FOR_EACH_TOPIC_TYPE(X) \
  X(swarm::msg, RobotPose)           \
  X(swarm::msg, RssiSample)          \
  X(swarm::msg, IterationTargets)    \
  X(swarm::msg, IterationPlan)       \
  X(swarm::msg, RobotStatus)         \
  X(swarm::msg, SwarmState)          \
  X(swarm::msg, Belief)              \
  X(swarm::msg, RunConfig)           \
  X(swarm::msg, ServiceHealth)       \
  X(swarm::msg, ClockTick)           \
  X(swarm::msg, ReplayCommand)       \
  X(swarm::msg, ReplayStatus)        \
  X(foxglove, Grid)

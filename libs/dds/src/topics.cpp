#include "swarm/dds/topics.hpp"

namespace swarm::dds {

const char* writer_profile(QosKind kind) {
  switch (kind) {
    case QosKind::kSensor:
      return "sensor_writer";
    case QosKind::kCommand:
      return "command_writer";
    case QosKind::kState:
      return "state_writer";
  }
  return "command_writer";
}

const char* reader_profile(QosKind kind) {
  switch (kind) {
    case QosKind::kSensor:
      return "sensor_reader";
    case QosKind::kCommand:
      return "command_reader";
    case QosKind::kState:
      return "state_reader";
  }
  return "command_reader";
}

const char* observer_reader_profile(QosKind kind) {
  switch (kind) {
    case QosKind::kSensor:
      return "observer_sensor_reader";
    case QosKind::kCommand:
      return "observer_command_reader";
    case QosKind::kState:
      return "observer_state_reader";
  }
  return "observer_command_reader";
}

namespace topics {
const TopicSpec kPoses{"rt/swarm/poses", "swarm::msg::dds_::RobotPose_", QosKind::kSensor,
                       "robot poses from localization (mm, rad), ~100 Hz per robot"};
const TopicSpec kGroundTruth{"rt/swarm/sim/ground_truth", "swarm::msg::dds_::RobotPose_",
                             QosKind::kSensor, "simulated robots' true poses (sim gateway)"};
// Targets, plans and samples are state, not commands: transient local with the latest per instance,
// so a service restarted mid-run receives where the run is at once (docs/protocol.md, Restarts).
const TopicSpec kRssi{"rt/swarm/rssi", "swarm::msg::dds_::RssiSample_", QosKind::kState,
                      "RSSI samples (dBm) at executed positions, one per robot per iteration"};
// Readings at the stops of Strategy 2's walks; the gateway decides the leave point from them.
const TopicSpec kBoundaryRssi{
    "rt/swarm/boundary_rssi", "swarm::msg::dds_::RssiSample_", QosKind::kCommand,
    "RSSI samples (dBm) at the stops of Strategy 2's walks round obstacles"};
const TopicSpec kTargets{"rt/swarm/targets", "swarm::msg::dds_::IterationTargets_", QosKind::kState,
                         "per-iteration PSO targets from the optimizer"};
const TopicSpec kPlans{"rt/swarm/plans", "swarm::msg::dds_::IterationPlan_", QosKind::kState,
                       "collision-free plans from the planner"};
const TopicSpec kRobotStatus{"rt/swarm/robot_status", "swarm::msg::dds_::RobotStatus_",
                             QosKind::kState, "robot status from the gateway (arrived, faults)"};
const TopicSpec kSwarmState{"rt/swarm/swarm_state", "swarm::msg::dds_::SwarmState_",
                            QosKind::kState,
                            "optimizer state: iteration, pbest, gbest, termination"};
// What the search believes (the surrogate's model, every particle's memory), and the surrogate's
// model again as Foxglove's Grid (metres), which Foxglove's 3D panel draws as it is.
const TopicSpec kBelief{"rt/swarm/belief", "swarm::msg::dds_::Belief_", QosKind::kState,
                        "the search's belief: model mean/sd grid, choices, pbests, estimate"};
const TopicSpec kBeliefGrid{"rt/swarm/belief_grid", "foxglove::dds_::Grid_", QosKind::kState,
                            "the surrogate's model mean and sd as a foxglove.Grid (m)"};
// The floor map, once a run (transient local: a viewer that joins later still gets it).
const TopicSpec kMap{"rt/swarm/map", "foxglove::dds_::Grid_", QosKind::kState,
                     "the floor map as a foxglove.Grid (m): 0 free, 50 kept out, 100 obstacle"};
const TopicSpec kRunConfig{"rt/swarm/run_config", "swarm::msg::dds_::RunConfig_", QosKind::kState,
                           "the run's configuration, seed and software version"};
const TopicSpec kHealth{"rt/swarm/health", "swarm::msg::dds_::ServiceHealth_", QosKind::kState,
                        "service health, one instance per service"};
const TopicSpec kClock{"rt/swarm/clock", "swarm::msg::dds_::ClockTick_", QosKind::kSensor,
                       "simulation clock"};
// Steering a replay: commands to swarm-recorder replay, and where the replay is.
const TopicSpec kReplayCommand{"rt/swarm/replay/command", "swarm::msg::dds_::ReplayCommand_",
                               QosKind::kCommand,
                               "commands to a replay: pause, resume, rate, seek, time base"};
const TopicSpec kReplayStatus{"rt/swarm/replay/status", "swarm::msg::dds_::ReplayStatus_",
                              QosKind::kState,
                              "where a replay is: iteration, rate, paused, time base"};
}  // namespace topics

const std::vector<TopicSpec>& all_topics() {
  static const std::vector<TopicSpec> all{
      topics::kPoses,   topics::kGroundTruth, topics::kRssi,          topics::kBoundaryRssi,
      topics::kTargets, topics::kPlans,       topics::kRobotStatus,   topics::kSwarmState,
      topics::kBelief,  topics::kBeliefGrid,  topics::kMap,           topics::kRunConfig,
      topics::kHealth,  topics::kClock,       topics::kReplayCommand, topics::kReplayStatus};
  return all;
}

const TopicSpec* find_topic(const std::string& name) {
  for (const auto& t : all_topics()) {
    const std::string full = t.name;
    if (full == name || full == "rt/swarm/" + name || full == "rt/" + name || full == "rt" + name) {
      return &t;
    }
  }
  return nullptr;
}

}  // namespace swarm::dds

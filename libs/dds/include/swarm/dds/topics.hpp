#pragma once
// The system's topics: name, registered type name and QoS profile, in one table so that every
// service, the recorder and the monitor agree. Names follow the ROS 2 convention ("rt/" prefix), so
// with the ROS 2 style type names ROS 2 tools see them as /swarm/....
#include <string>
#include <vector>

namespace swarm::dds {

/// QoS families; each maps to a writer and a reader profile in deploy/dds/*.xml.
enum class QosKind {
  kSensor,   ///< best effort, keep last: poses, ground truth, clock
  kCommand,  ///< reliable, short heartbeat: the boundary walk's readings (rt/swarm/boundary_rssi)
  kState,    ///< reliable, transient local, keep last per key: swarm state, status, health, config
};

struct TopicSpec {
  const char* name;       ///< DDS topic name
  const char* type_name;  ///< registered type name (ROS 2 style, from fastddsgen -typeros2)
  QosKind qos;
  const char* summary;  ///< one line for `swarm-monitor list`
};

const char* writer_profile(QosKind kind);
const char* reader_profile(QosKind kind);
/// Readers of observers that must see every sample (recorder, monitor): keep all, not keep last,
/// so a burst that arrives while the observer is busy is queued, not overwritten.
const char* observer_reader_profile(QosKind kind);

namespace topics {
extern const TopicSpec kPoses;
extern const TopicSpec kGroundTruth;
extern const TopicSpec kRssi;
extern const TopicSpec kBoundaryRssi;
extern const TopicSpec kTargets;
extern const TopicSpec kPlans;
extern const TopicSpec kRobotStatus;
extern const TopicSpec kSwarmState;
extern const TopicSpec kBelief;
extern const TopicSpec kBeliefGrid;
extern const TopicSpec kMap;
extern const TopicSpec kRunConfig;
extern const TopicSpec kHealth;
extern const TopicSpec kClock;
extern const TopicSpec kReplayCommand;
extern const TopicSpec kReplayStatus;
}  // namespace topics

/// Every topic of the system, in a stable order.
const std::vector<TopicSpec>& all_topics();
/// The spec of a topic by DDS name or by short name ("poses" for "rt/swarm/poses"); nullptr if
/// none.
const TopicSpec* find_topic(const std::string& name);

}  // namespace swarm::dds

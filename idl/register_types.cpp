#include <mutex>

#include "swarm/msg/CommonTypeObject.h"
#include "swarm/msg/IterationTypeObject.h"
#include "swarm/msg/PoseTypeObject.h"
#include "swarm/msg/RobotTypeObject.h"
#include "swarm/msg/RssiTypeObject.h"
#include "swarm/msg/RunTypeObject.h"
#include "swarm/msg/SwarmTypeObject.h"
#include "swarm/msg/types.hpp"

namespace swarm::msg {

void register_all_type_objects() {
  static std::once_flag once;
  std::call_once(once, [] {
    registerCommonTypes();
    registerPoseTypes();
    registerRssiTypes();
    registerIterationTypes();
    registerRobotTypes();
    registerSwarmTypes();
    registerRunTypes();
  });
}

const char* const* topic_type_names(std::size_t* count) {
  static const char* const names[] = {
      "swarm::msg::dds_::RobotPose_",        "swarm::msg::dds_::RssiSample_",
      "swarm::msg::dds_::IterationTargets_", "swarm::msg::dds_::IterationPlan_",
      "swarm::msg::dds_::RobotStatus_",      "swarm::msg::dds_::SwarmState_",
      "swarm::msg::dds_::RunConfig_",        "swarm::msg::dds_::ServiceHealth_",
      "swarm::msg::dds_::ClockTick_",
  };
  *count = sizeof(names) / sizeof(names[0]);
  return names;
}

}  // namespace swarm::msg

#include <mutex>

#include "swarm/msg/BeliefTypeObject.h"
#include "swarm/msg/CommonTypeObject.h"
#include "swarm/msg/FoxgloveTypeObject.h"
#include "swarm/msg/IterationTypeObject.h"
#include "swarm/msg/PoseTypeObject.h"
#include "swarm/msg/ReplayTypeObject.h"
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
    registerBeliefTypes();
    registerReplayTypes();
    registerFoxgloveTypes();
  });
}

}  // namespace swarm::msg

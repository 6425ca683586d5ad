// swarm-planner: answers each iteration's targets (rt/swarm/targets) with a plan (rt/swarm/plans).
#include "swarm/planner/service.hpp"
#include "swarm/service/service_main.hpp"

int main(int argc, char** argv) {
  using namespace swarm::planner;
  return swarm::service::service_main<PlannerConfig, PlannerService>(
      argc, argv,
      {"swarm-planner", "planner",
       "swarm-planner: reads rt/swarm/targets (IterationTargets) and rt/swarm/poses, publishes one "
       "IterationPlan per iteration on rt/swarm/plans: the static obstacle strategy (none, "
       "strategy1, strategy2), the end-point arrangement and sequential moves of docs/planning.md, "
       "on the "
       "world's obstacle map. Without a --config: the default world, strategy1, collision "
       "avoidance.",
       default_config, parse_config});
}

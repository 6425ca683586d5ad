// Test helper: joins a domain with a DDS profiles file (a role's secure profile) and tries to
// create a writer for rt/swarm/plans. Prints "created" (exit 0) or "refused: <why>" (exit 3).
// Usage: swarm_test_secure_probe PROFILES.xml DOMAIN
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "swarm/dds/endpoints.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/dds/topics.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s PROFILES.xml DOMAIN\n", argv[0]);
    return 2;
  }
  try {
    swarm::dds::ParticipantOptions po;
    po.profiles_file = argv[1];
    po.domain_id = std::atoi(argv[2]);
    po.name = "secure-probe";
    swarm::dds::Participant participant(po);
    swarm::dds::Writer<swarm::msg::IterationPlan> writer(participant, swarm::dds::topics::kPlans);
    std::printf("created\n");
    return 0;
  } catch (const std::exception& e) {
    std::printf("refused: %s\n", e.what());
    return 3;
  }
}

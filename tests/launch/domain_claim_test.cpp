// The launcher's own domain (libs/launch/include/swarm/launch/domain_claim.hpp) and unique run ids:
// two searches on one host never share a bus, and never a run id.
#include "swarm/launch/domain_claim.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>
#include <set>

#include "support/process.hpp"
#include "swarm/core/error.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/service/cli.hpp"

namespace {

using swarm::launch::DomainClaim;
using swarm::launch::DomainRequest;

DomainRequest request_in(const swarm::test::TempDir& dir) {
  DomainRequest r;
  r.lock_dir = dir.file("locks");
  r.first_candidate = 100 + static_cast<int>(getpid() % 100);
  return r;
}

TEST(DomainClaim, LaunchersStartedTogetherGetDifferentDomains) {
  swarm::test::TempDir dir;
  auto request = request_in(dir);
  request.probe = false;
  std::set<int> domains;
  std::vector<DomainClaim> held;
  for (int i = 0; i < 4; ++i) {
    held.push_back(DomainClaim::claim(request));
    domains.insert(held.back().domain());
    EXPECT_GE(held.back().domain(), 100);
    EXPECT_LE(held.back().domain(), 199);
  }
  EXPECT_EQ(domains.size(), 4u);
  // Released with its claim: the first candidate is free again.
  const int first = held.front().domain();
  held.erase(held.begin());
  EXPECT_EQ(DomainClaim::claim(request).domain(), first);
}

TEST(DomainClaim, AGivenDomainHeldByAnotherLauncherIsRefusedNamingIt) {
  swarm::test::TempDir dir;
  auto request = request_in(dir);
  request.probe = false;
  request.requested = 150;
  const auto first = DomainClaim::claim(request);
  try {
    DomainClaim::claim(request);
    FAIL() << "expected an error";
  } catch (const swarm::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--domain"), std::string::npos) << what;
    EXPECT_NE(what.find("150"), std::string::npos) << what;
  }
}

TEST(DomainClaim, ADomainWithAnotherRunsParticipantsIsRefusedButObserversMayShareIt) {
  swarm::test::TempDir dir;
  auto request = request_in(dir);
  request.probe_time = std::chrono::milliseconds(1500);
  const int domain = swarm::test::test_domain();
  request.requested = domain;
  {
    swarm::dds::ParticipantOptions po;
    po.domain_id = domain;
    po.name = "swarm-monitor";
    swarm::dds::Participant observer(po);
    EXPECT_EQ(DomainClaim::claim(request).domain(), domain);  // a monitor is no run
  }
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "swarm-planner";
  swarm::dds::Participant planner(po);
  try {
    DomainClaim::claim(request);
    FAIL() << "expected an error";
  } catch (const swarm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("swarm-planner"), std::string::npos) << e.what();
  }
  // Left to choose, the launcher passes over that domain.
  request.requested.reset();
  request.first_candidate = domain;
  request.probe_time = std::chrono::milliseconds(1000);
  if (domain >= 100 && domain <= 199) {
    EXPECT_NE(DomainClaim::claim(request).domain(), domain);
  }
}

TEST(RunId, IdsMadeInTheSameSecondDiffer) {
  std::set<std::string> ids;
  for (int i = 0; i < 50; ++i) ids.insert(swarm::service::make_run_id("sim-s1"));
  EXPECT_EQ(ids.size(), 50u);
  EXPECT_TRUE(std::regex_match(*ids.begin(), std::regex("\\d{8}-\\d{6}-sim-s1-[0-9a-f]{6}")))
      << *ids.begin();
}

}  // namespace

// The services split across simulated lab hosts (network namespaces of the test's own, joined by a
// bridge): a full simulated search completes over the lab profiles, also with 10 % of the frames
// between hosts lost.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>

#include "lab/lab_support.hpp"

namespace {

using namespace swarm::test;

const std::vector<std::vector<std::string>> kThreeHosts = {
    {"recorder", "optimizer"}, {"planner", "localization"}, {"gateway", "rssi"}};

std::string profile(const char* name) {
  return std::string(SWARM_SOURCE_DIR) + "/deploy/dds/" + name;
}

void expect_completed(const LabRun& run) {
  for (std::size_t i = 0; i < run.hosts.size(); ++i) {
    const auto& h = run.hosts[i];
    EXPECT_EQ(h.exit_code, 0) << "host h" << i << ":\n" << h.out << h.err;
    ASSERT_TRUE(h.result.is_object()) << "host h" << i << ":\n" << h.out << h.err;
    EXPECT_TRUE(h.result["completed"].get<bool>()) << "host h" << i;
    EXPECT_EQ(h.result["run_id"], run.run_id);
  }
  const auto& coordinator = run.hosts[0].result;
  ASSERT_EQ(coordinator["termination"], "stalled") << run.hosts[0].err;
  EXPECT_GE(coordinator["gbest_dbm"].get<double>(), -31.0);
  EXPECT_GT(coordinator["iterations"].get<int>(), 20);
  EXPECT_GT(coordinator["distance_mm"].get<double>(), 1000.0);
}

void print_times(const char* what, const IterationTimes& t) {
  std::printf("%s: %zu iterations, mean %.3f s, median %.3f s, max %.3f s per iteration\n", what,
              t.seconds.size(), t.mean(), t.median(), t.max());
}

TEST(LabNetns, SearchSplitOverThreeHostsWithMulticastDiscovery) {
  TempDir dir;
  LabNetwork net(3);
  const auto manifest =
      write_manifest(dir, net, kThreeHosts, {{"dds_profiles", profile("lab-multicast.xml")}});
  const auto run = run_lab(dir, net, manifest, 3);
  expect_completed(run);
  const auto times = iteration_times(run.recording, run.run_id);
  print_times("multicast, no loss", times);
  EXPECT_GT(times.seconds.size(), 19u);
}

TEST(LabNetns, SearchCompletesWithTenPercentLossAndNoIterationStalls) {
  TempDir dir;
  LabNetwork net(3);
  const auto manifest =
      write_manifest(dir, net, kThreeHosts, {{"dds_profiles", profile("lab-multicast.xml")}});
  net.set_loss(10);
  const auto run = run_lab(dir, net, manifest, 3);
  expect_completed(run);
  EXPECT_GT(net.dropped_frames(), 100) << "the loss rule dropped nothing";
  std::printf("frames dropped between hosts: %ld\n", net.dropped_frames());
  const auto times = iteration_times(run.recording, run.run_id);
  print_times("multicast, 10 % loss", times);
  EXPECT_GT(times.seconds.size(), 19u);
  // Fast DDS's default heartbeat (3 s) would hold an iteration for seconds after a lost frame;
  // the profiles' 20 ms heartbeats repair it within a fraction of one.
  EXPECT_LT(times.max(), 3.0);
}

TEST(LabNetns, SearchSplitOverTwoHostsWithADiscoveryServer) {
  TempDir dir;
  // The switch drops multicast: the hosts can only find each other through the server on h0.
  LabNetwork net(2, /*block_multicast=*/true);
  const auto manifest = write_manifest(
      dir, net, {{"recorder", "optimizer", "planner"}, {"localization", "gateway", "rssi"}},
      {{"dds_profiles", profile("lab-discovery-server.xml")},
       {"discovery_server", {{"host", "h0"}}}});
  const auto run = run_lab(dir, net, manifest, 2);
  expect_completed(run);
  EXPECT_TRUE(
      std::ifstream(dir.file("out") + "/" + run.run_id + "/logs/discovery-server.log").good());
  // Something did try multicast (the kernel's IGMP reports at least): the block was real.
  EXPECT_GT(net.blocked_multicast_frames(), 0);
  print_times("discovery server, no loss", iteration_times(run.recording, run.run_id));
}

TEST(LabNetns, SecuredSearchSplitOverThreeHosts) {
  TempDir dir;
  LabNetwork net(3);
  // One security folder for the lab (every host reads the same path here), profiles over the
  // multicast lab profile.
  run_or_throw(bin("swarm-security") + " init " + dir.file("security") + " --days 30 --base " +
               profile("lab-multicast.xml") + " > /dev/null");
  const auto manifest = write_manifest(
      dir, net, kThreeHosts,
      {{"dds_profiles", profile("lab-multicast.xml")}, {"security", dir.file("security")}});
  const auto run = run_lab(dir, net, manifest, 3);
  expect_completed(run);
  for (const auto& h : run.hosts) {
    EXPECT_NE(h.err.find("secured run: every participant with its role's certificate"),
              std::string::npos)
        << h.err;
  }
  print_times("multicast, secured, no loss", iteration_times(run.recording, run.run_id));
}

// "No orphans" across hosts: each host's swarm-launch starts its own services, so the kernel's
// parent-death signal only covers one host. SIGKILL of h0's launcher (recorder, optimizer) must
// also stop h1's services (the gateway halting every robot first): h1's launcher hears h0's lease
// end (swarm/launch/launcher_lease.hpp), stops them as on Ctrl-C and exits 1 naming h0.
TEST(LabNetns, AKilledLaunchersLeaseEndsTheOtherHostsServicesWithin2s) {
  TempDir dir;
  LabNetwork net(2);
  const auto manifest = write_manifest(
      dir, net, {{"recorder", "optimizer"}, {"planner", "localization", "gateway", "rssi"}},
      {{"dds_profiles", profile("lab-multicast.xml")}});
  const std::string run_id = "netns-kill-" + std::to_string(getpid());
  auto h1 = start_lab_host(dir, net, manifest, 1, run_id, test_domain());
  auto h0 = start_lab_host(dir, net, manifest, 0, run_id, test_domain());
  std::map<std::string, pid_t> pids;
  const auto gone = kill_launcher_mid_run(dir, *h0, pids);
  EXPECT_EQ(h0->wait(std::chrono::seconds(5)), -SIGKILL);
  const int h1_exit = h1->wait(std::chrono::seconds(10));
  ASSERT_EQ(pids.size(), run_roles().size());
  for (const auto& [role, pid] : pids) EXPECT_GT(pid, 0) << role << " was not running";
  EXPECT_LT(gone.count(), 2000) << "services of a host outlived the killed launcher";
  std::printf("lab: every service of both hosts gone %lld ms after SIGKILL of h0's launcher\n",
              static_cast<long long>(gone.count()));
  EXPECT_EQ(h1_exit, 1) << h1->err();
  EXPECT_NE(h1->err().find("the launcher of host h0 is gone"), std::string::npos) << h1->err();
  const std::string run_folder = dir.file("out") + "/" + run_id;
  const auto gateway_log = read_file(run_folder + "/logs/gateway.log");
  EXPECT_NE(gateway_log.find("gateway: every robot halted"), std::string::npos) << gateway_log;
  // h0's recorder stopped with its launcher (the gateway's last statuses came after it).
  expect_sound_recording(run_folder + "/recording.sqlite");
}

}  // namespace

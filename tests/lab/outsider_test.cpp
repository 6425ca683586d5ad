// The README's three-host lab (deploy/lab/three-hosts.json) seen from outside: one swarm-launch
// per host over the manifest, once on three hosts of their own (network namespaces joined by a
// bridge) and once all on one machine as the README's commands run there, each with and without
// --secure. An outsider on host pc1 (a participant with the lab's transport profile and no
// certificate) lists the topics, echoes the swarm state, and a capture records pc1's traffic. A
// secured run must show it no topic, no sample and no plaintext payload; the unsecured control
// shows all three, so the test can fail. A secured run's services must also start without a
// single Fast DDS profile error (the clash that made them run unsecured).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lab/capture.hpp"
#include "lab/lab_support.hpp"

namespace {

using namespace swarm::test;

struct Case {
  bool three_namespaces;  ///< else every host in one namespace: one machine
  bool secure;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  return std::string(info.param.three_namespaces ? "ThreeHosts" : "OneMachine") +
         (info.param.secure ? "Secured" : "Unsecured");
}

class LabOutsider : public testing::TestWithParam<Case> {};

std::string lab_profile() {
  return std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-multicast.xml";
}

/// The README's manifest with its launch file replaced by one whose search lasts (scaled clock)
/// and writes into the test's folder; on three namespaces each host gets its namespace's address.
std::string readme_manifest(const TempDir& dir, const LabNetwork& net, bool three_namespaces,
                            std::vector<std::string>& hosts) {
  std::ifstream in(std::string(SWARM_SOURCE_DIR) + "/deploy/lab/three-hosts.json");
  std::stringstream text;
  text << in.rdbuf();
  auto manifest = nlohmann::json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 30}};
  dir.write("launch.json", launch.dump(2));
  manifest["launch"] = dir.file("launch.json");
  manifest["dds_profiles"] = lab_profile();
  int i = 0;
  for (auto& [name, host] : manifest["hosts"].items()) {
    hosts.push_back(name);
    if (three_namespaces) host["address"] = net.address(i++);
  }
  return dir.write("manifest.json", manifest.dump(2));
}

TEST_P(LabOutsider, SeesNothingOfASecuredRunAndEverythingOfAnUnsecuredOne) {
  const auto [three_namespaces, secure] = GetParam();
  TempDir dir;
  LabNetwork net(three_namespaces ? 3 : 1);
  std::vector<std::string> hosts;
  const auto manifest = readme_manifest(dir, net, three_namespaces, hosts);
  ASSERT_EQ(hosts.size(), 3u);
  ASSERT_EQ(hosts[0], "pc1");  // the optimizer's host, started last (it waits for the others)
  std::vector<std::string> extra;
  if (secure) {
    run_or_throw(bin("swarm-security") + " init " + dir.file("security") + " --days 30 --base " +
                 lab_profile() + " > /dev/null");
    extra = {"--secure", dir.file("security")};
  }
  const int domain = test_domain();
  const std::string run_id = "outsider-" + std::to_string(getpid());
  auto capture = start_capture(dir, net, "capture");
  std::vector<std::unique_ptr<ChildProcess>> launchers(hosts.size());
  for (int i = static_cast<int>(hosts.size()) - 1; i >= 0; --i) {
    auto argv = net.in_host(three_namespaces ? i : 0);
    for (const auto& a :
         std::vector<std::string>{bin("swarm-launch"), "--manifest", manifest, "--host", hosts[i],
                                  "--run-id", run_id, "--domain", std::to_string(domain), "--json",
                                  dir.file("result-" + hosts[i] + ".json")})
      argv.push_back(a);
    for (const auto& a : extra) argv.push_back(a);
    launchers[i] = std::make_unique<ChildProcess>(argv, std::vector<std::string>{},
                                                  dir.file("launch-" + hosts[i]));
  }
  const auto all_logs = [&] {
    std::string text;
    for (std::size_t i = 0; i < hosts.size(); ++i)
      text += "== " + hosts[i] + ":\n" + launchers[i]->err();
    return text;
  };
  ASSERT_TRUE(wait_for_text(*launchers[0], "started on domain " + std::to_string(domain),
                            std::chrono::seconds(90)))
      << all_logs();

  // The outsider, on pc1 while the search runs: the lab's transport profile, no certificate.
  auto outsider = [&](const std::vector<std::string>& command, const std::string& name) {
    auto argv = net.in_host(0);
    for (const auto& a :
         std::vector<std::string>{bin("swarm-monitor"), "--domain", std::to_string(domain),
                                  "--dds-profiles", lab_profile()})
      argv.push_back(a);
    for (const auto& a : command) argv.push_back(a);
    return std::make_unique<ChildProcess>(argv, std::vector<std::string>{}, dir.file(name));
  };
  auto list = outsider({"list", "--wait", "4"}, "outsider-list");
  auto echo =
      outsider({"--duration", "5", "echo", "rt/swarm/swarm_state", "-n", "1"}, "outsider-echo");
  list->wait(std::chrono::seconds(30));
  echo->wait(std::chrono::seconds(30));

  std::vector<int> codes;
  for (auto& l : launchers) codes.push_back(l->wait(std::chrono::seconds(180)));
  const auto pcap = stop_capture(dir, net, *capture, "capture");
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    EXPECT_EQ(codes[i], 0) << all_logs();
    if (secure) {
      EXPECT_NE(launchers[i]->err().find("secured run: every participant"), std::string::npos)
          << launchers[i]->err();
    }
  }
  const auto result = nlohmann::json::parse(read_file(dir.file("result-pc1.json")));
  EXPECT_EQ(result["termination"], "stalled") << launchers[0]->err();

  // No profile error anywhere: the launchers' own logs and every service's.
  std::string logs;
  for (auto& l : launchers) logs += l->err();
  for (const auto& e :
       std::filesystem::directory_iterator(dir.file("out") + "/" + run_id + "/logs"))
    logs += read_file(e.path().string());
  EXPECT_EQ(logs.find("XMLPARSER"), std::string::npos) << "a Fast DDS profile error in the logs";

  const auto listed = list->out();
  const auto echoed = echo->out();
  const bool run_id_captured = contains_bytes(pcap, run_id);
  std::printf("%s: outsider listed %zu bytes, echoed %zu bytes; capture %ju bytes, run id %s\n",
              case_name({GetParam(), 0}).c_str(), listed.size(), echoed.size(),
              static_cast<std::uintmax_t>(std::filesystem::file_size(pcap)),
              run_id_captured ? "in it" : "not in it");
  EXPECT_GT(std::filesystem::file_size(pcap), 100000u);
  // The topics the outsider's list found with at least one writer (the outsider's own echo is a
  // reader of rt/swarm/swarm_state, and its list sees that reader).
  std::set<std::string> written;
  std::istringstream lines(listed);
  for (std::string topic, type; lines >> topic;) {
    int writers = 0;
    if (topic.rfind("rt/swarm/", 0) == 0 && lines >> type >> writers && writers > 0)
      written.insert(topic);
    lines.ignore(1 << 20, '\n');
  }
  if (secure) {
    EXPECT_TRUE(written.empty()) << listed;
    EXPECT_EQ(echoed.find("iteration"), std::string::npos) << echoed;
    for (const std::string& plain : {run_id, std::string("resolved_world"),
                                     std::string("IterationPlan_"), std::string("RobotPose_")}) {
      EXPECT_FALSE(contains_bytes(pcap, plain)) << plain << " in the capture of a secured run";
    }
  } else {
    EXPECT_TRUE(written.count("rt/swarm/swarm_state")) << listed;
    EXPECT_TRUE(written.count("rt/swarm/plans")) << listed;
    EXPECT_NE(echoed.find(run_id), std::string::npos) << echoed << echo->err();
    EXPECT_TRUE(run_id_captured);
  }
}

INSTANTIATE_TEST_SUITE_P(Lab, LabOutsider,
                         testing::Values(Case{true, true}, Case{true, false}, Case{false, true},
                                         Case{false, false}),
                         case_name);

}  // namespace

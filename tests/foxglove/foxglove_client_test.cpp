// End to end: Foxglove's own client and decoders (tests/js/foxglove_client_check.js, npm packages
// pinned in tests/js) connect to a Foxglove WebSocket server over a real socket, subscribe to
// every channel during a sim search, decode each message from its omgidl schema and compare it
// with what `swarm-monitor echo` printed for the same topic in the same run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "swarm/dds/topics.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;
constexpr int kDomainBase = 40;

std::string file_name_of(const std::string& topic) {
  std::string s = topic;
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

/// Waits until the server prints its address (".../127.0.0.1:PORT/..." on stdout); 0 on timeout.
int wait_for_port(const ChildProcess& p, std::chrono::seconds timeout) {
  static const std::regex address("127\\.0\\.0\\.1:([0-9]+)/");
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    std::smatch m;
    const auto out = p.out();
    if (std::regex_search(out, m, address)) return std::stoi(m[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

struct EchoMonitors {
  std::vector<std::unique_ptr<ChildProcess>> processes;
  std::vector<std::string> node_args;  // --echo TOPIC=FILE ...
};

/// The replay's topics carry nothing during a search (only `swarm-recorder replay` and a page
/// steering it write them), nor does the belief grid of a PSO search: they are advertised, but not
/// compared. The surrogate searches the flat's floor map (its map goes out on rt/swarm/map, and
/// nobody walks round an obstacle), a PSO variant the obstacle map with Strategy 2 (its walks'
/// readings on rt/swarm/boundary_rssi, and no floor map).
bool carries_search_traffic(const swarm::dds::TopicSpec& t, const std::string& variant) {
  const std::string name = t.name;
  const bool surrogate = variant == "surrogate";
  if (name == swarm::dds::topics::kBeliefGrid.name) return surrogate;
  if (name == swarm::dds::topics::kMap.name) return surrogate;
  if (name == swarm::dds::topics::kBoundaryRssi.name) return !surrogate;
  return name != swarm::dds::topics::kReplayCommand.name &&
         name != swarm::dds::topics::kReplayStatus.name;
}

EchoMonitors start_echo_monitors(const TempDir& dir, int domain, const std::string& variant) {
  EchoMonitors m;
  for (const auto& t : swarm::dds::all_topics()) {
    if (!carries_search_traffic(t, variant)) continue;
    const auto prefix = dir.file("echo" + file_name_of(t.name));
    m.processes.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{bin("swarm-monitor"), "echo", t.name, "--domain",
                                 std::to_string(domain)},
        std::vector<std::string>{}, prefix));
    m.node_args.push_back("--echo");
    m.node_args.push_back(std::string(t.name) + "=" + prefix + ".out");
  }
  return m;
}

std::string best_effort_topics() {
  std::string list;
  for (const auto& t : swarm::dds::all_topics()) {
    if (t.qos != swarm::dds::QosKind::kSensor) continue;
    list += (list.empty() ? "" : ",") + std::string(t.name);
  }
  return list;
}

/// Runs the whole check against a server listening on `port`; returns the node script's summary.
/// The search the clients watch: Strategy 2 on the obstacle map searched by a PSO `variant`, or the
/// surrogate on the flat's floor map (deploy/launch/flat.json; its belief has a grid, on
/// rt/swarm/belief_grid, and its map goes out on rt/swarm/map).
nlohmann::json check_with_foxglove_client(const TempDir& dir, EchoMonitors& echo, int port,
                                          const std::string& variant) {
  std::vector<std::string> argv{
      SWARM_NODE,      std::string(SWARM_SOURCE_DIR) + "/tests/js/foxglove_client_check.js",
      "--url",         "ws://127.0.0.1:" + std::to_string(port) + "/",
      "--ready-file",  dir.file("subscribed"),
      "--best-effort", best_effort_topics()};
  argv.insert(argv.end(), echo.node_args.begin(), echo.node_args.end());
  ChildProcess node(argv, {"NODE_PATH=" + std::string(SWARM_JS_MODULES)}, dir.file("node"));
  EXPECT_TRUE(wait_for_file(dir.file("subscribed"), std::chrono::seconds(30)))
      << node.out() << node.err();

  auto launch = variant == "surrogate" ? flat_launch() : strategy2_launch();
  // A scaled clock instead of as fast as possible: with a reader per topic beside two servers on
  // two cores, readers starved for CPU acknowledged late, and the keep-last-1 writers of targets
  // and swarm state replaced samples before every reader had them (the drop counters of
  // swarm-monitor showed it: 15 of 32 target sets never reached one echo).
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 100}};
  const auto run = run_launch(dir, launch, kDomainBase);
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(run.result.value("completed", false)) << run.result.dump();
  // Every service has stopped: nothing is published any more. Let the last samples arrive.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (auto& p : echo.processes) p->signal(SIGINT);
  for (auto& p : echo.processes) EXPECT_EQ(p->wait(std::chrono::seconds(10)), 0) << p->err();
  node.signal(SIGTERM);
  const int code = node.wait(std::chrono::seconds(120));
  std::cout << node.out() << node.err();
  EXPECT_EQ(code, 0) << node.out() << node.err();
  // The script prints one JSON line: its summary.
  const auto out = node.out();
  const auto start = out.rfind("\n{");
  return nlohmann::json::parse(start == std::string::npos ? out : out.substr(start + 1), nullptr,
                               false);
}

void expect_every_topic_delivered(const nlohmann::json& summary, const std::string& variant) {
  ASSERT_TRUE(summary.is_object()) << summary.dump();
  EXPECT_TRUE(summary.value("ok", false)) << summary.dump(2);
  EXPECT_EQ(summary.value("channels", 0u), swarm::dds::all_topics().size());
  for (const auto& t : swarm::dds::all_topics()) {
    if (!carries_search_traffic(t, variant)) continue;
    const auto& topic = summary["topics"][t.name];
    EXPECT_GT(topic.value("foxglove", 0), 0) << t.name;
    EXPECT_GT(topic.value("matched", 0), 0) << t.name;
  }
}

/// Starts the server (it prints its address), then runs the whole check against it.
void check_server(std::vector<std::string> server_argv, const TempDir& dir, EchoMonitors& echo,
                  const std::string& variant) {
  ChildProcess server(std::move(server_argv), {}, dir.file("server"));
  const int port = wait_for_port(server, std::chrono::seconds(30));
  ASSERT_GT(port, 0) << server.out() << server.err();
  expect_every_topic_delivered(check_with_foxglove_client(dir, echo, port, variant), variant);
  server.signal(SIGTERM);
  EXPECT_EQ(server.wait(std::chrono::seconds(15)), 0) << server.err();
}

}  // namespace

// The protocol end to end over a real socket: the Session of swarm_foxglove behind a minimal
// Boost.Beast server of this folder (test_foxglove_server).
// The search is the surrogate's on the flat's floor map, so Foxglove's own decoder also reads every
// foxglove::Grid of the belief and the map's, and checks their shapes.
TEST(FoxgloveClient, TestServerDecodesEveryTopicAsEchoPrintsIt) {
  TempDir dir;
  const int domain = test_domain();
  auto echo = start_echo_monitors(dir, domain, "surrogate");
  check_server({SWARM_FOXGLOVE_TEST_SERVER, "--domain", std::to_string(domain), "--port", "0"}, dir,
               echo, "surrogate");
}

#ifdef SWARM_HAVE_DASHBOARD
// The product: swarm-dashboard speaks Foxglove on its port beside the page.
TEST(FoxgloveClient, DashboardDecodesEveryTopicAsEchoPrintsIt) {
  TempDir dir;
  const int domain = test_domain();
  // A PSO search (inertia), so both kinds of belief are decoded by Foxglove's reader.
  auto echo = start_echo_monitors(dir, domain, "inertia");
  check_server({bin("swarm-dashboard"), "--domain", std::to_string(domain), "--port", "0"}, dir,
               echo, "inertia");
}
#endif

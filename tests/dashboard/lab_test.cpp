// The page across a lab: a secured run (the dashboard reads with the monitor role's certificate,
// the only one it is given) and a run split over two simulated hosts by a manifest (the page on
// host h0 shows the services and robots of both). Both in headless Chromium, like a person would
// look; the lab hosts are network namespaces of the test's own (root needed, as in tests/lab).
#include <gtest/gtest.h>

#include "dashboard/browser.hpp"
#include "dashboard/dashboard_client.hpp"
#include "dashboard/page_checks.hpp"
#include "lab/lab_support.hpp"

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

namespace {

/// The default search on a scaled clock: long enough to be watched from a browser.
nlohmann::json watchable_launch(const swarm::test::TempDir& dir) {
  auto launch = swarm::test::default_launch();
  launch["output_dir"] = dir.file("out");
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 30}};
  return launch;
}

std::size_t robot_count(const nlohmann::json& launch) {
  return launch["world"]["robots"]["count"].get<std::size_t>();
}

}  // namespace

TEST(DashboardLab, SecuredRunShowsOnThePageThroughTheMonitorCertificate) {
  swarm::test::TempDir dir;
  swarm::test::Chromium chromium(dir.path());
  const auto security = dir.file("security");
  swarm::test::run_or_throw(swarm::test::bin("swarm-security") + " init " + security +
                            " --days 30 > /dev/null");
  const auto launch = watchable_launch(dir);
  const auto file = dir.write("launch.json", launch.dump(2));
  const int port = swarm::test::free_port();
  const auto url = "http://127.0.0.1:" + std::to_string(port) + "/";
  const std::string run_id = "secured-page-" + std::to_string(getpid());
  ChildProcess run({swarm::test::bin("swarm-launch"), file, "--secure", security, "--dashboard",
                    std::to_string(port), "--run-id", run_id, "--json", dir.file("result.json"),
                    "--domain", std::to_string(swarm::test::test_domain())},
                   {}, dir.file("launch"));
  const auto watch = swarm::test::watch_page_until_exit(chromium, url, run, 240s);
  ASSERT_EQ(watch.exit_code, 0) << run.out() << run.err();
  EXPECT_NE(run.err().find("secured run: every participant with its role's certificate"),
            std::string::npos)
      << run.err();
  const auto result = nlohmann::json::parse(swarm::test::read_file(dir.file("result.json")));
  ASSERT_TRUE(result["gbest_dbm"].is_number()) << result.dump() << "\n" << run.err();
  std::printf("secured: %d DOM dumps; result Gbest %.2f dBm after %d iterations\n", watch.dumps,
              result["gbest_dbm"].get<double>(), result["iterations"].get<int>());
  swarm::test::expect_page_showed_the_run(watch, result, robot_count(launch));
  // It followed the run: with DDS Security on, a participant without one of the lab's certificates
  // discovers nothing (LabSecurity.SecuredSearchCompletesAndOutsidersSeeNothing).
  const auto log = swarm::test::read_file(dir.file("out") + "/" + run_id + "/logs/dashboard.log");
  EXPECT_NE(log.find("following it"), std::string::npos) << log;
}

TEST(DashboardLab, ManifestRunOverTwoHostsShowsEveryServiceOnHostZerosPage) {
  swarm::test::TempDir dir;
  swarm::test::LabNetwork net(2);
  const auto manifest = swarm::test::write_manifest(
      dir, net, {{"recorder", "optimizer", "planner"}, {"localization", "gateway", "rssi"}},
      {{"dds_profiles", std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-multicast.xml"}});
  const auto launch = watchable_launch(dir);
  dir.write("launch.json", launch.dump(2));  // the manifest's launch file, on a scaled clock
  const std::string run_id = "lab-page-" + std::to_string(getpid());
  const int domain = swarm::test::test_domain();
  const int port = swarm::test::free_port();
  auto h1 = swarm::test::start_lab_host(dir, net, manifest, 1, run_id, domain);
  auto h0 = swarm::test::start_lab_host(dir, net, manifest, 0, run_id, domain,
                                        {"--dashboard", std::to_string(port)});
  // The page is served inside host h0 (on its 127.0.0.1): the browser runs there too.
  swarm::test::Chromium chromium(dir.path(), net.in_host(0));
  const auto url = "http://127.0.0.1:" + std::to_string(port) + "/";
  const auto watch = swarm::test::watch_page_until_exit(chromium, url, *h0, 240s);
  ASSERT_EQ(watch.exit_code, 0) << h0->out() << h0->err();
  EXPECT_EQ(h1->wait(60s), 0) << h1->out() << h1->err();
  const auto result = nlohmann::json::parse(swarm::test::read_file(dir.file("result-h0.json")));
  std::printf("manifest: %d DOM dumps; result Gbest %.2f dBm after %d iterations\n", watch.dumps,
              result["gbest_dbm"].get<double>(), result["iterations"].get<int>());
  // Six healthy services on h0's page: three of them run on h1.
  swarm::test::expect_page_showed_the_run(watch, result, robot_count(launch));
}

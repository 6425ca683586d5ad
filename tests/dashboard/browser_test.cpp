// The page in a real browser (headless Chromium) during real runs: what a person sees there must
// be what the run did. SWARM_DASHBOARD_SCREENSHOT=FILE.png also saves a picture of the page
// mid-search (the README's docs/img/dashboard.png is made this way).
#include "dashboard/browser.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "dashboard/dashboard_client.hpp"
#include "dashboard/page_checks.hpp"
#include "system/system_support.hpp"

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

TEST(DashboardBrowser, ShowsTheRobotsTheirStatesSixHealthyServicesAndTheFinalGbest) {
  swarm::test::TempDir dir;
  swarm::test::Chromium chromium(dir.path());
  auto launch = swarm::test::default_launch();
  launch["output_dir"] = dir.file("out");
  // A 12-robot search on a scaled clock: long enough to watch it from a browser.
  launch["world"]["robots"]["count"] = 12;
  const auto file = dir.write("launch.json", launch.dump(2));
  const int port = swarm::test::free_port();
  const auto url = "http://127.0.0.1:" + std::to_string(port) + "/";
  ChildProcess run(
      {swarm::test::bin("swarm-launch"), file, "--dashboard", std::to_string(port), "--json",
       dir.file("result.json"), "--domain", std::to_string(swarm::test::test_domain())},
      {}, dir.file("launch"));
  const char* screenshot = std::getenv("SWARM_DASHBOARD_SCREENSHOT");
  bool shot = false;
  const auto watch =
      swarm::test::watch_page_until_exit(chromium, url, run, 240s, [&](const std::string& dom) {
        const auto iteration = swarm::test::text_of(dom, "iteration");
        if (screenshot && !shot && !iteration.empty() && iteration != "–" &&
            std::stoi(iteration) >= 6) {
          shot = chromium.screenshot(url, screenshot, 1440, 1660, 1500);
        }
      });
  ASSERT_EQ(watch.exit_code, 0) << run.err();
  EXPECT_NE(run.out().find("dashboard:        " + url), std::string::npos) << run.out();
  const auto result = nlohmann::json::parse(swarm::test::read_file(dir.file("result.json")));
  std::printf("%d DOM dumps during the run; result Gbest %.2f dBm after %d iterations\n",
              watch.dumps, result["gbest_dbm"].get<double>(), result["iterations"].get<int>());
  swarm::test::expect_page_showed_the_run(watch, result, 12);
  // Simulated sensing: the page tells what the true field says at the search's estimate.
  const auto truth = swarm::test::text_of(watch.last_live, "truth");
  EXPECT_NE(truth.find(" dBm at ("), std::string::npos) << truth;
  EXPECT_NE(truth.find("max -28.00 dBm"), std::string::npos) << truth;
  if (screenshot) {
    EXPECT_TRUE(shot) << "no screenshot taken";
  }
}

TEST(DashboardBrowser, MarksAKilledServiceWithinThreeSeconds) {
  swarm::test::TempDir dir;
  swarm::test::Chromium chromium(dir.path());
  const int domain = swarm::test::test_domain();
  const int port = swarm::test::free_port();
  const auto url = "http://127.0.0.1:" + std::to_string(port) + "/";
  ChildProcess dashboard({swarm::test::bin("swarm-dashboard"), "--port", std::to_string(port),
                          "--domain", std::to_string(domain)},
                         {}, dir.file("dashboard"));
  auto service = [&](const std::string& name) {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{swarm::test::bin("swarm-" + name), "--domain",
                                 std::to_string(domain), "--run-id", "kill-test"},
        std::vector<std::string>{}, dir.file(name));
  };
  auto localization = service("localization");
  auto rssi = service("rssi");
  auto state_of = [](const std::string& dom,
                     const std::string& name) -> std::map<std::string, std::string> {
    for (auto& s : swarm::test::rows(dom, "service")) {
      if (s["service"] == name) return s;
    }
    return {};
  };
  // Both healthy on the page first.
  bool both = false;
  for (int i = 0; i < 20 && !both; ++i) {
    const auto dom = chromium.dump_dom(url, 1000);
    both = state_of(dom, "rssi")["stale"] == "false" &&
           state_of(dom, "localization")["stale"] == "false";
  }
  ASSERT_TRUE(both) << "the services never showed healthy";

  rssi->signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  rssi->wait(5s);
  // Health comes once a second and is stale after 2 s: the page must show it by 3 s.
  std::this_thread::sleep_until(killed + 2200ms);
  const auto started = std::chrono::steady_clock::now();
  const auto dom = chromium.dump_dom(url, 300);
  const double start_s = std::chrono::duration<double>(started - killed).count();
  auto dead = state_of(dom, "rssi");
  std::printf("page loaded %.2f s after the kill: rssi stale=%s, localization stale=%s\n", start_s,
              dead["stale"].c_str(), state_of(dom, "localization")["stale"].c_str());
  EXPECT_LT(start_s, 3.0);
  EXPECT_EQ(dead["stale"], "true");
  EXPECT_EQ(state_of(dom, "localization")["stale"], "false");
}

namespace {

/// A dashboard on this test's domain, its page loaded once, and a recording played on that domain
/// at 20 x (swarm-recorder replay) until its end.
struct ReplayedOnADashboard {
  std::string url;
  std::unique_ptr<ChildProcess> dashboard;
  bool replayed = false;
  std::string why;
  ReplayedOnADashboard(swarm::test::TempDir& dir, swarm::test::Chromium& chromium,
                       const std::string& recording) {
    const int domain = swarm::test::test_domain();
    const int port = swarm::test::free_port();
    url = "http://127.0.0.1:" + std::to_string(port) + "/";
    dashboard = std::make_unique<ChildProcess>(
        std::vector<std::string>{swarm::test::bin("swarm-dashboard"), "--port",
                                 std::to_string(port), "--domain", std::to_string(domain)},
        std::vector<std::string>{}, dir.file("dashboard"));
    if (chromium.dump_dom(url, 500).empty()) {
      why = "the page did not load: " + dashboard->err();
      return;
    }
    ChildProcess replay({swarm::test::bin("swarm-recorder"), "replay", recording, "--domain",
                         std::to_string(domain), "--speed", "20",
                         // on a busy host discovery can take longer than the default wait
                         "--wait-for-subscribers", "60"},
                        {}, dir.file("replay"));
    replayed = replay.wait(120s) == 0;
    if (!replayed) why = "replay failed: " + replay.err();
  }
};

}  // namespace

// The page also shows a recorded run played back: swarm-recorder replay puts the recording on a
// bus, the dashboard reads it like a live one, and the page ends with the recorded result.
TEST(DashboardBrowser, ShowsARecordingReplayedOnTheBusWithItsResult) {
  swarm::test::TempDir dir;
  const auto recorded = swarm::test::run_launch(dir, swarm::test::default_launch(), 95);
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  swarm::test::Chromium chromium(dir.path());
  ReplayedOnADashboard page(dir, chromium, recorded.result["recording"].get<std::string>());
  ASSERT_TRUE(page.replayed) << page.why;
  const auto& url = page.url;
  const auto dom = chromium.dump_dom(url, 1500);
  EXPECT_NE(swarm::test::text_of(dom, "run").find(recorded.result["run_id"].get<std::string>()),
            std::string::npos)
      << swarm::test::text_of(dom, "run");
  EXPECT_NE(swarm::test::text_of(dom, "termination").find("stalled"), std::string::npos)
      << swarm::test::text_of(dom, "termination");
  EXPECT_EQ(swarm::test::text_of(dom, "iteration"),
            std::to_string(recorded.result["iterations"].get<int>()));
  const auto shown = swarm::test::attribute(dom, "gbest", "data-dbm");
  ASSERT_FALSE(shown.empty());
  EXPECT_NEAR(std::stod(shown), recorded.result["gbest_dbm"].get<double>(), 0.006);
  const auto robots = swarm::test::rows(dom, "robot");
  ASSERT_EQ(robots.size(), 5u);
  for (const auto& r : robots) EXPECT_EQ(r.at("state"), "ROBOT_ARRIVED") << r.at("robot");
}

// What the surrogate believed, recorded and played back: the page draws the belief's mean and its
// uncertainty as the arena's background (?layer=), of the recorded run's last iteration.
TEST(DashboardBrowser, DrawsTheSurrogatesBeliefFromAReplayedRecording) {
  swarm::test::TempDir dir;
  auto launch = swarm::test::default_launch();
  swarm::test::service(launch, "optimizer")["config"]["pso"] = {{"variant", "surrogate"},
                                                                {"v_max", 500}};
  const auto recorded = swarm::test::run_launch(dir, launch, 96);
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  swarm::test::Chromium chromium(dir.path());
  ReplayedOnADashboard page(dir, chromium, recorded.result["recording"].get<std::string>());
  ASSERT_TRUE(page.replayed) << page.why;
  const auto& url = page.url;
  const std::string last = "iteration " + std::to_string(recorded.result["iterations"].get<int>());
  const auto mean = chromium.dump_dom(url + "?layer=mean", 1500);
  const auto note = swarm::test::text_of(mean, "arena-note");
  EXPECT_EQ(note.rfind("belief mean ", 0), 0u) << note;
  EXPECT_NE(note.find(last), std::string::npos) << note;
  const auto drawn = swarm::test::attribute(mean, "arena", "data-drawn");
  EXPECT_TRUE(std::regex_match(drawn, std::regex(R"(mean \d+x\d+)"))) << drawn;
  const auto sd = chromium.dump_dom(url + "?layer=sd", 1500);
  EXPECT_EQ(swarm::test::text_of(sd, "arena-note").rfind("belief uncertainty 0 ", 0), 0u)
      << swarm::test::text_of(sd, "arena-note");
  EXPECT_EQ(swarm::test::attribute(sd, "arena", "data-drawn").rfind("sd ", 0), 0u);
  const auto truth = chromium.dump_dom(url, 1500);
  EXPECT_EQ(swarm::test::attribute(truth, "arena", "data-drawn"), "truth");
}

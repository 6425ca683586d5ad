// Text stays text: hostile strings (markup, script, javascript: URLs, invalid UTF-8, strings at
// their IDL bound, a megabyte in the unbounded ones) in the string fields of every topic type the
// page reads (health, robot status, run configuration, swarm state, poses, RSSI, plans, belief,
// replay status), published while the page watches and a sim search runs on the same domain. The
// DOM headless Chromium ends with holds no element the page did not create itself, the hostile
// text is there as text, the title is the page's own, and the page kept updating.
#include <gtest/gtest.h>

#include <atomic>
#include <regex>
#include <thread>

#include "dashboard/browser.hpp"
#include "dashboard/dashboard_client.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/msg/types.hpp"
#include "system/system_support.hpp"

namespace {

using namespace std::chrono_literals;

const std::string kImg = "<img src=x onerror=\"document.title='pwned'\">";
const std::string kScript = "<script>document.title='pwned'</script>";
const std::string kLink = "<a href=\"javascript:document.title='pwned'\">x</a>";
const std::string kBadUtf8 = "\xff\xfe\xc3<b>bold</b>";

/// `text` repeated up to exactly `bound` bytes (a string at its IDL bound).
std::string at_bound(const std::string& text, std::size_t bound) {
  std::string out;
  while (out.size() < bound) out += text;
  return out.substr(0, bound);
}

TEST(DashboardBrowser, HostileStringsFromTheBusStayTextAndThePageKeepsUpdating) {
  swarm::test::TempDir dir;
  swarm::test::Chromium chromium(dir.path());
  const int domain = swarm::test::test_domain();
  swarm::test::DashboardProcess dashboard(domain, dir.file("dashboard"));
  // A sim search on the same domain the whole time (its own run id): its traffic beside the
  // hostile one, and it must end as any search does.
  auto launch = swarm::test::default_launch();
  launch["output_dir"] = dir.file("out");
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 50}};
  const auto launch_file = dir.write("launch.json", launch.dump(2));
  swarm::test::ChildProcess search({swarm::test::bin("swarm-launch"), launch_file, "--json",
                                    dir.file("result.json"), "--domain", std::to_string(domain)},
                                   {}, dir.file("launch"));
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "hostile";
  swarm::dds::Participant participant(po);
  swarm::dds::Writer<swarm::msg::ServiceHealth> health(participant, swarm::dds::topics::kHealth);
  swarm::dds::Writer<swarm::msg::RobotStatus> status(participant, swarm::dds::topics::kRobotStatus);
  swarm::dds::Writer<swarm::msg::RunConfig> config(participant, swarm::dds::topics::kRunConfig);
  swarm::dds::Writer<swarm::msg::SwarmState> state(participant, swarm::dds::topics::kSwarmState);
  swarm::dds::Writer<swarm::msg::RobotPose> pose(participant, swarm::dds::topics::kPoses);
  swarm::dds::Writer<swarm::msg::RssiSample> rssi(participant, swarm::dds::topics::kRssi);
  swarm::dds::Writer<swarm::msg::IterationPlan> plan(participant, swarm::dds::topics::kPlans);
  swarm::dds::Writer<swarm::msg::Belief> belief(participant, swarm::dds::topics::kBelief);
  swarm::dds::Writer<swarm::msg::ReplayStatus> replay(participant,
                                                      swarm::dds::topics::kReplayStatus);
  // The unbounded strings at a megabyte of markup.
  const std::string megabyte = at_bound(kScript + kImg + kLink, 1 << 20);
  const std::string run_id = "<b>run</b>" + kImg.substr(0, 40);

  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    for (std::uint32_t i = 0; !stop; ++i) {
      const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count();
      swarm::msg::RunConfig rc;
      rc.header().stamp_ns(now);
      rc.header().run_id(run_id);
      rc.software_version(kImg);
      rc.host(kScript.substr(0, 64));
      rc.config_json("{\"resolved_world\": \"" + kImg + "\", \"name\": " + kLink + "}" + megabyte);
      config.write(rc);
      swarm::msg::ServiceHealth h;
      h.header().stamp_ns(now);
      h.header().run_id(run_id);
      h.service(kImg.substr(0, 64));
      h.backend("<i>b</i>" + kBadUtf8.substr(0, 8));
      h.host(kLink.substr(0, 64));
      h.level(swarm::msg::HEALTH_OK);
      h.message(at_bound(kScript + kLink + kBadUtf8, 256));
      health.write(h);
      swarm::msg::RobotStatus s;
      s.header().stamp_ns(now);
      s.header().run_id(run_id);
      s.robot_id(1);
      s.iteration(i);
      s.state(swarm::msg::ROBOT_MOVING);
      s.backend("<svg onload=x>");
      s.detail(at_bound(kImg + kBadUtf8, 256));
      status.write(s);
      swarm::msg::SwarmState st;
      st.header().stamp_ns(now);
      st.header().run_id(run_id);
      st.iteration(i);
      st.variant("<svg onload=alert(1)>");
      st.topology(kLink.substr(0, 32));
      st.parameters_json(kImg + kScript);
      st.termination_detail(at_bound(kLink + kBadUtf8, 256));
      st.engine_state_json(megabyte);
      state.write(st);
      swarm::msg::RobotPose p;
      p.header().stamp_ns(now);
      p.header().run_id(run_id);
      p.robot_id(1);
      p.x_mm(1000 + i);
      p.source(at_bound(kImg, 16));
      pose.write(p);
      swarm::msg::RssiSample r;
      r.header().stamp_ns(now);
      r.header().run_id(run_id);
      r.robot_id(1);
      r.iteration(i);
      r.rssi_dbm(-40);
      r.source(at_bound(kBadUtf8 + kScript, 16));
      rssi.write(r);
      swarm::msg::IterationPlan ip;
      ip.header().stamp_ns(now);
      ip.header().run_id(run_id);
      ip.iteration(i);
      swarm::msg::RobotPlan rp;
      rp.robot_id(1);
      rp.reason(at_bound(kScript + kLink, 256));
      ip.plans().push_back(rp);
      plan.write(ip);
      swarm::msg::Belief b;
      b.header().stamp_ns(now);
      b.header().run_id(run_id);
      b.iteration(i);
      b.variant(at_bound(kImg, 32));
      belief.write(b);
      swarm::msg::ReplayStatus rs;
      rs.header().stamp_ns(now);
      rs.header().run_id(run_id);
      rs.recording(at_bound(kImg + kScript, 256));
      rs.time_base("<b>t</b>" + kBadUtf8.substr(0, 8));
      rs.iterations(3);
      replay.write(rs);
      std::this_thread::sleep_for(100ms);
    }
  });
  // The page keeps updating: two looks, the later one at a later iteration of the hostile state.
  const std::regex iteration(R"(<dd id="iteration">(\d+)</dd>)");
  const auto look = [&](std::string& dom) {
    dom = chromium.dump_dom(dashboard.url(), 1500);
    std::smatch m;
    const bool shown = dom.find("&lt;img src=x") != std::string::npos;
    return shown && std::regex_search(dom, m, iteration) ? std::stoi(m[1]) : -1;
  };
  std::string dom, later;
  int first = -1;
  for (int attempt = 0; attempt < 20 && first < 0; ++attempt) first = look(dom);
  std::this_thread::sleep_for(1s);
  const int second = look(later);
  stop = true;
  publisher.join();
  ASSERT_GE(first, 0) << dom;
  EXPECT_GT(second, first) << later;
  // Shown, as text.
  EXPECT_NE(dom.find("&lt;img src=x onerror="), std::string::npos);
  EXPECT_NE(dom.find("&lt;script&gt;document.title"), std::string::npos);
  EXPECT_NE(dom.find("&lt;svg onload=alert(1)&gt;"), std::string::npos);
  EXPECT_NE(dom.find("&lt;b&gt;t&lt;/b&gt;"), std::string::npos);  // the replay bar's time base
  // No element of the bus's. In the dumped DOM a '<' of a text node is "&lt;", so every '<' left
  // opens an element: none with an event handler or a javascript: URL, none the page never makes.
  // Attribute values (data-key holds a service's name) are blanked first: their quotes are
  // "&quot;" in the dump, so ="..." is exactly one value.
  const auto tags = std::regex_replace(later, std::regex("=\"[^\"]*\""), "=\"\"");
  const auto count = [&](const std::string& pattern) {
    const std::regex re(pattern);
    return std::distance(std::sregex_iterator(tags.begin(), tags.end(), re),
                         std::sregex_iterator());
  };
  EXPECT_EQ(count(R"(<[a-zA-Z][^>]*\son[a-z]+\s*=)"), 0) << later;
  EXPECT_FALSE(std::regex_search(later, std::regex(R"(<a\s[^>]*href="javascript:)"))) << later;
  EXPECT_EQ(count("<img"), 0) << later;
  EXPECT_EQ(count("<b>"), 0) << later;
  EXPECT_EQ(count("<i>"), 0) << later;  // the legend's <i> all have a class
  EXPECT_EQ(count("<a "), 1) << later;  // the footer's link
  dom = later;
  EXPECT_EQ(count("<script"), 1) << later;  // the page's own
  EXPECT_NE(dom.find("<title>swarm-dashboard</title>"), std::string::npos);
  EXPECT_TRUE(dashboard.process().running()) << dashboard.process().err();
  ASSERT_EQ(search.wait(std::chrono::seconds(240)), 0) << search.err();
  const auto result = nlohmann::json::parse(swarm::test::read_file(dir.file("result.json")));
  EXPECT_TRUE(result["completed"].get<bool>()) << result.dump();
}

}  // namespace

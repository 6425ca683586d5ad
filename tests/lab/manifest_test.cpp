// Lab manifests: which host runs which service; one host's part; bad manifests refused with the
// manifest's name, the field and the value.
#include "swarm/launch/manifest.hpp"

#include <gtest/gtest.h>

#include "support/process.hpp"
#include "support/test_domain.hpp"
#include "swarm/core/error.hpp"
#include "swarm/launch/lab_run.hpp"

namespace {

using namespace swarm::test;
using swarm::launch::load_manifest;

struct ManifestFiles {
  TempDir dir;
  ManifestFiles() {
    dir.write("launch.json", read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json"));
  }
  nlohmann::json good() const {
    return {{"name", "lab3"},
            {"launch", "launch.json"},
            {"dds_profiles", std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-multicast.xml"},
            {"hosts",
             {{"pc1",
               {{"address", "192.168.10.1"}, {"services", {"recorder", "optimizer", "planner"}}}},
              {"pc2", {{"address", "192.168.10.2"}, {"services", {"localization", "gateway"}}}},
              {"pc3", {{"address", "192.168.10.3"}, {"services", {"rssi"}}}}}}};
  }
  std::string write(const nlohmann::json& m) const { return dir.write("manifest.json", m.dump(2)); }
};

std::string error_of(const std::string& file, const std::string& host = "") {
  try {
    const auto m = load_manifest(file, {});
    swarm::launch::RunOptions base;
    base.run_id = "given";
    if (!host.empty()) swarm::launch::lab_setup(m, host, base);
  } catch (const swarm::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Manifest, EachHostGetsItsServicesAndKnowsTheOthers) {
  ManifestFiles f;
  const auto m = load_manifest(f.write(f.good()), {});
  ASSERT_EQ(m.hosts.size(), 3u);
  const auto pc2 = swarm::launch::host_part(m, "pc2");
  ASSERT_EQ(pc2.launch.services.size(), 2u);
  EXPECT_EQ(pc2.launch.services[0].role, "localization");
  EXPECT_EQ(pc2.launch.services[1].role, "gateway");
  EXPECT_EQ(pc2.remote_roles,
            (std::vector<std::string>{"recorder", "rssi", "planner", "optimizer"}));
  EXPECT_FALSE(pc2.runs_discovery_server);
  // The world stays the whole run's: every host simulates the same field and robots.
  EXPECT_EQ(pc2.launch.world.robots.size(), m.launch.world.robots.size());

  swarm::launch::RunOptions base;
  base.run_id = "lab3-0612";
  const auto setup = swarm::launch::lab_setup(m, "pc1", base);
  EXPECT_EQ(setup.options.run_id, "lab3-0612");
  // pc1 runs the optimizer, pc2 the gateway: the optimizer still times the plan at its speed.
  const auto* optimizer = setup.launch.find("optimizer");
  ASSERT_NE(optimizer, nullptr);
  EXPECT_EQ(swarm::launch::service_config(setup.launch, *optimizer, "lab3-0612", 0)
                .value("robot_speed_mm_s", 0.0),
            200.0);
  // Every host's launcher reads the swarm state: the optimizer waits for all three (and the
  // recorder).
  EXPECT_EQ(setup.options.launchers, 3);
  EXPECT_TRUE(setup.options.helpers.empty());
  ASSERT_EQ(setup.env.size(), 1u);
  EXPECT_EQ(setup.env[0].first, "FASTRTPS_DEFAULT_PROFILES_FILE");
  EXPECT_NE(setup.env[0].second.find("lab-multicast.xml"), std::string::npos);
}

TEST(Manifest, TheExampleLabManifestLoads) {
  const auto m = load_manifest(std::string(SWARM_SOURCE_DIR) + "/deploy/lab/three-hosts.json", {});
  ASSERT_EQ(m.hosts.size(), 3u);
  EXPECT_EQ(m.find_host("pc3")->services, (std::vector<std::string>{"rssi"}));
  EXPECT_EQ(m.dds_profiles.filename(), "lab-multicast.xml");
  EXPECT_FALSE(m.discovery_server_host.has_value());
}

TEST(Manifest, DiscoveryServerHostRunsTheServerAndEveryHostIsItsClient) {
  ManifestFiles f;
  auto j = f.good();
  j["dds_profiles"] = std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-discovery-server.xml";
  j["discovery_server"] = {{"host", "pc2"}, {"port", 11900}};
  const auto m = load_manifest(f.write(j), {});
  EXPECT_EQ(m.discovery_server_locator(), "192.168.10.2:11900");
  swarm::launch::RunOptions base;
  base.run_id = "given";
  const auto pc2 = swarm::launch::lab_setup(m, "pc2", base);
  EXPECT_EQ(pc2.options.run_id, "given");
  ASSERT_EQ(pc2.options.helpers.size(), 1u);
  EXPECT_EQ(pc2.options.helpers[0].program.filename(), "fast-discovery-server");
  EXPECT_EQ(pc2.options.helpers[0].args,
            (std::vector<std::string>{"-i", "0", "-l", "192.168.10.2", "-p", "11900"}));
  const auto pc3 = swarm::launch::lab_setup(m, "pc3", base);
  EXPECT_TRUE(pc3.options.helpers.empty());
  bool client = false;
  for (const auto& [k, v] : pc3.env)
    client = client || (k == "ROS_DISCOVERY_SERVER" && v == "192.168.10.2:11900");
  EXPECT_TRUE(client);
}

TEST(Manifest, BadManifestsNameTheFileFieldAndValue) {
  ManifestFiles f;
  auto unknown_service = f.good();
  unknown_service["hosts"]["pc3"]["services"] = {"rssi", "vicon"};
  auto e = error_of(f.write(unknown_service));
  EXPECT_NE(e.find("manifest.json"), std::string::npos) << e;
  EXPECT_NE(e.find("hosts.pc3.services[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("vicon"), std::string::npos) << e;

  auto twice = f.good();
  twice["hosts"]["pc3"]["services"] = {"rssi", "gateway"};
  e = error_of(f.write(twice));
  EXPECT_NE(e.find("already on host pc2"), std::string::npos) << e;

  auto missing = f.good();
  missing["hosts"]["pc3"]["services"] = nlohmann::json::array();
  e = error_of(f.write(missing));
  EXPECT_NE(e.find("no host runs rssi"), std::string::npos) << e;

  auto address = f.good();
  address["hosts"]["pc3"]["address"] = "pc3.lab";
  e = error_of(f.write(address));
  EXPECT_NE(e.find("hosts.pc3.address"), std::string::npos) << e;

  auto ds_host = f.good();
  ds_host["discovery_server"] = {{"host", "pc9"}};
  e = error_of(f.write(ds_host));
  EXPECT_NE(e.find("discovery_server.host"), std::string::npos) << e;

  auto ds_missing = f.good();
  ds_missing["dds_profiles"] =
      std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-discovery-server.xml";
  e = error_of(f.write(ds_missing), "pc1");
  EXPECT_NE(e.find("discovery_server"), std::string::npos) << e;
  EXPECT_NE(e.find("fall back to multicast"), std::string::npos) << e;

  e = error_of(f.write(f.good()), "pc7");
  EXPECT_NE(e.find("manifest.json"), std::string::npos) << e;
  EXPECT_NE(e.find("pc7"), std::string::npos) << e;
  EXPECT_NE(e.find("pc1, pc2, pc3"), std::string::npos) << e;
}

// Hosts start on their own: without one id given to all, they cannot agree on a fresh one, and a
// default of the manifest and the seed would repeat from one run to the next.
TEST(Manifest, SeveralHostsNeedTheRunIdAndOneHostAloneMakesAFreshOne) {
  ManifestFiles f;
  const auto m = load_manifest(f.write(f.good()), {});
  try {
    swarm::launch::lab_setup(m, "pc1", {});
    ADD_FAILURE() << "a lab run of three hosts started without a run id";
  } catch (const swarm::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--run-id"), std::string::npos) << what;
    EXPECT_NE(what.find("manifest.json"), std::string::npos) << what;
  }
  auto one = f.good();
  one["hosts"] = {
      {"pc1",
       {{"address", "127.0.0.1"},
        {"services", {"recorder", "optimizer", "planner", "localization", "gateway", "rssi"}}}}};
  const auto alone = load_manifest(f.write(one), {});
  const auto a = swarm::launch::lab_setup(alone, "pc1", {}).options.run_id;
  const auto b = swarm::launch::lab_setup(alone, "pc1", {}).options.run_id;
  EXPECT_NE(a, b);
  EXPECT_NE(a.find("lab3-s1"), std::string::npos) << a;
}

TEST(Manifest, LauncherRefusesAnUnknownHostWithOneLineAndExitTwo) {
  ManifestFiles f;
  const auto file = f.write(f.good());
  ChildProcess p({bin("swarm-launch"), "--manifest", file, "--host", "pc7", "--domain",
                  std::to_string(swarm::test::test_domain())},
                 {}, f.dir.file("launch"));
  EXPECT_EQ(p.wait(std::chrono::seconds(30)), 2);
  const auto err = p.err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("swarm-launch: error: ", 0), 0u) << err;
  EXPECT_NE(err.find("manifest.json"), std::string::npos) << err;
  EXPECT_NE(err.find("pc7"), std::string::npos) << err;
  // Nothing was started: no run folder.
  EXPECT_FALSE(std::filesystem::exists(f.dir.file("out")));
}

TEST(Manifest, SecurityMustBeMadeOverTheManifestsProfileAndNotWithADiscoveryServer) {
  ManifestFiles f;
  const auto security = f.dir.file("security");
  ASSERT_EQ(
      std::system((bin("swarm-security") + " init " + security + " --days 2 > /dev/null").c_str()),
      0);
  // Made over loopback.xml (the default), but the manifest runs on lab-multicast.xml.
  const auto m = load_manifest(f.write(f.good()), {});
  std::string e;
  try {
    swarm::launch::check_secure_manifest(m, security);
  } catch (const swarm::InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("profiles/launch.xml"), std::string::npos) << e;
  EXPECT_NE(e.find("loopback.xml"), std::string::npos) << e;
  EXPECT_NE(e.find("lab-multicast.xml"), std::string::npos) << e;
  // Made over the manifest's profile: accepted.
  ASSERT_EQ(std::system((bin("swarm-security") + " profiles " + security + " --base " +
                         SWARM_SOURCE_DIR + "/deploy/dds/lab-multicast.xml")
                            .c_str()),
            0);
  EXPECT_NO_THROW(swarm::launch::check_secure_manifest(m, security));
  auto ds = f.good();
  ds["dds_profiles"] = std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-discovery-server.xml";
  ds["discovery_server"] = {{"host", "pc1"}};
  const auto with_server = load_manifest(f.write(ds), {});
  e.clear();
  try {
    swarm::launch::check_secure_manifest(with_server, security);
  } catch (const swarm::InputError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("not supported"), std::string::npos) << e;
}

TEST(Manifest, LabProfilesKeepTheLoopbackQosFamilies) {
  // The lab profiles differ from loopback.xml in transports and discovery only.
  const auto qos_of = [](const std::string& name) {
    const auto text = read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/dds/" + name);
    const auto at = text.find("<data_writer profile_name=\"sensor_writer\">");
    return at == std::string::npos ? std::string() : text.substr(at);
  };
  const auto loopback = qos_of("loopback.xml");
  ASSERT_FALSE(loopback.empty());
  EXPECT_EQ(qos_of("lab-multicast.xml"), loopback);
  EXPECT_EQ(qos_of("lab-discovery-server.xml"), loopback);
}

}  // namespace

// A participant asked to be secure comes up secured or its program exits 2 with one line naming
// the profile and Fast DDS's error: a profile that clashes with the default profiles file, one
// whose security does not start, one that asks for no security in a secured run, a broken one.
// The launcher checks every role's profile before it starts anything. And --domain with
// --manifest is the run's domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/process.hpp"
#include "support/test_domain.hpp"
#include "system/system_support.hpp"

namespace {

using namespace swarm::test;

std::string source(const std::string& path) { return std::string(SWARM_SOURCE_DIR) + "/" + path; }

/// A swarm-security folder whose profiles are made over `base`.
std::string make_security(const TempDir& dir, const std::string& base) {
  const auto out = dir.file("security");
  EXPECT_EQ(std::system((bin("swarm-security") + " init " + out + " --days 2 --base " + base +
                         " > /dev/null")
                            .c_str()),
            0);
  return out;
}

struct Outcome {
  int code;
  std::string err;
};

/// swarm-launch's own check of one profile (what it runs per role before a secured run starts).
Outcome check_profile(const TempDir& dir, const std::string& profile,
                      const std::vector<std::string>& env = {}) {
  ChildProcess p({bin("swarm-launch"), "--check-dds-profile", profile, "--domain",
                  std::to_string(test_domain())},
                 env, dir.file("check"));
  return {p.wait(std::chrono::seconds(30)), p.err()};
}

/// The last line of `text` (the error line after whatever Fast DDS logged before it).
std::string last_line(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const auto at = text.rfind('\n');
  return at == std::string::npos ? text : text.substr(at + 1);
}

std::string without_security(const std::string& profile_text) {
  return std::regex_replace(profile_text,
                            std::regex("<propertiesPolicy>[\\s\\S]*</propertiesPolicy>"), "");
}

TEST(FailClosed, AGoodSecureProfileMakesASecuredParticipant) {
  TempDir dir;
  const auto security = make_security(dir, source("deploy/dds/loopback.xml"));
  const auto r = check_profile(dir, security + "/profiles/planner.xml");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(FailClosed, AProfileThatClashesWithTheDefaultProfilesFileExitsTwoNamingBoth) {
  // The manifest path's old fault: the lab profile as the default profiles file, then the role's
  // secure profile made over it (same transport id, same participant profile name).
  TempDir dir;
  const auto base = source("deploy/dds/lab-multicast.xml");
  const auto security = make_security(dir, base);
  const auto profile = security + "/profiles/gateway.xml";
  const auto r = check_profile(dir, profile, {"FASTRTPS_DEFAULT_PROFILES_FILE=" + base});
  EXPECT_EQ(r.code, 2) << r.err;
  const auto line = last_line(r.err);
  EXPECT_EQ(line.rfind("swarm-launch: error: " + profile + ": secured participant refused", 0), 0u)
      << line;
  EXPECT_NE(line.find("swarm_udp_lab"), std::string::npos) << line;  // Fast DDS's own words
  EXPECT_NE(line.find("FASTRTPS_DEFAULT_PROFILES_FILE=" + base), std::string::npos) << line;
}

TEST(FailClosed, AProfileWithoutSecurityInASecuredRunExitsTwo) {
  TempDir dir;
  const auto security = make_security(dir, source("deploy/dds/loopback.xml"));
  const auto plain =
      dir.write("plain.xml", without_security(read_file(security + "/profiles/rssi.xml")));
  ASSERT_EQ(read_file(plain).find("dds.sec."), std::string::npos);
  // Unsecured it is a fine profile; the launcher's check (secure by definition) refuses it, and
  // so does any program started with $SWARM_SECURE=1 (what a secured run gives its services).
  const auto r = check_profile(dir, plain);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(last_line(r.err).find("came up without dds.sec.auth.plugin, dds.sec.access.plugin, "
                                  "dds.sec.crypto.plugin"),
            std::string::npos)
      << r.err;
  ChildProcess rssi({bin("swarm-rssi"), "--domain", std::to_string(test_domain()), "--dds-profiles",
                     plain, "--duration", "5"},
                    {"SWARM_SECURE=1"}, dir.file("rssi"));
  EXPECT_EQ(rssi.wait(std::chrono::seconds(30)), 2) << rssi.err();
  EXPECT_NE(last_line(rssi.err()).find(plain + ": swarm_participant: secured participant refused"),
            std::string::npos)
      << rssi.err();
}

TEST(FailClosed, ASecurityThatDoesNotStartExitsTwoNamingTheProfile) {
  TempDir dir;
  const auto security = make_security(dir, source("deploy/dds/loopback.xml"));
  std::filesystem::remove(security + "/keys/optimizer.key");
  const auto profile = security + "/profiles/optimizer.xml";
  const auto r = check_profile(dir, profile);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(last_line(r.err).find(
                profile + ": swarm_participant: secured participant refused: Fast DDS could not "
                          "start its security"),
            std::string::npos)
      << r.err;
}

TEST(FailClosed, ASecuredLaunchWithABrokenRoleProfileExitsTwoBeforeAnythingStarts) {
  TempDir dir;
  const auto security = make_security(dir, source("deploy/dds/loopback.xml"));
  // The planner's profile loses its security; the certificates and policies stay valid, so the
  // certificate check passes and only the participant check can catch it.
  const auto planner = security + "/profiles/planner.xml";
  const auto text = without_security(read_file(planner));
  std::ofstream(planner) << text;
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  const auto file = dir.write("launch.json", launch.dump(2));
  ChildProcess p(
      {bin("swarm-launch"), file, "--secure", security, "--domain", std::to_string(test_domain())},
      {}, dir.file("launch"));
  EXPECT_EQ(p.wait(std::chrono::seconds(60)), 2) << p.err();
  const auto line = last_line(p.err());
  EXPECT_EQ(
      line.rfind("swarm-launch: error: secured run refused: swarm-launch: error: " + planner, 0),
      0u)
      << p.err();
  EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << "a run folder: something started";
}

TEST(FailClosed, DomainWithAManifestIsTheRunsDomain) {
  TempDir dir;
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  dir.write("launch.json", launch.dump(2));
  const nlohmann::json manifest = {
      {"name", "one"},
      {"launch", "launch.json"},
      {"hosts", {{"pc1", {{"address", "127.0.0.1"}, {"services", run_roles()}}}}}};
  const auto file = dir.write("manifest.json", manifest.dump(2));
  const int domain = 100 + test_domain();  // away from the other tests' domains
  ChildProcess p({bin("swarm-launch"), "--manifest", file, "--host", "pc1", "--domain",
                  std::to_string(domain), "--json", dir.file("result.json")},
                 {}, dir.file("launch"));
  ASSERT_EQ(p.wait(std::chrono::seconds(120)), 0) << p.err();
  EXPECT_NE(p.err().find("started on domain " + std::to_string(domain)), std::string::npos)
      << p.err();
  // Every service was given it too.
  const auto result = nlohmann::json::parse(read_file(dir.file("result.json")));
  const auto run_dir = dir.file("out") + "/" + result["run_id"].get<std::string>();
  EXPECT_NE(
      read_file(run_dir + "/config/optimizer.json").find("\"domain\": " + std::to_string(domain)),
      std::string::npos);
}

}  // namespace

// DDS Security (swarm-security): a secured search completes; a participant without a certificate
// discovers nothing of it; a monitor-role participant may not write plans; a capture of the secured
// run shows none of its payload; bad certificates and policies stop the launcher before anything
// runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "lab/capture.hpp"
#include "lab/lab_support.hpp"

namespace {

using namespace swarm::test;

/// A lab security folder made by swarm-security (once per test: keys are cheap).
std::string make_security(const TempDir& dir, const std::string& name = "security",
                          const std::string& base = "") {
  const auto out = dir.file(name);
  std::string cmd = bin("swarm-security") + " init " + out + " --days 30";
  if (!base.empty()) cmd += " --base " + base;
  run_or_throw(cmd + " > /dev/null");
  return out;
}

TEST(LabSecurity, SecuredSearchCompletesAndOutsidersSeeNothing) {
  TempDir dir;
  LabNetwork net(1);  // a host of the test's own: the capture holds only this run's traffic
  const auto security = make_security(dir);
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  // Scaled time, not as fast as possible: the search must still run while the two monitors look
  // (an afap search can end within their discovery window on an idle machine).
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 30}};
  const auto file = dir.write("launch.json", launch.dump(2));
  const int domain = test_domain();
  const std::string run_id = "secured-" + std::to_string(getpid());

  auto capture = start_capture(dir, net, "secured");
  auto argv = net.in_host(0);
  for (const auto& a : std::vector<std::string>{
           bin("swarm-launch"), file, "--secure", security, "--run-id", run_id, "--domain",
           std::to_string(domain), "--json", dir.file("result.json")}) {
    argv.push_back(a);
  }
  ChildProcess launcher(argv, {}, dir.file("launch"));
  ASSERT_TRUE(wait_for_text(launcher, "started on domain", std::chrono::seconds(60)))
      << launcher.err();
  // While the search runs: a participant without a certificate discovers no topic, a participant
  // of the monitor role discovers them all.
  auto monitor = [&](const std::vector<std::string>& extra, const std::string& name) {
    auto m = net.in_host(0);
    for (const auto& a :
         std::vector<std::string>{bin("swarm-monitor"), "--domain", std::to_string(domain)})
      m.push_back(a);
    for (const auto& a : extra) m.push_back(a);
    m.push_back("list");
    m.push_back("--wait");
    m.push_back("3");
    return std::make_unique<ChildProcess>(m, std::vector<std::string>{}, dir.file(name));
  };
  // The outsider uses the profile the secured ones are made from (UDP to 127.0.0.1), so without
  // security it would find them. Both look at the same time, while the search runs.
  auto outsider_run = monitor(
      {"--dds-profiles", std::string(SWARM_SOURCE_DIR) + "/deploy/dds/loopback.xml"}, "outsider");
  auto insider_run = monitor({"--dds-profiles", security + "/profiles/monitor.xml"}, "insider");
  outsider_run->wait(std::chrono::seconds(30));
  insider_run->wait(std::chrono::seconds(30));
  const auto outsider = outsider_run->out();
  const auto insider = insider_run->out();
  EXPECT_EQ(outsider.find("rt/swarm/"), std::string::npos) << outsider;
  EXPECT_NE(insider.find("rt/swarm/plans"), std::string::npos) << insider;

  const int code = launcher.wait(std::chrono::seconds(150));
  const auto pcap = stop_capture(dir, net, *capture, "secured");
  ASSERT_EQ(code, 0) << launcher.out() << launcher.err();
  const auto result = nlohmann::json::parse(read_file(dir.file("result.json")));
  EXPECT_TRUE(result["completed"].get<bool>());
  ASSERT_EQ(result["termination"], "stalled") << launcher.err();
  EXPECT_GE(result["gbest_dbm"].get<double>(), -31.0);
  EXPECT_NE(launcher.err().find("secured run: every participant with its role's certificate"),
            std::string::npos)
      << launcher.err();

  // The capture: plenty of traffic, none of its payload readable. Every message header carries the
  // run id, the run configuration carries the resolved world, discovery carries the type names;
  // none of them may appear. (Topic names do appear: the DDS Security handshake sends each
  // participant's permissions document, which lists the topics it may publish, in plaintext.)
  const auto size = std::filesystem::file_size(pcap);
  std::printf("secured run: %ju bytes captured\n", static_cast<std::uintmax_t>(size));
  EXPECT_GT(size, 100000u);
  for (const std::string& plain : {run_id, std::string("resolved_world"),
                                   std::string("IterationPlan_"), std::string("RobotPose_")}) {
    EXPECT_FALSE(contains_bytes(pcap, plain)) << plain << " in the capture of a secured run";
  }
}

TEST(LabSecurity, CaptureOfAnUnsecuredRunShowsItsPayload) {
  // The control of the test above: the same capture over a plain UDP profile finds the run id.
  TempDir dir;
  LabNetwork net(1);
  const int domain = test_domain();
  const std::string marker = "plaintext-" + std::to_string(getpid());
  const auto profiles = std::string(SWARM_SOURCE_DIR) + "/deploy/dds/lab-multicast.xml";
  auto capture = start_capture(dir, net, "plain");
  auto echo = net.in_host(0);
  for (const auto& a :
       std::vector<std::string>{bin("swarm-monitor"), "--domain", std::to_string(domain),
                                "--dds-profiles", profiles, "echo", "rt/swarm/health", "-n", "1"}) {
    echo.push_back(a);
  }
  ChildProcess reader(echo, {}, dir.file("echo"));
  auto rssi = net.in_host(0);
  for (const auto& a : std::vector<std::string>{bin("swarm-rssi"), "--domain",
                                                std::to_string(domain), "--dds-profiles", profiles,
                                                "--run-id", marker, "--duration", "20"}) {
    rssi.push_back(a);
  }
  ChildProcess writer(rssi, {}, dir.file("rssi"));
  EXPECT_EQ(reader.wait(std::chrono::seconds(30)), 0) << reader.err();
  writer.signal(SIGTERM);
  writer.wait(std::chrono::seconds(10));
  const auto pcap = stop_capture(dir, net, *capture, "plain");
  EXPECT_NE(reader.out().find(marker), std::string::npos) << reader.out();
  EXPECT_TRUE(contains_bytes(pcap, marker));
  EXPECT_TRUE(contains_bytes(pcap, "rt/swarm/health"));
}

TEST(LabSecurity, OnlyThePlannerRoleMayWritePlans) {
  TempDir dir;
  const auto security = make_security(dir);
  const int domain = test_domain();
  auto probe = [&](const std::string& role) {
    ChildProcess p({bin("swarm_test_secure_probe"), security + "/profiles/" + role + ".xml",
                    std::to_string(domain)},
                   {}, dir.file("probe-" + role));
    const int code = p.wait(std::chrono::seconds(30));
    return std::make_pair(code, p.out());
  };
  const auto monitor = probe("monitor");
  EXPECT_EQ(monitor.first, 3) << monitor.second;
  EXPECT_NE(monitor.second.find("refused: cannot create writer for rt/swarm/plans"),
            std::string::npos)
      << monitor.second;
  const auto optimizer = probe("optimizer");
  EXPECT_EQ(optimizer.first, 3) << optimizer.second;
  const auto planner = probe("planner");
  EXPECT_EQ(planner.first, 0) << planner.second;
  EXPECT_NE(planner.second.find("created"), std::string::npos);
}

/// A lab folder, and a stranger's made by another swarm-security run (another CA of the same name),
/// whose `files` (relative paths, "from:to") replace the lab's.
std::string lab_with_files_of_a_stranger(const TempDir& dir,
                                         const std::vector<std::string>& files) {
  const auto security = make_security(dir);
  const auto stranger = make_security(dir, "stranger");
  for (const auto& f : files) {
    const auto colon = f.find(':');
    run_or_throw("cp " + stranger + "/" + f.substr(0, colon) + " " + security + "/" +
                 f.substr(colon + 1));
  }
  return security;
}

/// swarm-launch --secure on a damaged folder: exit 2, one line naming `file`, nothing started.
void expect_refused(const TempDir& dir, const std::string& security, const std::string& file,
                    const std::string& why) {
  auto launch = default_launch();
  launch["output_dir"] = dir.file("out");
  const auto launch_file = dir.write("launch.json", launch.dump(2));
  ChildProcess p({bin("swarm-launch"), launch_file, "--secure", security, "--domain",
                  std::to_string(test_domain())},
                 {}, dir.file("refused"));
  EXPECT_EQ(p.wait(std::chrono::seconds(60)), 2) << p.err();
  const auto err = p.err();
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("swarm-launch: error: secured run refused: ", 0), 0u) << err;
  EXPECT_NE(err.find(file), std::string::npos) << err;
  EXPECT_NE(err.find(why), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << "a run started";
}

TEST(LabSecurity, ExpiredCertificateIsRefusedNamingTheFile) {
  TempDir dir;
  const auto security = make_security(dir);
  // A planner certificate of the lab CA that expired yesterday (openssl ca sets any dates).
  const auto cnf =
      dir.write("ca.cnf", "[ca]\ndefault_ca=lab\n[lab]\ndatabase=" + dir.file("index.txt") +
                              "\nnew_certs_dir=" + dir.path() + "\nserial=" + dir.file("serial") +
                              "\ndefault_md=sha256\npolicy=any\n[any]\nO=supplied\nCN=supplied\n");
  dir.write("index.txt", "");
  dir.write("serial", "1000\n");
  run_or_throw("openssl req -new -key " + security +
               "/keys/planner.key -subj '/O=PSO Swarm Lab/CN=swarm-planner' -out " +
               dir.file("planner.csr"));
  run_or_throw("openssl ca -batch -config " + cnf + " -cert " + security + "/ca/ca.pem -keyfile " +
               security + "/ca/ca.key -startdate 20250101000000Z -enddate 20250201000000Z -in " +
               dir.file("planner.csr") + " -out " + security + "/certs/planner.pem -notext");
  expect_refused(dir, security, "certs/planner.pem", "certificate has expired");
}

TEST(LabSecurity, CertificateOfAnotherCaIsRefusedNamingTheFile) {
  TempDir dir;
  const auto security = lab_with_files_of_a_stranger(
      dir, {"certs/gateway.pem:certs/gateway.pem", "keys/gateway.key:keys/gateway.key"});
  // Both CAs carry the same name, so openssl finds the issuer and the signature fails.
  expect_refused(dir, security, "certs/gateway.pem", "not a valid certificate of the lab CA");
}

TEST(LabSecurity, PermissionsOutsideTheGovernanceDomainsAreRefusedNamingTheFile) {
  TempDir dir;
  const auto security = make_security(dir);
  // Re-signed by the lab CA, so only the mismatch with the governance is wrong.
  run_or_throw("sed -i 's:<min>0</min><max>232</max>:<min>200</min><max>210</max>:' " + security +
               "/permissions/rssi.xml");
  run_or_throw("openssl smime -sign -in " + security + "/permissions/rssi.xml -text -out " +
               security + "/permissions/rssi.p7s -signer " + security + "/ca/ca.pem -inkey " +
               security + "/ca/ca.key");
  expect_refused(dir, security, "permissions/rssi.p7s",
                 "do not hold domain " + std::to_string(test_domain()));
}

TEST(LabSecurity, PermissionsSignedByAnotherCaAreRefusedNamingTheFile) {
  TempDir dir;
  const auto security =
      lab_with_files_of_a_stranger(dir, {"permissions/monitor.p7s:permissions/optimizer.p7s"});
  expect_refused(dir, security, "permissions/optimizer.p7s", "not signed by the lab CA");
}

}  // namespace

// The launcher's promises to a lab: no service outlives it, however it dies; searches started side
// by side never share a bus or a run id and get the result each would get alone; a run that
// produced no figures says so instead of reporting zeros.
#include <gtest/gtest.h>
#include <signal.h>

#include "system/system_support.hpp"

namespace {

using namespace swarm::test;
using namespace std::chrono_literals;

TEST(Launcher, AKilledLauncherStopsEveryServiceWithin2sAndTheRecordingIsSound) {
  TempDir dir;
  auto launch = default_launch();
  launch["world"]["clock"] = {{"mode", "scaled"}, {"scale", 4}};  // a search that lasts a while
  std::map<std::string, pid_t> pids;
  std::chrono::milliseconds gone{0};
  auto run = run_launch(dir, launch, 30, 120s, [&](ChildProcess& launcher) {
    gone = kill_launcher_mid_run(dir, launcher, pids);
  });
  EXPECT_EQ(run.exit_code, -SIGKILL);
  ASSERT_EQ(pids.size(), run_roles().size());
  for (const auto& [role, pid] : pids) EXPECT_GT(pid, 0) << role << " was not running";
  EXPECT_LT(gone.count(), 2000) << "services outlived the launcher";
  std::printf("services gone %lld ms after SIGKILL of the launcher\n",
              static_cast<long long>(gone.count()));
  // Each stopped as on Ctrl-C: the gateway stops its robots and says so, the recorder closes.
  const std::string logs = run_dir(dir) + "/logs/";
  EXPECT_NE(read_file(logs + "gateway.log").find("gateway: stopping"), std::string::npos)
      << read_file(logs + "gateway.log");
  // The robots were driving when the launcher died: the gateway halted them (their last status
  // STOPPED) and the recorder stayed long enough to record it, then closed a whole file.
  expect_sound_recording_of_stopped_robots(run_dir(dir) + "/recording.sqlite");
}

TEST(Launcher, FourSearchesStartedAtOnceWithTheSameSeedEachGetTheResultOfOneAlone) {
  TempDir alone_dir;
  const auto alone = run_launch(alone_dir, default_launch(), -1);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  // Four at once, into one output folder, each choosing its own domain.
  TempDir shared;
  std::vector<std::unique_ptr<TempDir>> dirs;
  std::vector<std::unique_ptr<ChildProcess>> runs;
  for (int i = 0; i < 4; ++i) {
    dirs.push_back(std::make_unique<TempDir>());
    auto launch = default_launch();
    launch["output_dir"] = shared.file("out");
    const auto file = dirs.back()->write("launch.json", launch.dump(2));
    runs.push_back(
        std::make_unique<ChildProcess>(std::vector<std::string>{bin("swarm-launch"), file, "--json",
                                                                dirs.back()->file("result.json")},
                                       std::vector<std::string>{}, dirs.back()->file("launch")));
  }
  std::set<std::string> run_ids;
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(runs[static_cast<std::size_t>(i)]->wait(240s), 0)
        << runs[static_cast<std::size_t>(i)]->err();
    const auto result =
        nlohmann::json::parse(read_file(dirs[static_cast<std::size_t>(i)]->file("result.json")));
    run_ids.insert(result["run_id"].get<std::string>());
    for (const char* key :
         {"iterations", "distance_mm", "source_estimate_mm", "gbest_dbm", "termination"}) {
      EXPECT_EQ(result[key], alone.result[key]) << "run " << i << ": " << key;
    }
    EXPECT_TRUE(result["lost_robots"].empty()) << result.dump();
  }
  EXPECT_EQ(run_ids.size(), 4u) << "every run has an id of its own";
  std::set<std::string> domains;
  for (const auto& run : runs) {
    const auto err = run->err();
    const auto at = err.find(" on domain ");
    ASSERT_NE(at, std::string::npos) << err;
    domains.insert(err.substr(at, err.find(':', at) - at));
  }
  EXPECT_EQ(domains.size(), 4u) << "every run has a domain of its own";
}

TEST(Launcher, ARunThatProducedNoFiguresReportsNullWithTheReason) {
  TempDir dir;
  auto launch = default_launch();
  // An rssi backend whose radio is not there: the service fails at start-up, the run is aborted.
  auto& rssi = service(launch, "rssi");
  rssi["backend"] = "xbee";
  rssi["config"]["xbee"] = {{"serial", {{"device", dir.file("no-such-radio.tty")}}}};
  const auto run = run_launch(dir, launch, 40, 60s);
  ASSERT_TRUE(run.result.is_object()) << run.err << run.out;
  EXPECT_NE(run.exit_code, 0);
  EXPECT_FALSE(run.result["completed"].get<bool>());
  EXPECT_TRUE(run.result["gbest_dbm"].is_null()) << run.result.dump(2);
  EXPECT_TRUE(run.result["source_estimate_mm"].is_null()) << run.result.dump(2);
  EXPECT_TRUE(run.result["iterations"].is_null()) << run.result.dump(2);
  EXPECT_FALSE(run.result["no_result_reason"].get<std::string>().empty());
  EXPECT_NE(run.out.find("source estimate:  none ("), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("Gbest:"), std::string::npos) << run.out;
}

}  // namespace

// swarm-bench-loop [--iterations N] [--robots 5,12,50] [--quick]
// 1. A raw Fast DDS round trip between two processes (ping -> pong), on the loopback profile.
// 2. The DDS loop with instant robots: this program plays the optimizer, publishing targets, and
//    waits until every robot's sample of that iteration is back, through the real swarm-planner,
//    swarm-gateway (sim, ideal, as fast as possible) and swarm-rssi (sim) processes.
// 3. Idle CPU and resident memory of those services (and of swarm-localization and
//    swarm-recorder) over a few seconds with nothing to do.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/process.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

const swarm::dds::TopicSpec kPing{"rt/bench/ping", "swarm::msg::dds_::RobotPose_",
                                  swarm::dds::QosKind::Command, "benchmark ping"};
const swarm::dds::TopicSpec kPong{"rt/bench/pong", "swarm::msg::dds_::RobotPose_",
                                  swarm::dds::QosKind::Command, "benchmark pong"};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<size_t>(std::min<double>(static_cast<double>(v.size() - 1), p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

int run_echo(int domain) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "bench-echo";
  swarm::dds::Participant p(po);
  swarm::dds::Writer<swarm::msg::RobotPose> pong(p, kPong);
  std::atomic<bool> stop{false};
  swarm::dds::Reader<swarm::msg::RobotPose> ping(
      p, kPing, [&](const swarm::msg::RobotPose& m, const eprosima::fastdds::dds::SampleInfo&) {
        if (m.robot_id() == 0) stop = true;
        pong.write(m);
      });
  while (!stop) std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(100ms);
  return 0;
}

struct ProcStat {
  double cpu_s = 0;
  double rss_mb = 0;
};

ProcStat proc_stat(pid_t pid) {
  ProcStat s;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), {});
  const auto close = text.rfind(')');
  std::istringstream rest(text.substr(close + 2));
  std::vector<std::string> f;
  for (std::string x; rest >> x;) f.push_back(x);
  if (f.size() > 13) s.cpu_s = (std::stod(f[11]) + std::stod(f[12])) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) s.rss_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return s;
}

void raw_round_trip(int domain, int n) {
  swarm::test::ChildProcess echo({swarm::test::bin("swarm-bench-loop"), "--echo", std::to_string(domain)},
                                 {}, "/tmp/swarm-bench-echo-" + std::to_string(getpid()));
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "bench-ping";
  swarm::dds::Participant p(po);
  std::mutex m;
  std::condition_variable cv;
  std::uint32_t last = 0;
  swarm::dds::Reader<swarm::msg::RobotPose> pong(
      p, kPong, [&](const swarm::msg::RobotPose& msg, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        last = msg.frame_number();
        cv.notify_all();
      });
  swarm::dds::Writer<swarm::msg::RobotPose> ping(p, kPing);
  ping.wait_for_readers(1, 10s);
  pong.wait_for_writers(1, 10s);
  std::vector<double> ms;
  for (int i = 1; i <= n; ++i) {
    swarm::msg::RobotPose msg;
    msg.robot_id(1);
    msg.frame_number(static_cast<uint32_t>(i));
    const auto t0 = Clock::now();
    ping.write(msg);
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, 2s, [&] { return last == static_cast<uint32_t>(i); });
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  swarm::msg::RobotPose bye;
  bye.robot_id(0);
  ping.write(bye);
  echo.wait(5s);
  std::printf("raw Fast DDS round trip (2 processes, reliable): median %.3f ms  p99 %.3f ms  (%d samples)\n",
              percentile(ms, 0.5), percentile(ms, 0.99), n);
}

void loop_overhead(int domain, int robots, int iterations, bool measure_idle) {
  swarm::test::TempDir dir;
  const std::string run_id = "bench-" + std::to_string(robots);
  nlohmann::json world = {{"robots", {{"count", robots}, {"radius_mm", 20}}}, {"clock", {{"mode", "afap"}}}, {"seed", 1}};
  auto config = [&](nlohmann::json c) {
    c["world"] = world;
    c["run_id"] = run_id;
    c["domain"] = domain;
    return c.dump();
  };
  const std::string env = "SWARM_DOMAIN=" + std::to_string(domain);
  auto start = [&](const std::string& role, const std::string& text, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{swarm::test::bin("swarm-" + role), "--config", dir.write(role + ".json", text),
                                  "--log-level", "warn"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<swarm::test::ChildProcess>(argv, std::vector<std::string>{env}, dir.file(role));
  };
  auto planner = start("planner", config({{"strategy", "none"}, {"collision_avoidance", false}}));
  auto gateway = start("gateway", config({{"backend", "sim"}, {"sim", {{"ideal", true}}}, {"require_poses", false}}));
  auto rssi = start("rssi", config({{"backend", "sim"}}));
  std::unique_ptr<swarm::test::ChildProcess> localization, recorder;
  if (measure_idle) {
    localization = start("localization", config({{"backend", "sim"}}));
    recorder = start("recorder", "{}", {"--output", dir.file("idle.sqlite")});
  }

  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "bench-optimizer";
  swarm::dds::Participant p(po);
  std::mutex m;
  std::condition_variable cv;
  std::map<std::uint32_t, std::uint32_t> got;  // iteration -> samples
  swarm::dds::Reader<swarm::msg::RssiSample> samples(
      p, swarm::dds::topics::kRssi,
      [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        ++got[s.iteration()];
        cv.notify_all();
      });
  swarm::dds::Writer<swarm::msg::IterationTargets> targets(p, swarm::dds::topics::kTargets);
  if (!targets.wait_for_readers(1, 15s) || !samples.wait_for_writers(1, 15s)) {
    std::printf("robots %3d: services did not come up\n", robots);
    return;
  }
  std::this_thread::sleep_for(500ms);  // let the services' own endpoints match each other
  std::mt19937_64 rng(7);
  std::vector<double> ms;
  int missed = 0;
  for (int it = 0; it < iterations + 5; ++it) {
    swarm::msg::IterationTargets t;
    t.header().run_id(run_id);
    t.iteration(static_cast<uint32_t>(it));
    for (int r = 1; r <= robots; ++r) {
      swarm::msg::RobotTarget rt;
      rt.robot_id(static_cast<uint32_t>(r));
      rt.target().x_mm(200.0 + static_cast<double>(rng() % 4600));
      rt.target().y_mm(200.0 + static_cast<double>(rng() % 4600));
      t.targets().push_back(rt);
    }
    const auto t0 = Clock::now();
    targets.write(t);
    std::unique_lock<std::mutex> lock(m);
    const bool ok = cv.wait_for(lock, 5s, [&] { return got[static_cast<uint32_t>(it)] >= static_cast<uint32_t>(robots); });
    if (!ok) ++missed;
    if (it >= 5 && ok) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::printf("DDS loop, %3d robots: median %.3f ms  p99 %.3f ms  per iteration (%zu iterations, %d timed out)\n",
              robots, percentile(ms, 0.5), percentile(ms, 0.99), ms.size(), missed);
  if (measure_idle) {
    std::this_thread::sleep_for(1s);
    std::vector<std::pair<std::string, swarm::test::ChildProcess*>> procs{
        {"planner", planner.get()}, {"gateway", gateway.get()}, {"rssi", rssi.get()},
        {"localization", localization.get()}, {"recorder", recorder.get()}};
    std::map<std::string, ProcStat> before;
    for (auto& [name, proc] : procs) before[name] = proc_stat(proc->pid());
    const double seconds = 5.0;
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::printf("idle over %.0f s (after the loop; localization keeps publishing 100 Hz poses):\n", seconds);
    for (auto& [name, proc] : procs) {
      const auto after = proc_stat(proc->pid());
      std::printf("  swarm-%-13s CPU %5.2f %%   RSS %6.1f MB\n", name.c_str(),
                  100.0 * (after.cpu_s - before[name].cpu_s) / seconds, after.rss_mb);
    }
  }
  for (auto* proc : {planner.get(), gateway.get(), rssi.get(), localization.get(), recorder.get()}) {
    if (proc) proc->signal(SIGTERM);
  }
  for (auto* proc : {planner.get(), gateway.get(), rssi.get(), localization.get(), recorder.get()}) {
    if (proc) proc->wait(10s);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--echo") return run_echo(std::atoi(argv[2]));
  bool quick = false;
  for (int i = 1; i < argc; ++i) quick = quick || std::string(argv[i]) == "--quick";
  const int domain = 200 + static_cast<int>(getpid() % 30);
  const int n = quick ? 50 : 500;
  std::printf("swarm-bench-loop on domain %d (%s)\n", domain, quick ? "quick" : "full");
  raw_round_trip(domain, n);
  for (int robots : {5, 12, 50}) loop_overhead(domain, robots, quick ? 20 : 200, robots == 12);
  return 0;
}

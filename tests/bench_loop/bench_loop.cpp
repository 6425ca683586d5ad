// swarm-bench-loop [--iterations N] [--robots 12,100,250,1000] [--idle-seconds S] [--quick]
// 1. A raw Fast DDS round trip between two processes (ping -> pong), on the loopback profile.
// 2. The DDS loop with instant robots: this program plays the optimizer, publishing targets, and
//    waits until every robot's sample of that iteration is back, through the real swarm-planner,
//    swarm-gateway (sim, instant robots) and swarm-rssi (sim) processes: three hops, five topics.
// 3. Idle CPU and resident memory of all six services after a finished search (wall clock: the
//    simulated devices keep publishing poses and ground truth, the recorder keeps recording them).
#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <vector>

#include "support/process.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string g_service_log_level = "warn";  // --service-log-level

const swarm::dds::TopicSpec kPing{"rt/bench/ping", "swarm::msg::dds_::RobotPose_",
                                  swarm::dds::QosKind::kCommand, "benchmark ping"};
const swarm::dds::TopicSpec kPong{"rt/bench/pong", "swarm::msg::dds_::RobotPose_",
                                  swarm::dds::QosKind::kCommand, "benchmark pong"};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<size_t>(std::min<double>(static_cast<double>(v.size() - 1),
                                                      p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

swarm::dds::ParticipantOptions bench_participant(int domain, const char* name) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = name;
  return po;
}

int run_echo(int domain) {
  swarm::dds::Participant p(bench_participant(domain, "bench-echo"));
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
  if (f.size() > 13)
    s.cpu_s = (std::stod(f[11]) + std::stod(f[12])) / static_cast<double>(sysconf(_SC_CLK_TCK));
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) s.rss_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return s;
}

void raw_round_trip(int domain, int n) {
  swarm::test::ChildProcess echo(
      {swarm::test::bin("swarm-bench-loop"), "--echo", std::to_string(domain)}, {},
      "/tmp/swarm-bench-echo-" + std::to_string(getpid()));
  swarm::dds::Participant p(bench_participant(domain, "bench-ping"));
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
  std::printf(
      "raw Fast DDS round trip (2 processes, reliable): median %.3f ms  p99 %.3f ms  (%d "
      "samples)\n",
      percentile(ms, 0.5), percentile(ms, 0.99), n);
}

/// Writes each service's configuration and starts it, logs in `dir`.
class ServiceSet {
 public:
  ServiceSet(const swarm::test::TempDir& dir, nlohmann::json world, std::string run_id, int domain)
      : dir_(dir), world_(std::move(world)), run_id_(std::move(run_id)), domain_(domain) {}

  void start(const std::string& role, nlohmann::json config, std::vector<std::string> extra = {}) {
    config["world"] = world_;
    config["run_id"] = run_id_;
    config["domain"] = domain_;
    std::vector<std::string> argv{swarm::test::bin("swarm-" + role), "--config",
                                  dir_.write(role + ".json", config.dump()), "--log-level",
                                  g_service_log_level};
    argv.insert(argv.end(), extra.begin(), extra.end());
    procs_.emplace_back(
        role, std::make_unique<swarm::test::ChildProcess>(
                  argv, std::vector<std::string>{"SWARM_DOMAIN=" + std::to_string(domain_)},
                  dir_.file(role)));
  }

  /// Stops one service (SIGTERM, bounded wait).
  void stop(const std::string& role) {
    for (auto& [name, proc] : procs_) {
      if (name == role) {
        proc->signal(SIGTERM);
        proc->wait(10s);
      }
    }
  }

  /// The last lines each service wrote to stderr: why a loop stalled.
  void print_logs() const {
    for (const auto& [role, proc] : procs_) {
      const auto err = proc->err();
      std::printf("  --- swarm-%s stderr (last 600 bytes):\n%s\n", role.c_str(),
                  err.substr(err.size() > 600 ? err.size() - 600 : 0).c_str());
    }
  }

  const std::vector<std::pair<std::string, std::unique_ptr<swarm::test::ChildProcess>>>& procs()
      const {
    return procs_;
  }

  ~ServiceSet() {
    for (auto& [role, proc] : procs_) proc->signal(SIGTERM);
    for (auto& [role, proc] : procs_) proc->wait(10s);
  }

 private:
  const swarm::test::TempDir& dir_;
  nlohmann::json world_;
  std::string run_id_;
  int domain_;
  std::vector<std::pair<std::string, std::unique_ptr<swarm::test::ChildProcess>>> procs_;
};

nlohmann::json bench_world(int robots, const char* clock) {
  // A row (as the figures of up to 100 robots were always measured) while the 5 m arena's width
  // holds one at 2R apart; beyond that a grid (spacing 2R + 20 mm). Instant robots start anywhere.
  nlohmann::json r = {{"count", robots}, {"radius_mm", 20}};
  if (robots > 100) r["start"] = "grid";
  return {{"robots", r}, {"clock", {{"mode", clock}}}, {"seed", 1}};
}

const nlohmann::json kInstantGateway = {
    {"backend", "sim"}, {"sim", {{"ideal", true}, {"instant", true}}}, {"require_poses", false}};

void loop_overhead(int domain, int robots, int iterations, bool breakdown) {
  swarm::test::TempDir dir;
  const std::string run_id = "bench-" + std::to_string(robots);
  ServiceSet services(dir, bench_world(robots, "afap"), run_id, domain);
  services.start("planner",
                 {{"strategy", "none"}, {"collision_avoidance", false}, {"pose_wait_ms", 0}});
  services.start("gateway", kInstantGateway);
  services.start("rssi", {{"backend", "sim"}});

  swarm::dds::Participant p(bench_participant(domain, "bench-optimizer"));
  std::mutex m;
  std::condition_variable cv;
  std::map<std::uint32_t, std::uint32_t> got;  // iteration -> samples
  // Where the time goes: when the plan and the last arrival of each iteration were seen here.
  std::map<std::uint32_t, Clock::time_point> plan_at, arrived_at;
  std::map<std::uint32_t, std::uint32_t> arrivals;
  // Extra readers cost the writers a delivery each: only with --breakdown.
  std::optional<swarm::dds::Reader<swarm::msg::IterationPlan>> plans;
  std::optional<swarm::dds::Reader<swarm::msg::RobotStatus>> statuses;
  if (breakdown)
    plans.emplace(
        p, swarm::dds::topics::kPlans,
        [&](const swarm::msg::IterationPlan& plan, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(m);
          plan_at.emplace(plan.iteration(), Clock::now());
        });
  if (breakdown)
    statuses.emplace(
        p, swarm::dds::topics::kRobotStatus,
        [&](const swarm::msg::RobotStatus& st, const eprosima::fastdds::dds::SampleInfo&) {
          if (st.state() != swarm::msg::ROBOT_ARRIVED) return;
          std::lock_guard<std::mutex> lock(m);
          if (++arrivals[st.iteration()] == static_cast<std::uint32_t>(robots))
            arrived_at[st.iteration()] = Clock::now();
        });
  swarm::dds::Reader<swarm::msg::RssiSample> samples(
      p, swarm::dds::topics::kRssi,
      [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        ++got[s.iteration()];
        cv.notify_all();
      });
  swarm::dds::Writer<swarm::msg::IterationTargets> targets(p, swarm::dds::topics::kTargets);
  if (!targets.wait_for_readers(1, 15s) || !samples.wait_for_writers(1, 15s)) {
    std::printf("DDS loop, %4d robots: the services did not come up\n", robots);
    services.print_logs();
    return;
  }
  std::mt19937_64 rng(7);
  std::map<std::string, ProcStat> cpu_before;
  for (const auto& [name, proc] : services.procs()) cpu_before[name] = proc_stat(proc->pid());
  const double self_before = proc_stat(getpid()).cpu_s;
  std::vector<double> ms, to_plan, to_arrival;
  int missed = 0;
  const int warmup = 5;  // the first iterations also wait for the services' endpoints to match
  int published = 0;     // iterations whose targets went out (fewer when the loop stalled)
  for (int it = 0; it < iterations + warmup; ++it) {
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
    ++published;
    std::unique_lock<std::mutex> lock(m);
    // Large swarms take longer per iteration; a stall is still told apart from a slow loop.
    const auto patience =
        std::max<std::chrono::milliseconds>(5s, std::chrono::milliseconds(20 * robots));
    const bool ok = cv.wait_for(lock, it < warmup ? 3 * patience : patience, [&] {
      return got[static_cast<uint32_t>(it)] >= static_cast<uint32_t>(robots);
    });
    if (!ok) ++missed;
    if (it >= warmup && ok) {
      const auto since = [&](Clock::time_point at) {
        return std::chrono::duration<double, std::milli>(at - t0).count();
      };
      ms.push_back(since(Clock::now()));
      const auto i = static_cast<std::uint32_t>(it);
      if (plan_at.count(i)) to_plan.push_back(since(plan_at[i]));
      if (arrived_at.count(i)) to_arrival.push_back(since(arrived_at[i]));
    }
    if (!ok && missed >= 3) break;  // stalled: say why instead of waiting out every iteration
  }
  std::printf(
      "DDS loop, %4d robots: median %.3f ms  p99 %.3f ms  per iteration (%zu iterations, %d timed "
      "out)\n",
      robots, percentile(ms, 0.5), percentile(ms, 0.99), ms.size(), missed);
  std::string cpu = "          CPU per iteration:";
  for (const auto& [name, proc] : services.procs()) {
    cpu += fmt::format(" {} {:.3f} ms,", name,
                       1e3 * (proc_stat(proc->pid()).cpu_s - cpu_before[name].cpu_s) /
                           std::max(1.0, static_cast<double>(published)));
  }
  cpu += fmt::format(" this program {:.3f} ms", 1e3 * (proc_stat(getpid()).cpu_s - self_before) /
                                                    std::max(1.0, static_cast<double>(published)));
  std::printf("%s\n", cpu.c_str());
  if (breakdown)
    std::printf(
        "          medians from targets: plans %.3f ms, every robot arrived %.3f ms, every sample "
        "%.3f ms\n",
        percentile(to_plan, 0.5), percentile(to_arrival, 0.5), percentile(ms, 0.5));
  if (missed > 0) services.print_logs();
}

/// All six services after a finished search on the wall clock, measured over `seconds`.
void idle_services(int domain, double seconds) {
  swarm::test::TempDir dir;
  ServiceSet services(dir, bench_world(5, "wall"), "bench-idle", domain);
  services.start("recorder", {}, {"--output", dir.file("idle.sqlite")});
  services.start("localization", {{"backend", "sim"}});
  services.start("gateway", kInstantGateway);
  services.start("rssi", {{"backend", "sim"}});
  services.start("planner", {{"strategy", "none"}, {"collision_avoidance", false}});
  services.start("optimizer", {{"exit_when_done", false}});

  swarm::dds::Participant p(bench_participant(domain, "bench-idle"));
  std::mutex m;
  std::condition_variable cv;
  bool over = false;
  swarm::dds::Reader<swarm::msg::SwarmState> states(
      p, swarm::dds::topics::kSwarmState,
      [&](const swarm::msg::SwarmState& s, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        over = over || s.termination() != swarm::msg::TERMINATION_RUNNING;
        cv.notify_all();
      });
  {
    std::unique_lock<std::mutex> lock(m);
    if (!cv.wait_for(lock, 120s, [&] { return over; })) {
      std::printf("idle: the search did not finish within 120 s\n");
      services.print_logs();
      return;
    }
  }
  std::this_thread::sleep_for(1s);  // the final state is delivered; nothing left to do
  const auto measure = [&](const char* title) {
    std::map<std::string, ProcStat> before;
    for (const auto& [name, proc] : services.procs()) {
      if (proc->running()) before[name] = proc_stat(proc->pid());
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    std::printf(
        "idle services over %.0f s after a finished search, %s (targets: < 2 %% CPU, < 30 MB RSS "
        "each):\n",
        seconds, title);
    for (const auto& [name, proc] : services.procs()) {
      if (!before.count(name)) continue;
      const auto after = proc_stat(proc->pid());
      std::printf("  swarm-%-13s CPU %5.2f %%   RSS %6.1f MB\n", name.c_str(),
                  100.0 * (after.cpu_s - before[name].cpu_s) / seconds, after.rss_mb);
    }
  };
  measure("the simulated mocap streaming 5 robots x 50 Hz (recorded)");
  // Without the pose stream: what the services cost by themselves with nothing to do.
  services.stop("localization");
  std::this_thread::sleep_for(1s);
  measure("localization stopped (no pose stream)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--echo") return run_echo(std::atoi(argv[2]));
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured, also in a pipe
  CLI::App app{
      "Per-iteration overhead of the DDS loop (targets -> plans -> arrival -> samples) with "
      "instant robots through the real planner, gateway and rssi processes, beside a raw Fast "
      "DDS round trip, and idle CPU/RSS of the six services. Prints figures; asserts nothing."};
  std::vector<int> robot_counts{12, 100, 250, 1000};
  int iterations = 200;
  int round_trips = 500;
  double idle_seconds = 5.0;
  bool quick = false;
  bool breakdown = false;
  app.add_option("--robots", robot_counts, "swarm sizes of the loop measurement (1-1024 each)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--iterations", iterations, "timed iterations per swarm size")
      ->check(CLI::Range(1, 100000));
  app.add_option("--round-trips", round_trips, "raw Fast DDS round trips")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--idle-seconds", idle_seconds, "idle measurement window (0: skip)")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--service-log-level", g_service_log_level,
                 "log level of the services (their stderr is shown when a loop stalls)");
  app.add_flag("--breakdown", breakdown,
               "also time the plans and arrivals (two more readers: slower)");
  app.add_flag("--quick", quick, "30 iterations, 100 round trips, 3 s idle window");
  CLI11_PARSE(app, argc, argv);
  if (quick) {
    iterations = 30;
    round_trips = 100;
    idle_seconds = std::min(idle_seconds, 3.0);
  }
  const int domain = 200 + static_cast<int>(getpid() % 30);
  std::printf("swarm-bench-loop on domain %d: %d round trips, %d iterations per swarm size\n",
              domain, round_trips, iterations);
  raw_round_trip(domain, round_trips);
  for (int robots : robot_counts) loop_overhead(domain, robots, iterations, breakdown);
  if (idle_seconds > 0) idle_services(domain, idle_seconds);
  return 0;
}

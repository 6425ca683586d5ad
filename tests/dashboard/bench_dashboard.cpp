// swarm-bench-dashboard: the dashboard's CPU (utime + stime from /proc) while a 12-robot sim
// search streams (swarm-launch --dashboard, one page client reading every frame; stall limit 60
// iterations so it streams long enough), once with PSO (inertia) and once with the surrogate
// (whose belief carries the model's grid every iteration), beside the
// same dashboard idle on a quiet domain (the baseline of this run). Goal: under 5 % of one core.
// Prints figures; asserts nothing about speed.
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "dashboard/dashboard_client.hpp"

using namespace std::chrono_literals;
using swarm::test::ChildProcess;

namespace {

/// CPU seconds (user + system) of a process so far, from /proc/<pid>/stat.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(stat.substr(close + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> f; ++i) {
    if (i == 14) utime = std::stoull(f);
    if (i == 15) stime = std::stoull(f);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

long rss_kb(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

pid_t dashboard_pid(int port) {
  const std::string needle = "swarm-dashboard --port " + std::to_string(port) + " ";
  for (int i = 0; i < 500; ++i) {
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
      const std::string name = e.path().filename();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      auto cmd = swarm::test::read_file(e.path().string() + "/cmdline");
      std::replace(cmd.begin(), cmd.end(), '\0', ' ');
      if (cmd.find(needle) != std::string::npos) return static_cast<pid_t>(std::stol(name));
    }
    std::this_thread::sleep_for(10ms);
  }
  return -1;
}

struct Reader {
  std::atomic<int> frames{0};
  std::atomic<bool> stop{false};
  std::thread thread;
  void start(int port) {
    thread = std::thread([this, port] {
      for (int attempt = 0; attempt < 200 && !stop; ++attempt) {
        try {
          swarm::test::WsClient c(port, "/ws", "http://127.0.0.1:" + std::to_string(port));
          if (c.handshake_status != 101) throw std::runtime_error("no");
          while (!stop) {
            const auto m = c.read(1000ms);
            if (!m) break;
            if (m->find("\"t\":\"frame\"") != std::string::npos) ++frames;
          }
          return;
        } catch (const std::exception&) {
          std::this_thread::sleep_for(50ms);
        }
      }
    });
  }
  ~Reader() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
};

/// The dashboard's CPU while a 12-robot search of `variant` streams to one page client.
struct Streaming {
  double wall_s = 0, cpu_pct = 0, frames_per_s = 0, samples = 0, samples_per_s = 0;
  int frames = 0;
  long rss_kb = 0;
};

std::optional<Streaming> stream(const swarm::test::TempDir& dir, int domain,
                                const std::string& variant) {
  auto launch = nlohmann::json::parse(
      swarm::test::read_file(std::string(SWARM_SOURCE_DIR) + "/deploy/launch/sim.json"), nullptr,
      true, true);
  launch["output_dir"] = dir.file("out-" + variant);
  launch["world"]["robots"]["count"] = 12;
  // A longer search (stall limit 60 instead of 20) for a steadier figure.
  for (auto& s : launch["services"]) {
    if (s["role"] != "optimizer") continue;
    s["config"]["pso"]["stall_iterations"] = 60;
    // The surrogate's iterations are shorter (its robots refine within a few hundred mm): a
    // stall limit of 150 streams about as long.
    if (variant == "surrogate") {
      s["config"]["pso"] = {{"variant", "surrogate"}, {"v_max", 500}, {"stall_iterations", 150}};
    }
  }
  const auto file = dir.write("launch-" + variant + ".json", launch.dump(2));
  const int port = swarm::test::free_port();
  ChildProcess run({swarm::test::bin("swarm-launch"), file, "--dashboard", std::to_string(port),
                    "--domain", std::to_string(domain)},
                   {}, dir.file("launch-" + variant));
  const pid_t pid = dashboard_pid(port);
  if (pid < 0) return std::nullopt;
  Reader reader;
  reader.start(port);
  // Measure from 2 s after the first frames (discovery of the services' endpoints is over) to
  // the end of the search (the dashboard is stopped last).
  while (reader.frames == 0 && run.wait(0ms) == ChildProcess::kTimedOut)
    std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(2s);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds(pid);
  const int f0 = reader.frames;
  double received0 = -1, c1 = c0, received = 0;
  Streaming out;
  auto t1 = t0;
  while (run.wait(0ms) == ChildProcess::kTimedOut) {
    const double c = cpu_seconds(pid);
    if (c >= 0) {
      c1 = c;
      t1 = std::chrono::steady_clock::now();
      out.rss_kb = std::max(out.rss_kb, rss_kb(pid));
      try {
        received = swarm::test::stats(port)["bus_received"].get<double>();
        if (received0 < 0) received0 = received;
      } catch (const std::exception&) {
      }
    }
    std::this_thread::sleep_for(200ms);
  }
  out.wall_s = std::chrono::duration<double>(t1 - t0).count();
  out.frames = reader.frames - f0;
  if (out.wall_s > 0) {
    out.cpu_pct = (c1 - c0) / out.wall_s * 100.0;
    out.frames_per_s = out.frames / out.wall_s;
    out.samples = received - received0;
    out.samples_per_s = out.samples / out.wall_s;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::printf(
          "swarm-bench-dashboard: swarm-dashboard's CPU (from /proc) with one page client, "
          "idle on an empty domain (the baseline) and while a 12-robot sim search streams; "
          "PSO and the surrogate (belief grid); prints figures, asserts nothing.\nUsage: "
          "swarm-bench-dashboard\n");
      return 0;
    }
    std::fprintf(stderr, "swarm-bench-dashboard: error: unknown argument '%s' (see --help)\n",
                 argv[i]);
    return 2;
  }
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  // Baseline: the same program with nothing on its domain but one page client.
  double idle_pct = 0;
  {
    swarm::test::DashboardProcess idle(domain + 1, dir.file("idle"));
    Reader reader;
    reader.start(idle.port());
    std::this_thread::sleep_for(1s);
    const double c0 = cpu_seconds(idle.process().pid());
    std::this_thread::sleep_for(3s);
    idle_pct = (cpu_seconds(idle.process().pid()) - c0) / 3.0 * 100.0;
  }

  std::printf("swarm-bench-dashboard: 12-robot sim searches, one page client\n");
  // The PSO search (inertia) and the surrogate, whose belief carries the model's grid each
  // iteration (the page's belief layer).
  for (const std::string variant : {"inertia", "surrogate"}) {
    const auto f = stream(dir, domain, variant);
    if (!f) {
      std::fprintf(stderr, "swarm-bench-dashboard: the dashboard did not start\n");
      return 1;
    }
    std::printf(
        "  %-10s  %.1f s, dashboard CPU %.2f %% of one core, %d frames (%.1f per s), "
        "%.0f bus samples read (%.0f per s), peak RSS %ld kB\n",
        (variant + ":").c_str(), f->wall_s, f->cpu_pct, f->frames, f->frames_per_s, f->samples,
        f->samples_per_s, f->rss_kb);
  }
  std::printf("  baseline:   idle dashboard (no topics, one page client) CPU %.2f %% of one core\n",
              idle_pct);
  std::printf("  goal:       under 5 %% of one core while streaming\n");
  return 0;
}

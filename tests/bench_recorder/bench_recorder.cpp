// swarm-bench-recorder [--rates 10000,20000,...] [--seconds S] [--formats sqlite,mcap,both]
// [--quick] A writer in this process publishes RobotPose samples (pose-sized: 104 bytes of CDR) on
// rt/swarm/poses at each rate for S seconds to one reader in another process over real DDS: the
// real swarm-recorder (each format), or a baseline reader that only counts (this program with
// --counter). Each reader is measured alone: on 2 cores a writer and two readers at once measure
// the scheduler, not the recorder. For each rate the table shows what the reader received; the
// sustained rate is the highest rate at which every sample sent was recorded (or counted).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "support/process.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using swarm::test::ChildProcess;

swarm::dds::ParticipantOptions bench_participant(int domain, const char* name) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = name;
  return po;
}

/// --counter: counts poses until SIGINT/SIGTERM, then prints the count.
int run_counter(int domain) {
  swarm::Shutdown::install_signal_handlers();
  swarm::dds::Participant p(bench_participant(domain, "bench-counter"));
  std::atomic<std::uint64_t> n{0};
  swarm::dds::Reader<swarm::msg::RobotPose> reader(
      p, swarm::dds::topics::kPoses,
      [&](const swarm::msg::RobotPose&, const eprosima::fastdds::dds::SampleInfo&) { ++n; });
  std::cout << "ready" << std::endl;
  while (!swarm::Shutdown::requested()) swarm::Shutdown::wait_for(100ms);
  std::cout << "counted\t" << n.load() << std::endl;
  return 0;
}

std::string read_sysctl(const char* path) {
  std::ifstream in(path);
  std::string value;
  return in >> value ? value : std::string("?");
}

/// The value after "key\t" in a child's output (-1 if none).
long long field(const std::string& out, const std::string& key) {
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + "\t", 0) == 0) return std::stoll(line.substr(key.size() + 1));
  }
  return -1;
}

struct Step {
  double target_hz = 0, sent_hz = 0;
  std::uint64_t sent = 0;
  long long received = -1, dropped = -1;
};

/// Publishes `rate` poses a second for `seconds` in 1 ms slices; returns the number sent.
std::uint64_t publish(swarm::dds::Writer<swarm::msg::RobotPose>& writer, double rate,
                      double seconds, double& achieved_hz) {
  swarm::msg::RobotPose pose;
  pose.header().run_id("bench-recorder-0123456789");
  pose.source("sim");
  pose.quality(swarm::msg::POSE_OK);
  const auto start = Clock::now();
  const auto total = static_cast<std::uint64_t>(rate * seconds);
  std::uint64_t sent = 0;
  while (sent < total) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const auto due = std::min<std::uint64_t>(total, static_cast<std::uint64_t>(elapsed * rate) + 1);
    for (; sent < due; ++sent) {
      pose.robot_id(static_cast<std::uint32_t>(sent % 12 + 1));
      pose.frame_number(static_cast<std::uint32_t>(sent));
      pose.x_mm(static_cast<double>(sent % 5000));
      pose.header().stamp_ns(static_cast<std::int64_t>(sent));
      writer.write(pose);
    }
    std::this_thread::sleep_for(200us);
  }
  achieved_hz =
      static_cast<double>(sent) / std::chrono::duration<double>(Clock::now() - start).count();
  return sent;
}

/// Starts the reader of a step: swarm-recorder writing `format`, or the counter ("count").
std::unique_ptr<ChildProcess> start_reader(const std::string& format, int domain,
                                           const swarm::test::TempDir& dir,
                                           const std::string& tag) {
  const std::vector<std::string> env{"SWARM_DOMAIN=" + std::to_string(domain)};
  if (format == "count") {
    return std::make_unique<ChildProcess>(
        std::vector<std::string>{swarm::test::bin("swarm-bench-recorder"), "--counter", "--domain",
                                 std::to_string(domain)},
        env, dir.file(tag));
  }
  const auto config =
      dir.write(tag + ".json", R"({"topics": ["poses"], "format": ")" + format + "\"}");
  const auto output = dir.file(tag + (format == "mcap" ? ".mcap" : ".sqlite"));
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{swarm::test::bin("swarm-recorder"), "--config", config, "--output",
                               output, "--log-level", "warn"},
      env, dir.file(tag));
}

Step run_step(const std::string& format, double rate, double seconds, int domain,
              const swarm::test::TempDir& dir, int index) {
  const std::string tag = format + "-" + std::to_string(index);
  auto reader = start_reader(format, domain, dir, tag);
  swarm::dds::Participant p(bench_participant(domain, "bench-writer"));
  swarm::dds::Writer<swarm::msg::RobotPose> writer(p, swarm::dds::topics::kPoses);
  Step step;
  step.target_hz = rate;
  if (!writer.wait_for_readers(1, 20s)) {
    std::fprintf(stderr, "the reader did not match: %s\n", reader->err().c_str());
    return step;
  }
  std::this_thread::sleep_for(500ms);  // discovery settled on both sides
  step.sent = publish(writer, rate, seconds, step.sent_hz);
  std::this_thread::sleep_for(1500ms);  // let the last samples land and one batch commit
  reader->signal(SIGINT);
  reader->wait(60s);
  if (format == "count") {
    step.received = field(reader->out(), "counted");
  } else {
    step.received = field(reader->out(), "rt/swarm/poses");
    step.dropped = field(reader->out(), "dropped");
  }
  if (step.received < 0) step.received = 0;
  return step;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-bench-recorder: the sustained rate swarm-recorder records pose-sized messages "
      "(RobotPose, 12 robots) over real DDS without loss, beside a reader process that only "
      "counts (the baseline), measured in the same run; each reader alone with the writer. "
      "Prints figures, asserts nothing."};
  std::vector<double> rates{10000, 25000, 50000, 75000, 100000, 150000};
  std::vector<std::string> formats{"sqlite", "mcap", "both"};
  double seconds = 3.0;
  bool quick = false, counter = false;
  int domain = 0;
  app.add_option("--rates", rates, "publish rates to try, messages/s")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--formats", formats, "recorder formats to measure")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--seconds", seconds, "seconds of publishing per rate")->capture_default_str();
  app.add_flag("--quick", quick, "rates 20000,50000 for 1 s each, sqlite only (a smoke run)");
  app.add_flag("--counter", counter, "internal: run as the baseline reader that only counts");
  app.add_option("--domain", domain, "internal (with --counter): the DDS domain");
  CLI11_PARSE(app, argc, argv);
  if (counter) return run_counter(domain);
  if (quick) {
    rates = {20000, 50000};
    formats = {"sqlite"};
    seconds = 1.0;
  }
  swarm::test::TempDir dir;
  const int bench_domain = 150 + static_cast<int>(getpid() % 50);
  std::printf(
      "socket buffers: the loopback profile asks for 4 MiB; the kernel allows %s (rmem_max) "
      "and %s (wmem_max) bytes\n",
      read_sysctl("/proc/sys/net/core/rmem_max").c_str(),
      read_sysctl("/proc/sys/net/core/wmem_max").c_str());
  std::printf("%-7s %10s %10s %10s %10s %8s\n", "reader", "target/s", "sent/s", "sent", "received",
              "dropped");
  int index = 0;
  formats.insert(formats.begin(), "count");  // the baseline first
  for (const auto& format : formats) {
    double best = 0;
    for (double rate : rates) {
      const auto s = run_step(format, rate, seconds, bench_domain, dir, index++);
      std::printf("%-7s %10.0f %10.0f %10llu %10lld %8lld\n", format.c_str(), s.target_hz,
                  s.sent_hz, static_cast<unsigned long long>(s.sent), s.received, s.dropped);
      std::fflush(stdout);
      if (s.received == static_cast<long long>(s.sent)) best = std::max(best, s.sent_hz);
    }
    std::printf("%s: %s every sample up to %.0f msgs/s (of the rates tried)\n", format.c_str(),
                format == "count" ? "baseline (counting reader) received" : "recorded", best);
  }
  return 0;
}

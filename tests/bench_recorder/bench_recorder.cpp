// swarm-bench-recorder [--rates 10000,20000,...] [--seconds S] [--formats sqlite,mcap,both]
// [--quick] A writer in this process publishes RobotPose samples (pose-sized: 104 bytes of CDR) on
// rt/swarm/poses at each rate for S seconds. Two other processes read them over real DDS: the real
// swarm-recorder, and a baseline that only counts (this program with --counter). For each rate the
// table shows what each received; the recorder's sustained rate is the highest rate at which it
// recorded every sample sent, and the baseline's the highest at which it counted every one.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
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
  long long counted = -1, recorded = -1, dropped = -1;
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

Step run_step(const std::string& format, double rate, double seconds, int domain,
              const swarm::test::TempDir& dir, int index) {
  const std::string tag = format + "-" + std::to_string(index);
  const auto config =
      dir.write(tag + ".json", R"({"topics": ["poses"], "format": ")" + format + "\"}");
  const auto output = dir.file(tag + (format == "mcap" ? ".mcap" : ".sqlite"));
  const std::vector<std::string> env{"SWARM_DOMAIN=" + std::to_string(domain)};
  ChildProcess recorder({swarm::test::bin("swarm-recorder"), "--config", config, "--output", output,
                         "--log-level", "warn"},
                        env, dir.file(tag + "-recorder"));
  ChildProcess counter(
      {swarm::test::bin("swarm-bench-recorder"), "--counter", "--domain", std::to_string(domain)},
      env, dir.file(tag + "-counter"));
  swarm::dds::Participant p(bench_participant(domain, "bench-writer"));
  swarm::dds::Writer<swarm::msg::RobotPose> writer(p, swarm::dds::topics::kPoses);
  Step step;
  step.target_hz = rate;
  if (!writer.wait_for_readers(2, 20s)) {
    std::fprintf(stderr, "readers did not match: %s %s\n", recorder.err().c_str(),
                 counter.err().c_str());
    return step;
  }
  std::this_thread::sleep_for(500ms);  // both sides' discovery settled
  step.sent = publish(writer, rate, seconds, step.sent_hz);
  std::this_thread::sleep_for(1500ms);  // let the last samples land and one batch commit
  recorder.signal(SIGINT);
  counter.signal(SIGINT);
  recorder.wait(60s);
  counter.wait(20s);
  step.recorded = field(recorder.out(), "rt/swarm/poses");
  step.dropped = field(recorder.out(), "dropped");
  step.counted = field(counter.out(), "counted");
  if (step.recorded < 0) step.recorded = 0;
  return step;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-bench-recorder: the sustained rate swarm-recorder records pose-sized messages "
      "(RobotPose, 12 robots) over real DDS without loss, beside a reader process that only "
      "counts (the baseline), measured in the same run. Prints figures, asserts nothing."};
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
  std::printf("%-7s %10s %10s %10s %10s %10s %8s\n", "format", "target/s", "sent/s", "sent",
              "counted", "recorded", "dropped");
  int index = 0;
  for (const auto& format : formats) {
    double best_recorded = 0, best_counted = 0;
    for (double rate : rates) {
      const auto s = run_step(format, rate, seconds, bench_domain, dir, index++);
      std::printf("%-7s %10.0f %10.0f %10llu %10lld %10lld %8lld\n", format.c_str(), s.target_hz,
                  s.sent_hz, static_cast<unsigned long long>(s.sent), s.counted, s.recorded,
                  s.dropped);
      std::fflush(stdout);
      if (s.recorded == static_cast<long long>(s.sent))
        best_recorded = std::max(best_recorded, s.sent_hz);
      if (s.counted == static_cast<long long>(s.sent))
        best_counted = std::max(best_counted, s.sent_hz);
    }
    std::printf(
        "%s: recorded without loss up to %.0f msgs/s; the counting baseline received every "
        "sample up to %.0f msgs/s (of the rates tried)\n",
        format.c_str(), best_recorded, best_counted);
  }
  return 0;
}

// The sim backend: mocap-like poses of simulated robots. Until the sim gateway publishes ground
// truth, robots stand where the configuration puts them; afterwards their poses follow the ground
// truth, with optional Gaussian noise and dropouts like a real tracker's. Poses are stamped with
// the run's clock (idl/Common.idl): sim time when the sim gateway is the clock master.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>

#include "backends.hpp"
#include "swarm/core/error.hpp"
#include "swarm/core/random.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/service/clock.hpp"

namespace swarm::localization {
namespace {

class SimPoseSource : public PoseSource {
 public:
  SimPoseSource(const SimBackendConfig& config, swarm::dds::Participant& participant)
      : config_(config),
        rng_(config.seed),
        clock_(swarm::service::make_clock(config.clock, participant)) {
    for (const auto& r : config.robots) {
      poses_[r.id] = {r.x_mm, r.y_mm, r.heading_rad};
    }
    if (config.follow_ground_truth) {
      truth_ = std::make_unique<swarm::dds::Reader<swarm::msg::RobotPose>>(
          participant, swarm::dds::topics::kGroundTruth,
          [this](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
            on_ground_truth(p);
          });
    }
  }

  std::vector<swarm::msg::RobotPose> poll(std::int64_t wall_ns) override {
    (void)wall_ns;  // the run's clock stamps the poses, not the wall
    std::vector<swarm::msg::RobotPose> out;
    // Before the clock master's first ClockTick the run's clock has no time to give: no poses
    // then, rather than poses with a made-up stamp that several frames would share.
    if (!clock_->running()) return out;
    const std::int64_t stamp = run_clock_ns();
    std::lock_guard<std::mutex> lock(mutex_);
    ++frame_;
    for (const auto& [id, truth] : poses_) {
      if (config_.dropout_probability > 0 && uniform() < config_.dropout_probability) continue;
      swarm::msg::RobotPose p;
      p.robot_id(id);
      p.header().stamp_ns(stamp);
      p.source_stamp_ns(stamp);
      p.frame_number(frame_);
      p.x_mm(truth.x + gaussian(config_.noise_mm));
      p.y_mm(truth.y + gaussian(config_.noise_mm));
      p.heading_rad(std::remainder(truth.heading + gaussian(config_.heading_noise_rad), 2 * M_PI));
      p.quality(swarm::msg::POSE_OK);
      p.source("sim");
      out.push_back(std::move(p));
    }
    return out;
  }

  std::string name() const override { return "sim"; }
  std::string describe() const override {
    return std::to_string(config_.robots.size()) + " simulated robot(s)" +
           (config_.follow_ground_truth ? " following rt/swarm/sim/ground_truth"
                                        : " standing still");
  }
  std::uint64_t rejected() const override { return rejected_.load(); }

 private:
  struct Truth {
    double x, y, heading;
  };

  void on_ground_truth(const swarm::msg::RobotPose& p) {
    const auto& a = config_.arena;
    // A ground truth far outside the arena or not finite is a bug upstream: count and drop it.
    const double margin = 1000.0;
    if (!std::isfinite(p.x_mm()) || !std::isfinite(p.y_mm()) || !std::isfinite(p.heading_rad()) ||
        p.x_mm() < a.min_x_mm - margin || p.x_mm() > a.max_x_mm + margin ||
        p.y_mm() < a.min_y_mm - margin || p.y_mm() > a.max_y_mm + margin) {
      ++rejected_;
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    poses_[p.robot_id()] = {p.x_mm(), p.y_mm(), p.heading_rad()};
  }

  /// The run's clock, once it runs. A pose at its epoch (sim time 0) carries 1 ns, because a header
  /// stamp of 0 means "unstamped" to the service (pose_source.hpp), which would stamp it with wall
  /// time.
  std::int64_t run_clock_ns() const { return std::max<std::int64_t>(clock_->now_ns(), 1); }

  double uniform() { return swarm::core::uniform01(rng_); }
  double gaussian(double sigma) {
    if (sigma <= 0) return 0.0;
    return sigma * swarm::core::standard_normal(rng_);
  }

  SimBackendConfig config_;
  std::mt19937_64 rng_;
  std::unique_ptr<swarm::service::Clock> clock_;
  std::mutex mutex_;
  std::map<std::uint32_t, Truth> poses_;
  std::uint32_t frame_ = 0;
  std::atomic<std::uint64_t> rejected_{0};
  std::unique_ptr<swarm::dds::Reader<swarm::msg::RobotPose>> truth_;
};

}  // namespace

std::unique_ptr<PoseSource> make_sim_pose_source(const SimBackendConfig& config,
                                                 swarm::dds::Participant& participant) {
  return std::make_unique<SimPoseSource>(config, participant);
}

}  // namespace swarm::localization

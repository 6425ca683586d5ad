#include "swarm/dashboard/dashboard.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <iostream>
#include <mutex>
#include <vector>

#include "swarm/core/log_throttle.hpp"
#include "swarm/dashboard/bus.hpp"
#include "swarm/dashboard/decode.hpp"
#include "swarm/dashboard/page_protocol.hpp"
#include "swarm/dashboard/protocols.hpp"
#include "swarm/dashboard/run_model.hpp"
#include "swarm/dashboard/server.hpp"
#include "swarm/dashboard/world_view.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/stop_signal.hpp"

namespace swarm::dashboard {
namespace topics = swarm::dds::topics;

struct DashboardService::Impl {
  Impl(const DashboardConfig& config, const swarm::service::CommonOptions& common);
  ~Impl();
  void run();
  std::string url() const { return server_->url(); }

  void handle(BusRecord& record, BusBatch& forward);
  void publish_frame();
  std::vector<Outgoing> greeting();
  nlohmann::json stats() const;
  /// A page's replay command, onto rt/swarm/replay/command (the writer is made on the first one:
  /// a dashboard nobody steers a replay from writes nothing).
  void send_replay_command(const ReplayRequest& request);

  DashboardConfig config_;
  std::shared_ptr<spdlog::logger> log_ = spdlog::default_logger();
  swarm::service::StopSignal stop_;
  mutable std::mutex model_mutex_;
  RunModel model_;
  std::uint64_t world_sent_ = 0;
  std::uint64_t decoded_ = 0, undecodable_ = 0;
  nlohmann::json bus_drops_ = nlohmann::json::array();  // Bus::drops(), once a second
  bool bus_drops_fresh_ = false;                        // not yet in a frame
  swarm::LogThrottle problems_;                         // one kind per topic
  std::unique_ptr<Server> server_;
  std::unique_ptr<swarm::dds::Participant> participant_;
  std::unique_ptr<Bus> bus_;
  std::mutex replay_mutex_;
  std::unique_ptr<swarm::dds::Writer<swarm::msg::ReplayCommand>> replay_writer_;
  std::atomic<std::uint64_t> replay_commands_{0};
};

DashboardService::DashboardService(const DashboardConfig& config,
                                   const swarm::service::CommonOptions& common)
    : impl_(std::make_unique<Impl>(config, common)) {}
DashboardService::~DashboardService() = default;
void DashboardService::run() { impl_->run(); }
void DashboardService::stop() { impl_->stop_.request(); }
std::string DashboardService::url() const { return impl_->url(); }

DashboardService::Impl::Impl(const DashboardConfig& config,
                             const swarm::service::CommonOptions& common)
    : config_(config), stop_(common.duration_s), model_(config_.model) {
  if (!common.run_id.empty()) model_.follow_only(common.run_id);
  server_ = std::make_unique<Server>(
      config_.server,
      make_protocol_factory([this] { return greeting(); }, [this] { return stats(); },
                            [this](const ReplayRequest& r) { send_replay_command(r); }),
      log_);
  participant_ = std::make_unique<swarm::dds::Participant>(
      swarm::service::participant_options(common, 0, "swarm-dashboard"));
  bus_ = std::make_unique<Bus>(*participant_, config_.max_pending_samples);
}

DashboardService::Impl::~Impl() {
  bus_.reset();  // no more samples, then no more clients
  server_.reset();
  replay_writer_.reset();
}

void DashboardService::Impl::send_replay_command(const ReplayRequest& request) {
  std::lock_guard<std::mutex> lock(replay_mutex_);
  if (!replay_writer_) {
    replay_writer_ = std::make_unique<swarm::dds::Writer<swarm::msg::ReplayCommand>>(
        *participant_, topics::kReplayCommand);
    // The first command must not go out before the replay's reader has matched.
    replay_writer_->wait_for_readers(1, std::chrono::milliseconds(500));
  }
  swarm::msg::ReplayCommand c;
  c.header().stamp_ns(swarm::service::wall_ns());
  {
    std::lock_guard<std::mutex> model_lock(model_mutex_);
    c.header().run_id(model_.run_id());
  }
  c.command(request.first);
  c.value(request.second);
  c.from(("dashboard " + url().substr(0, url().find('?'))).substr(0, 64));
  if (replay_writer_->write(c)) ++replay_commands_;
  log_->info("replay command {} {} sent for run {}", static_cast<int>(request.first),
             request.second, c.header().run_id().to_string());
}

std::vector<Outgoing> DashboardService::Impl::greeting() {
  nlohmann::json world, snapshot;
  {
    std::lock_guard<std::mutex> lock(model_mutex_);
    world = model_.world();
    snapshot = model_.snapshot(swarm::service::wall_ns());
  }
  return {text_message(page_json(world)), text_message(page_json(snapshot))};
}

namespace {
std::uint64_t bus_lost(const nlohmann::json& topics) {
  std::uint64_t n = 0;
  for (const auto& t : topics) n += t.value("lost", std::uint64_t{0});
  return n;
}
}  // namespace

nlohmann::json DashboardService::Impl::stats() const {
  std::lock_guard<std::mutex> lock(model_mutex_);
  return {{"bus_received", bus_ ? bus_->received() : 0},
          {"bus_dropped", bus_ ? bus_->dropped() : 0},
          {"decoded", decoded_},
          {"undecodable", undecodable_},
          {"skipped_poses", model_.skipped_poses()},
          {"bus_lost", bus_lost(bus_drops_)},
          {"replay_commands", replay_commands_.load()},
          {"topics", bus_drops_},
          {"run_id", model_.run_id()}};
}

void DashboardService::Impl::handle(BusRecord& r, BusBatch& forward) {
  if (server_->forwarding()) {
    auto s = std::make_shared<BusSample>();
    s->channel_id = static_cast<std::uint32_t>(r.topic_index + 1);
    s->log_time_ns = static_cast<std::uint64_t>(r.receive_stamp_ns);
    s->cdr = r.cdr;
    forward.push_back(std::move(s));
  }
  const auto now = r.receive_stamp_ns;
  const std::string_view t = r.topic->name;  // all_topics() holds copies: compare names
  bool ok = true;
  auto apply = [&](auto decoded, auto&& use) {
    if (!decoded) {
      ok = false;
      return;
    }
    std::lock_guard<std::mutex> lock(model_mutex_);
    use(*decoded);
  };
  if (t == topics::kPoses.name) {
    apply(decode_cdr<swarm::msg::RobotPose>(r.cdr), [&](const auto& m) { model_.on_pose(m, now); });
  } else if (t == topics::kRobotStatus.name) {
    apply(decode_cdr<swarm::msg::RobotStatus>(r.cdr),
          [&](const auto& m) { model_.on_status(m, now); });
  } else if (t == topics::kRssi.name) {
    apply(decode_cdr<swarm::msg::RssiSample>(r.cdr),
          [&](const auto& m) { model_.on_rssi(m, now); });
  } else if (t == topics::kTargets.name) {
    apply(decode_cdr<swarm::msg::IterationTargets>(r.cdr),
          [&](const auto& m) { model_.on_targets(m); });
  } else if (t == topics::kPlans.name) {
    apply(decode_cdr<swarm::msg::IterationPlan>(r.cdr), [&](const auto& m) { model_.on_plan(m); });
  } else if (t == topics::kSwarmState.name) {
    apply(decode_cdr<swarm::msg::SwarmState>(r.cdr),
          [&](const auto& m) { model_.on_swarm_state(m); });
  } else if (t == topics::kBelief.name) {
    apply(decode_cdr<swarm::msg::Belief>(r.cdr), [&](const auto& m) { model_.on_belief(m); });
  } else if (t == topics::kReplayStatus.name) {
    apply(decode_cdr<swarm::msg::ReplayStatus>(r.cdr),
          [&](const auto& m) { model_.on_replay_status(m); });
  } else if (t == topics::kHealth.name) {
    apply(decode_cdr<swarm::msg::ServiceHealth>(r.cdr),
          [&](const auto& m) { model_.on_health(m, now); });
  } else if (t == topics::kClock.name) {
    apply(decode_cdr<swarm::msg::ClockTick>(r.cdr),
          [&](const auto& m) { model_.on_clock(m, now); });
  } else if (t == topics::kRunConfig.name) {
    if (auto rc = decode_cdr<swarm::msg::RunConfig>(r.cdr)) {
      // The field is built outside the lock: a survey-based field takes a moment.
      Truth truth;
      auto view = world_view(rc->config_json(), config_.field_grid_cells, &truth);
      if (view.contains("error")) log_->warn("{}", view["error"].get<std::string>());
      std::lock_guard<std::mutex> lock(model_mutex_);
      model_.on_run_config(*rc, std::move(view), std::move(truth));
      log_->info("run {}: following it", rc->header().run_id().to_string());
    } else {
      ok = false;
    }
  } else {
    return;  // ground truth and the belief grid: for Foxglove only
  }
  ++(ok ? decoded_ : undecodable_);
  if (!ok) {
    if (auto quiet = problems_.admit(t)) {
      log_->warn("{} undecodable sample(s), latest on {}{}", undecodable_, t,
                 swarm::LogThrottle::more(*quiet));
    }
  }
}

void DashboardService::Impl::publish_frame() {
  const auto now = swarm::service::wall_ns();
  std::string frame;
  bool new_world = false;
  {
    std::lock_guard<std::mutex> lock(model_mutex_);
    new_world = model_.world_version() != world_sent_;
    world_sent_ = model_.world_version();
    auto next = model_.next_frame(now);
    if (bus_drops_fresh_) {
      next["bus"] = bus_drops_;
      bus_drops_fresh_ = false;
    }
    frame = page_json(next);
  }
  // A new run: every page starts over from the new world and a snapshot.
  if (new_world) {
    for (auto& m : greeting()) server_->broadcast(m.data);
  }
  server_->broadcast(std::make_shared<const std::string>(std::move(frame)));
}

void DashboardService::Impl::run() {
  server_->start();
  std::cout << "swarm-dashboard: " << url() << std::endl;
  // The token goes to stdout only (the URL to open), never into the log file.
  const auto address = url().substr(0, url().find('?'));
  log_->info(
      "serving {}{} on domain {} (Foxglove WebSocket too; reading every topic, writing only the "
      "replay commands a page gives)",
      address, address.size() < url().size() ? " (token required)" : "", participant_->domain_id());
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / config_.frame_rate_hz));
  std::vector<BusRecord> batch;
  auto next = std::chrono::steady_clock::now() + period;
  auto drops_due = std::chrono::steady_clock::now();
  while (!stop_.requested()) {
    if (std::chrono::steady_clock::now() >= drops_due) {
      auto drops = bus_->drops();  // the readers belong to this thread
      std::lock_guard<std::mutex> lock(model_mutex_);
      bus_drops_ = std::move(drops);
      bus_drops_fresh_ = true;
      drops_due += std::chrono::seconds(1);
    }
    batch.clear();
    bus_->read_all_topics(server_->forwarding());
    bus_->drain(batch, next);
    BusBatch forward;
    for (auto& r : batch) handle(r, forward);
    if (!forward.empty()) server_->forward(std::move(forward));
    if (std::chrono::steady_clock::now() >= next) {
      publish_frame();
      next += period;
      if (next < std::chrono::steady_clock::now()) next = std::chrono::steady_clock::now() + period;
    }
  }
  const auto& s = server_->stats();
  log_->info(
      "stopping: {} sample(s) read, {} dropped on the bus; {} client(s) served, {} bad "
      "frame(s) refused, {} message(s) dropped for slow clients",
      bus_->received(), bus_->dropped(), s.clients_total.load(), s.rejected_frames.load(),
      s.dropped_messages.load());
}

}  // namespace swarm::dashboard

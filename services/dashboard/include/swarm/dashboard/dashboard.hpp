#pragma once
// swarm-dashboard as a service: the bus (read only), the run model, the server, and the loop
// that turns samples into the pages' frames at the frame rate on the service's own thread.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "swarm/core/log_throttle.hpp"
#include "swarm/dashboard/bus.hpp"
#include "swarm/dashboard/config.hpp"
#include "swarm/dashboard/page_protocol.hpp"
#include "swarm/dashboard/run_model.hpp"
#include "swarm/dashboard/server.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::dashboard {

class Dashboard {
 public:
  /// Binds the server first (a bad address or a port in use is an InputError before any DDS),
  /// then joins the domain.
  Dashboard(DashboardConfig config, const swarm::service::CommonOptions& common,
            std::shared_ptr<spdlog::logger> log);
  ~Dashboard();
  /// Serves until SIGINT/SIGTERM or the --duration deadline.
  void run(std::optional<double> duration_s);
  std::string url() const { return server_->url(); }

 private:
  void handle(BusRecord& record, BusBatch& forward);
  void publish_frame();
  std::vector<Outgoing> greeting();
  nlohmann::json stats() const;
  /// A page's replay command, onto rt/swarm/replay/command (the writer is made on the first one:
  /// a dashboard nobody steers a replay from writes nothing).
  void send_replay_command(const ReplayRequest& request);

  DashboardConfig config_;
  std::shared_ptr<spdlog::logger> log_;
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

/// Makes the protocol factory of the server: the page's protocol, and Foxglove's when built with
/// libs/foxglove (foxglove_protocol.cpp).
ProtocolFactory make_protocol_factory(std::function<std::vector<Outgoing>()> greeting,
                                      std::function<nlohmann::json()> extra_stats,
                                      std::function<void(const ReplayRequest&)> replay = {});
/// Whether this build speaks the Foxglove WebSocket protocol.
bool foxglove_enabled();

}  // namespace swarm::dashboard

#pragma once
// swarm-dashboard as a service: the bus (read only: services/dashboard/src/bus.cpp), the run
// model and the server (libs/dashboard), and the loop that turns samples into the pages' frames
// at the frame rate on the service's own thread. It takes no ServiceContext: that would publish
// health, and a dashboard writes nothing but the replay commands a page gives (in a secured run
// it joins as the read-only monitor role, which may not write health).
#include <memory>
#include <string>

#include "swarm/dashboard/config.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::dashboard {

class DashboardService {
 public:
  /// Binds the server first (a bad address or a port in use is an InputError before any DDS),
  /// then joins the domain.
  DashboardService(const DashboardConfig& config, const swarm::service::CommonOptions& common);
  ~DashboardService();
  DashboardService(const DashboardService&) = delete;
  DashboardService& operator=(const DashboardService&) = delete;

  /// Prints the URL on stdout (the token, when there is one, goes there and never into the log),
  /// then serves until stop(), SIGINT/SIGTERM or the --duration deadline.
  void run();
  /// From any thread.
  void stop();
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm::dashboard

#pragma once
// Receives the Vicon Tracker UDP object stream with Boost.Asio and hands each robot pose and each
// staleness change to callbacks. All logic is in ViconTracker; this adds the socket, the receive
// stamp (injected clock, system_clock by default) and a periodic check() timer.
// Callbacks run on the io_context's thread and must not throw (an exception is caught and logged).
#include <array>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <functional>
#include <memory>

#include "swarm/devices/vicon_tracker.hpp"

namespace swarm::devices {

class ViconReceiver {
 public:
  using PoseHandler = std::function<void(const TrackedPose&)>;
  using StaleHandler = std::function<void(const StalenessChange&)>;

  /// Binds bind_address:port at once; throws InputError for a bad configuration or address and
  /// boost::system::system_error if the port cannot be bound.
  ViconReceiver(boost::asio::io_context& io, ViconConfig config, LogFn log = {},
                ClockFn clock = system_now_ns);
  ~ViconReceiver();
  ViconReceiver(const ViconReceiver&) = delete;
  ViconReceiver& operator=(const ViconReceiver&) = delete;

  /// Starts receiving; handlers may be empty.
  void start(PoseHandler on_pose, StaleHandler on_stale = {});
  /// Stops receiving and the check timer (also done by the destructor).
  void stop();

  /// The bound port (useful with port 0).
  std::uint16_t local_port() const;
  const ViconTracker& tracker() const { return tracker_; }

 private:
  void receive();
  void schedule_check();

  boost::asio::ip::udp::socket socket_;
  boost::asio::steady_timer timer_;
  ViconTracker tracker_;
  LogFn log_;
  ClockFn clock_;
  PoseHandler on_pose_;
  StaleHandler on_stale_;
  std::array<std::uint8_t, 65536> buffer_{};
  boost::asio::ip::udp::endpoint sender_;
  bool running_ = false;
};

}  // namespace swarm::devices

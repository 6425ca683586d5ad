#include "swarm/devices/vicon_receiver.hpp"

#include <boost/asio/ip/address.hpp>
#include <chrono>
#include <exception>

#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace asio = boost::asio;
using asio::ip::udp;

namespace {
udp::endpoint endpoint_of(const ViconConfig& c) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(c.bind_address, ec);
  if (ec) throw_input_error("vicon config", "bind_address", "is not an IP address", c.bind_address);
  return udp::endpoint(address, c.port);
}
}  // namespace

ViconReceiver::ViconReceiver(asio::io_context& io, ViconConfig config, LogFn log, ClockFn clock)
    : socket_(io),
      timer_(io),
      tracker_(config, log),
      log_(std::move(log)),
      clock_(std::move(clock)) {
  const udp::endpoint ep = endpoint_of(config);
  socket_.open(ep.protocol());
  socket_.set_option(asio::socket_base::reuse_address(true));
  socket_.bind(ep);
}

ViconReceiver::~ViconReceiver() { stop(); }

std::uint16_t ViconReceiver::local_port() const { return socket_.local_endpoint().port(); }

void ViconReceiver::start(PoseHandler on_pose, StaleHandler on_stale) {
  on_pose_ = std::move(on_pose);
  on_stale_ = std::move(on_stale);
  running_ = true;
  receive();
  schedule_check();
}

void ViconReceiver::stop() {
  running_ = false;
  boost::system::error_code ec;
  socket_.cancel(ec);
  timer_.cancel();
}

void ViconReceiver::receive() {
  socket_.async_receive_from(
      asio::buffer(buffer_), sender_, [this](const boost::system::error_code& ec, std::size_t n) {
        if (!running_ || ec == asio::error::operation_aborted) return;
        if (ec) {
          log_to(log_, LogLevel::kWarn, "vicon: receive failed: " + ec.message());
        } else {
          const auto out = tracker_.on_datagram(buffer_.data(), n, clock_());
          try {
            if (on_stale_) {
              for (const auto& c : out.changes) on_stale_(c);
            }
            if (on_pose_) {
              for (const auto& p : out.poses) on_pose_(p);
            }
          } catch (const std::exception& e) {
            log_to(log_, LogLevel::kError, std::string("vicon: handler threw: ") + e.what());
          }
        }
        receive();
      });
}

void ViconReceiver::schedule_check() {
  timer_.expires_after(
      std::chrono::nanoseconds(static_cast<long long>(tracker_.config().check_period_s * 1e9)));
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!running_ || ec) return;
    const auto changes = tracker_.check(clock_());
    try {
      if (on_stale_) {
        for (const auto& c : changes) on_stale_(c);
      }
    } catch (const std::exception& e) {
      log_to(log_, LogLevel::kError, std::string("vicon: handler threw: ") + e.what());
    }
    schedule_check();
  });
}

}  // namespace swarm::devices

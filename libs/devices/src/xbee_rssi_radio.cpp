#include "swarm/devices/xbee_rssi_radio.hpp"

#include <chrono>

namespace swarm::devices {

// How often timeouts are checked while a measurement runs.
constexpr std::chrono::milliseconds kPollPeriod{5};

XbeeRssiRadio::XbeeRssiRadio(boost::asio::io_context& io, const SerialConfig& serial,
                             RssiConfig rssi, LogFn log, ClockFn clock)
    : link_(io, serial, log), sampler_(rssi, link_, log), timer_(io), clock_(std::move(clock)) {}

XbeeRssiRadio::~XbeeRssiRadio() { close(); }

void XbeeRssiRadio::start() {
  link_.start([this](const codecs::Bytes& fd) { sampler_.on_frame(fd, clock_()); });
}

void XbeeRssiRadio::measure(int n, RssiSampler::Done done) {
  sampler_.request(n, clock_(), std::move(done));
  if (!polling_) schedule_poll();
}

void XbeeRssiRadio::close() {
  timer_.cancel();
  polling_ = false;
  link_.close();
}

void XbeeRssiRadio::schedule_poll() {
  polling_ = true;
  timer_.expires_after(kPollPeriod);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec) return;  // cancelled: close() has reset polling_ (and *this may be gone)
    sampler_.poll(clock_());
    if (sampler_.busy()) {
      schedule_poll();
    } else {
      polling_ = false;
    }
  });
}

}  // namespace swarm::devices

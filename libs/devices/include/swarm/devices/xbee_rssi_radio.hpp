#pragma once
// The rssi service's xbee backend without DDS: an XbeeSerialLink feeding an RssiSampler, with a
// timer for its timeouts. measure() runs on the io_context's thread.
#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <memory>

#include "swarm/devices/rssi_sampler.hpp"
#include "swarm/devices/xbee_serial.hpp"

namespace swarm::devices {

class XbeeRssiRadio {
 public:
  /// Opens the port; throws as XbeeSerialLink and RssiSampler do.
  XbeeRssiRadio(boost::asio::io_context& io, const SerialConfig& serial, RssiConfig rssi,
                LogFn log = {}, ClockFn clock = system_now_ns);
  ~XbeeRssiRadio();

  /// Starts reading the port.
  void start();
  /// Collects n readings (n <= 0: the configured count); `done` runs on the io thread, once.
  /// Call from the io thread (boost::asio::post it otherwise).
  void measure(int n, RssiSampler::Done done);
  void close();

  const RssiStats& stats() const { return sampler_.stats(); }
  const codecs::xbee::ParserStats& link_stats() const { return link_.stats(); }

 private:
  void schedule_poll();

  XbeeSerialLink link_;
  RssiSampler sampler_;
  boost::asio::steady_timer timer_;
  ClockFn clock_;
  bool polling_ = false;
};

}  // namespace swarm::devices

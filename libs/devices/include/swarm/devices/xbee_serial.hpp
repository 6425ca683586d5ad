#pragma once
// An XBee on a serial port (Boost.Asio serial_port): device, baud and API mode from the
// configuration; frames in through a callback, frames out through FramePort.
#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <memory>
#include <string>

#include "swarm/devices/frame_channel.hpp"

namespace swarm {
class ConfigNode;
}

namespace swarm::devices {

struct SerialConfig {
  std::string device;  // e.g. /dev/ttyUSB0
  unsigned baud = 9600;
  codecs::ApiMode api_mode = codecs::ApiMode::kUnescaped;  // XBee AP=1 or AP=2
};

/// {"device": "/dev/ttyUSB0", "baud": 9600, "api_mode": 2}; throws InputError.
SerialConfig parse_serial_config(const ConfigNode& node);

class XbeeSerialLink : public FramePort {
 public:
  using FrameHandler = FrameChannel<boost::asio::serial_port>::FrameHandler;
  /// Opens and configures the port (8N1, no flow control). Throws InputError for an unsupported
  /// baud rate and std::runtime_error naming the device if it cannot be opened.
  XbeeSerialLink(boost::asio::io_context& io, const SerialConfig& config, LogFn log = {});
  ~XbeeSerialLink() override;

  void start(FrameHandler on_frame);
  void send_frame_data(const codecs::Bytes& frame_data) override;
  void close();
  const codecs::xbee::ParserStats& stats() const { return channel_->stats(); }
  const SerialConfig& config() const { return config_; }

 private:
  SerialConfig config_;
  std::shared_ptr<FrameChannel<boost::asio::serial_port>> channel_;
};

}  // namespace swarm::devices

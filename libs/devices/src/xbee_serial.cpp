#include "swarm/devices/xbee_serial.hpp"

#include <stdexcept>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::devices {
namespace asio = boost::asio;

namespace {
bool supported_baud(unsigned b) {
  for (unsigned ok : {1200u, 2400u, 4800u, 9600u, 19200u, 38400u, 57600u, 115200u, 230400u}) {
    if (b == ok) return true;
  }
  return false;
}
}  // namespace

SerialConfig parse_serial_config(const ConfigNode& node) {
  node.reject_unknown_keys({"device", "baud", "api_mode"});
  SerialConfig c;
  c.device = node.string("device", std::nullopt);
  c.baud = static_cast<unsigned>(node.integer("baud", 9600, 1200, 230400));
  if (!supported_baud(c.baud)) node.fail("baud", "must be a standard XBee rate (1200..230400)");
  const auto mode = node.integer("api_mode", 1, 1, 2);
  c.api_mode = mode == 2 ? codecs::ApiMode::kEscaped : codecs::ApiMode::kUnescaped;
  return c;
}

XbeeSerialLink::XbeeSerialLink(asio::io_context& io, const SerialConfig& config, LogFn log)
    : config_(config) {
  if (!supported_baud(config.baud)) {
    throw_input_error("xbee serial", "baud", "must be a standard XBee rate",
                      std::to_string(config.baud));
  }
  asio::serial_port port(io);
  boost::system::error_code ec;
  port.open(config.device, ec);
  if (ec)
    throw std::runtime_error("cannot open serial port " + config.device + ": " + ec.message());
  using sp = asio::serial_port_base;
  port.set_option(sp::baud_rate(config.baud), ec);
  if (!ec) port.set_option(sp::character_size(8), ec);
  if (!ec) port.set_option(sp::parity(sp::parity::none), ec);
  if (!ec) port.set_option(sp::stop_bits(sp::stop_bits::one), ec);
  if (!ec) port.set_option(sp::flow_control(sp::flow_control::none), ec);
  if (ec)
    throw std::runtime_error("cannot configure serial port " + config.device + ": " + ec.message());
  channel_ = std::make_shared<FrameChannel<asio::serial_port>>(
      std::move(port), config.api_mode, "xbee " + config.device, std::move(log));
}

XbeeSerialLink::~XbeeSerialLink() { close(); }

void XbeeSerialLink::start(FrameHandler on_frame) { channel_->start(std::move(on_frame)); }

void XbeeSerialLink::send_frame_data(const codecs::Bytes& frame_data) {
  channel_->send_frame_data(frame_data);
}

void XbeeSerialLink::close() {
  if (channel_) channel_->close();
}

}  // namespace swarm::devices

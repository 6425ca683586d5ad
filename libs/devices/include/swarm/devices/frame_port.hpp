#pragma once
// Where XBee frame data goes out: the serial link, a pseudo-terminal, or a test's recorder.
// Libraries that speak XBee (RssiSampler, RobotCommander) only see this, so they run without a
// port.
#include "swarm/codecs/xbee_frame.hpp"

namespace swarm::devices {

class FramePort {
 public:
  virtual ~FramePort() = default;
  /// Queues one frame's frame data (type byte first); the port adds framing and escaping.
  /// Never throws and never blocks.
  virtual void send_frame_data(const codecs::Bytes& frame_data) = 0;
};

}  // namespace swarm::devices

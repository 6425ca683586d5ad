#pragma once
// A FramePort that records what a library sends, for tests without a serial port.
#include <vector>

#include "swarm/devices/frame_port.hpp"

namespace swarm::devices::testing {

struct RecordingPort : FramePort {
  std::vector<codecs::Bytes> sent;
  void send_frame_data(const codecs::Bytes& fd) override { sent.push_back(fd); }
  codecs::ApiFrame last() const { return codecs::decode_frame_data(sent.back()).value; }
};

inline codecs::Bytes frame_data(const codecs::ApiFrame& f) { return codecs::encode_frame_data(f); }

}  // namespace swarm::devices::testing

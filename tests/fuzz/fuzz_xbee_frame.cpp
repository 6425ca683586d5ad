// Fuzzes the XBee frame layer: the stream reader (both API modes, uneven chunks), the single-frame
// decoder and the typed frame-data decoder. Checks: no crash, every good frame re-encodes to the
// same frame data, and in AP=2 the firmware-sized parser (100 bytes) agrees with the host one.
#include <cstdint>
#include <cstdlib>

#include "swarm/codecs/xbee_frame.hpp"

namespace {
using namespace swarm::codecs;

void check_frame_data(const Bytes& fd, ApiMode mode) {
  if (fd.empty()) std::abort();
  // The frame data re-encodes into a frame that decodes to itself.
  const Bytes wire = encode_frame(fd, mode);
  const auto back = decode_frame(wire, mode);
  if (!back.ok() || back.value != fd) std::abort();
  const auto typed = decode_frame_data(fd);
  if (typed.ok() && encode_frame_data(typed.value) != fd) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const ApiMode mode = (data[0] & 1) ? ApiMode::kEscaped : ApiMode::kUnescaped;
  const std::size_t chunk = 1 + (data[0] >> 1);
  ++data;
  --size;

  FrameReader reader(mode);
  swarm::codecs::xbee::FrameParser<100> small(mode);
  std::uint32_t small_frames = 0;
  std::uint32_t host_small_frames = 0;
  for (std::size_t i = 0; i < size; i += chunk) {
    const std::size_t n = (size - i < chunk) ? size - i : chunk;
    reader.feed(data + i, n, [&](const Bytes& fd) {
      check_frame_data(fd, mode);
      if (fd.size() <= 100) ++host_small_frames;
    });
    for (std::size_t k = 0; k < n; ++k) small_frames += small.feed(data[i + k]) ? 1u : 0u;
  }
  // In AP=2 every frame starts at a raw 7E, so a frame too long for the firmware-sized parser
  // cannot hide a shorter one: both parsers must see exactly the same frames of <= 100 bytes.
  if (mode == ApiMode::kEscaped && small_frames != host_small_frames) std::abort();

  const auto single = decode_frame(data, size, mode);
  if (single.ok()) check_frame_data(single.value, mode);
  (void)decode_frame_data(data, size);
  return 0;
}

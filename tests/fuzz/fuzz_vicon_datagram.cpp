// Fuzzes the Vicon object-stream decoder: any bytes must give a value or a reason, never a crash;
// whatever decodes must re-encode and decode to the same objects.
#include <cstdint>
#include <cstdlib>

#include "swarm/codecs/vicon_datagram.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace swarm::codecs;
  const auto d = decode_vicon_datagram(data, size);
  if (!d.ok()) {
    if (!d.value.objects.empty()) std::abort();
    return 0;
  }
  const auto enc = encode_vicon_datagram(d.value.frame_number, d.value.objects);
  if (!enc.ok()) std::abort();  // decoded names are <= 24 bytes without NUL: always encodable
  const auto again = decode_vicon_datagram(enc.value.data(), enc.value.size());
  if (!again.ok() || again.value.frame_number != d.value.frame_number ||
      again.value.objects.size() != d.value.objects.size()) {
    std::abort();
  }
  for (std::size_t i = 0; i < d.value.objects.size(); ++i) {
    const auto& a = d.value.objects[i];
    const auto& b = again.value.objects[i];
    if (a.name != b.name || a.translation_mm != b.translation_mm ||
        a.rotation_rad != b.rotation_rad) {
      std::abort();
    }
  }
  return 0;
}

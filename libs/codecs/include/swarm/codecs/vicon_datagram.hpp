#pragma once
// Vicon Tracker "UDP Object Stream" datagrams (see /work/shared/guides/protocols.md):
// little-endian, packed; uint32 frame number, uint8 item count, then items of
// { uint8 id, uint16 data size, data }. Item id 0 is an object: char[24] name (NUL-padded),
// float64 translation x, y, z (mm), float64 rotation x, y, z (rad, Euler XYZ).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "swarm/codecs/decode_error.hpp"

namespace swarm::codecs {

inline constexpr std::size_t kViconHeaderBytes = 5;
inline constexpr std::size_t kViconItemHeaderBytes = 3;
inline constexpr std::uint16_t kViconObjectDataBytes = 72;
inline constexpr std::size_t kViconNameBytes = 24;
/// A datagram larger than this cannot be a UDP/IPv4 payload.
inline constexpr std::size_t kViconMaxDatagramBytes = 65507;
inline constexpr std::uint8_t kViconObjectItemId = 0;

struct ViconObject {
  std::string name;  // up to 24 bytes, no NUL
  std::array<double, 3> translation_mm{};
  std::array<double, 3> rotation_rad{};  // Euler XYZ; a ground robot's heading is [2]
};

struct ViconDatagram {
  std::uint32_t frame_number = 0;
  std::vector<ViconObject> objects;      // objects with finite values, in datagram order
  std::uint32_t skipped_items = 0;       // items with an id other than 0 (skipped as documented)
  std::uint32_t non_finite_objects = 0;  // objects dropped for a NaN or infinite value
};

/// Decodes one datagram. Errors: kEmpty (0 bytes), kTruncated (shorter than its header or items
/// declare), kOversized (> kViconMaxDatagramBytes), kBadLength (an object item whose data size is
/// not 72), kTrailingBytes (bytes after the declared items).
Decoded<ViconDatagram> decode_vicon_datagram(const std::uint8_t* data, std::size_t size);

/// Encodes a datagram of object items. Errors: kBadValue for a name longer than 24 bytes or
/// containing a NUL, or more than 255 objects.
Decoded<std::vector<std::uint8_t>> encode_vicon_datagram(std::uint32_t frame_number,
                                                         const std::vector<ViconObject>& objects);

}  // namespace swarm::codecs

#pragma once
// Host-side XBee API frames: the five frame types the project uses as typed structs, encoders and
// decoders of their frame data, whole-frame encode/decode (escaping included) and a stream reader.
// Built on xbee_core.hpp, which the robot firmware shares.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <variant>
#include <vector>

#include "swarm/codecs/decode_error.hpp"
#include "swarm/codecs/xbee_core.hpp"

namespace swarm::codecs {

using xbee::ApiMode;
using Bytes = std::vector<std::uint8_t>;

/// Largest frame data the host accepts (the XBee ZB payload limit is far below this).
inline constexpr std::size_t kXbeeMaxFrameData = 512;

inline constexpr std::uint64_t kXbeeBroadcast64 = 0x000000000000FFFFull;
inline constexpr std::uint64_t kXbeeCoordinator64 = 0;

/// 0x08 local AT command.
struct AtCommand {
  std::uint8_t frame_id = 0;
  std::array<char, 2> command{{'D', 'B'}};
  Bytes parameter;
};

/// 0x88 AT command response. status 0 OK, 1 error, 2 bad command, 3 bad parameter.
struct AtCommandResponse {
  std::uint8_t frame_id = 0;
  std::array<char, 2> command{{'D', 'B'}};
  std::uint8_t status = 0;
  Bytes data;
};

/// 0x10 transmit request.
struct TransmitRequest {
  std::uint8_t frame_id = 0;
  std::uint64_t destination64 = 0;
  std::uint16_t destination16 = xbee::kUnknownAddress16;
  std::uint8_t radius = 0;
  std::uint8_t options = 0;
  Bytes data;
};

/// 0x8B transmit status. delivery_status 0 = success, 0x21 = network ACK failure, ...
struct TransmitStatus {
  std::uint8_t frame_id = 0;
  std::uint16_t destination16 = xbee::kUnknownAddress16;
  std::uint8_t retries = 0;
  std::uint8_t delivery_status = 0;
  std::uint8_t discovery_status = 0;
};

/// 0x90 receive packet.
struct ReceivePacket {
  std::uint64_t source64 = 0;
  std::uint16_t source16 = xbee::kUnknownAddress16;
  std::uint8_t options = 0;
  Bytes data;
};

inline constexpr std::uint8_t kDeliverySuccess = 0x00;
inline constexpr std::uint8_t kDeliveryNetworkAckFailure = 0x21;
inline constexpr std::uint8_t kDeliveryAddressNotFound = 0x24;

using ApiFrame =
    std::variant<AtCommand, AtCommandResponse, TransmitRequest, TransmitStatus, ReceivePacket>;

/// Frame data (type byte first) of a typed frame.
Bytes encode_frame_data(const ApiFrame& frame);
/// Typed frame from frame data. Errors: kEmpty, kUnknownType, kTruncated (shorter than the type's
/// fixed fields), kTrailingBytes (a transmit status longer than its 7 bytes).
Decoded<ApiFrame> decode_frame_data(const std::uint8_t* data, std::size_t size);
inline Decoded<ApiFrame> decode_frame_data(const Bytes& data) {
  return decode_frame_data(data.data(), data.size());
}

/// Whole frame around frame data (7E, length, data, checksum), escaped in API mode 2.
/// Empty frame data or more than kXbeeMaxFrameData bytes give an empty result.
Bytes encode_frame(const Bytes& frame_data, ApiMode mode);
inline Bytes encode_frame(const ApiFrame& frame, ApiMode mode) {
  return encode_frame(encode_frame_data(frame), mode);
}
/// Exactly one whole frame -> its frame data.
Decoded<Bytes> decode_frame(const std::uint8_t* data, std::size_t size, ApiMode mode);
inline Decoded<Bytes> decode_frame(const Bytes& data, ApiMode mode) {
  return decode_frame(data.data(), data.size(), mode);
}

/// Stream reader: bytes in any chunking, one callback per good frame with its frame data;
/// everything else is counted in stats() and dropped.
class FrameReader {
 public:
  using FrameHandler = std::function<void(const Bytes& frame_data)>;
  explicit FrameReader(ApiMode mode) : parser_(mode) {}
  void feed(const std::uint8_t* data, std::size_t size, const FrameHandler& on_frame);
  /// Abandons a partial frame (counted as truncated).
  void flush() { parser_.flush(); }
  const xbee::ParserStats& stats() const { return parser_.stats(); }
  ApiMode mode() const { return parser_.mode(); }

 private:
  xbee::FrameParser<kXbeeMaxFrameData> parser_;
  Bytes scratch_;
};

/// Name of a frame type byte for logs ("transmit status").
const char* frame_type_name(std::uint8_t type);

}  // namespace swarm::codecs

#pragma once
// The reason a host-side codec rejected its input. Codecs never throw: they return a result that
// carries one of these, and callers count and drop what was rejected.
#include <cstdint>
#include <string_view>

#include "swarm/codecs/xbee_core.hpp"

namespace swarm::codecs {

enum class DecodeError : std::uint8_t {
  kNone = 0,
  kTruncated,      // input ends before the declared content does
  kOversized,      // input (or a declared length) larger than the format allows
  kBadChecksum,    // checksum mismatch
  kBadStart,       // XBee: first byte is not 7E
  kEmpty,          // nothing to decode (zero length)
  kBadEscape,      // XBee AP=2: invalid escape sequence
  kTrailingBytes,  // bytes left over after the declared content
  kUnknownType,    // a type byte this codec does not know
  kBadLength,      // a declared size that is wrong for its type (Vicon item size, XBee field)
  kBadValue,       // a field outside its allowed range (names too long, too many objects)
};

constexpr std::string_view decode_error_name(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kTruncated:
      return "truncated";
    case DecodeError::kOversized:
      return "oversized";
    case DecodeError::kBadChecksum:
      return "bad checksum";
    case DecodeError::kBadStart:
      return "bad start byte";
    case DecodeError::kEmpty:
      return "empty";
    case DecodeError::kBadEscape:
      return "bad escape";
    case DecodeError::kTrailingBytes:
      return "trailing bytes";
    case DecodeError::kUnknownType:
      return "unknown type";
    case DecodeError::kBadLength:
      return "bad length";
    case DecodeError::kBadValue:
      return "bad value";
  }
  return "unknown";
}

/// The host enum for an error of the shared XBee core.
constexpr DecodeError from_frame_error(xbee::FrameError e) {
  switch (e) {
    case xbee::FrameError::kNone:
      return DecodeError::kNone;
    case xbee::FrameError::kTruncated:
      return DecodeError::kTruncated;
    case xbee::FrameError::kOversized:
      return DecodeError::kOversized;
    case xbee::FrameError::kBadChecksum:
      return DecodeError::kBadChecksum;
    case xbee::FrameError::kBadStart:
      return DecodeError::kBadStart;
    case xbee::FrameError::kEmpty:
      return DecodeError::kEmpty;
    case xbee::FrameError::kBadEscape:
      return DecodeError::kBadEscape;
    case xbee::FrameError::kTrailingBytes:
      return DecodeError::kTrailingBytes;
    case xbee::FrameError::kBufferTooSmall:
      return DecodeError::kOversized;
  }
  return DecodeError::kBadValue;
}

/// A decoded value or the reason there is none. `value` is default-constructed on error.
template <typename T>
struct Decoded {
  DecodeError error = DecodeError::kNone;
  T value{};
  bool ok() const { return error == DecodeError::kNone; }
};

}  // namespace swarm::codecs

#pragma once
// XBee API frame core: checksum, API mode 2 escaping, a byte-at-a-time frame parser and the two
// frame layouts the robot firmware needs (0x90 receive packet, 0x10 transmit request).
//
// Shared by the host library (swarm_codecs wraps it with std::vector) and the Shield-Bot firmware,
// so it is written in the subset both g++ and avr-g++ 5.4 (-std=gnu++11) accept: no STL, no
// exceptions, no heap, fixed-size buffers, no C++14 constexpr. One test suite covers both sides.
//
// Frame: 7E | length (big-endian, counts frame data) | frame data | checksum
// checksum = 0xFF - (sum of frame data & 0xFF). In API mode 2 every byte after the start byte that
// is 7E, 7D, 11 or 13 is sent as 7D, byte ^ 0x20; length and checksum are over unescaped bytes.
#include <stddef.h>
#include <stdint.h>

namespace swarm {
namespace codecs {
namespace xbee {

const uint8_t kStartByte = 0x7E;
const uint8_t kEscapeByte = 0x7D;
const uint8_t kXon = 0x11;
const uint8_t kXoff = 0x13;
const uint8_t kEscapeXor = 0x20;

// Frame types (first byte of the frame data).
const uint8_t kAtCommand = 0x08;
const uint8_t kAtCommandResponse = 0x88;
const uint8_t kTransmitRequest = 0x10;
const uint8_t kTransmitStatus = 0x8B;
const uint8_t kReceivePacket = 0x90;

// Fixed parts of the frame data, type byte included.
const uint8_t kTransmitRequestHeaderBytes = 14;  // type, id, dest64, dest16, radius, options
const uint8_t kReceivePacketHeaderBytes = 12;    // type, src64, src16, options
const uint16_t kUnknownAddress16 = 0xFFFE;

enum class ApiMode : uint8_t { kUnescaped = 1, kEscaped = 2 };

/// Why a frame was rejected. kNone means a good frame.
enum class FrameError : uint8_t {
  kNone = 0,
  kTruncated,       // input ended (or a new start byte came, AP=2) before the frame was complete
  kOversized,       // declared length larger than the receiver's buffer
  kBadChecksum,     // (sum + checksum) & 0xFF != 0xFF
  kBadStart,        // first byte is not 7E
  kEmpty,           // declared length 0
  kBadEscape,       // 7D followed by a byte that does not unescape to 7E/7D/11/13
  kTrailingBytes,   // bytes after the checksum (single-frame decode only)
  kBufferTooSmall,  // encoder output buffer too small
};

inline const char* frame_error_name(FrameError e) {
  switch (e) {
    case FrameError::kNone:
      return "none";
    case FrameError::kTruncated:
      return "truncated";
    case FrameError::kOversized:
      return "oversized";
    case FrameError::kBadChecksum:
      return "bad checksum";
    case FrameError::kBadStart:
      return "bad start byte";
    case FrameError::kEmpty:
      return "empty frame";
    case FrameError::kBadEscape:
      return "bad escape";
    case FrameError::kTrailingBytes:
      return "trailing bytes";
    case FrameError::kBufferTooSmall:
      return "buffer too small";
  }
  return "unknown";
}

inline bool needs_escape(uint8_t b) {
  return b == kStartByte || b == kEscapeByte || b == kXon || b == kXoff;
}

inline uint8_t frame_checksum(const uint8_t* data, size_t size) {
  uint8_t sum = 0;
  for (size_t i = 0; i < size; ++i) sum = static_cast<uint8_t>(sum + data[i]);
  return static_cast<uint8_t>(0xFF - sum);
}

/// Largest encoded size of a frame with `data_size` bytes of frame data.
inline size_t max_encoded_size(size_t data_size) { return 1 + 2 * (data_size + 3); }

namespace detail {
inline bool put(uint8_t b, bool escape, uint8_t* out, size_t capacity, size_t* pos) {
  if (escape && needs_escape(b)) {
    if (*pos + 2 > capacity) return false;
    out[(*pos)++] = kEscapeByte;
    out[(*pos)++] = static_cast<uint8_t>(b ^ kEscapeXor);
    return true;
  }
  if (*pos + 1 > capacity) return false;
  out[(*pos)++] = b;
  return true;
}
}  // namespace detail

/// Writes one frame around `data` into `out`; returns the bytes written, 0 if `data` is empty,
/// longer than 0xFFFF or `out` is too small (max_encoded_size() is always enough).
inline size_t encode_frame(const uint8_t* data, size_t size, ApiMode mode, uint8_t* out,
                           size_t capacity) {
  if (size == 0 || size > 0xFFFF || capacity < 1) return 0;
  const bool esc = mode == ApiMode::kEscaped;
  size_t pos = 0;
  out[pos++] = kStartByte;
  bool ok = detail::put(static_cast<uint8_t>(size >> 8), esc, out, capacity, &pos) &&
            detail::put(static_cast<uint8_t>(size & 0xFF), esc, out, capacity, &pos);
  for (size_t i = 0; ok && i < size; ++i) ok = detail::put(data[i], esc, out, capacity, &pos);
  ok = ok && detail::put(frame_checksum(data, size), esc, out, capacity, &pos);
  return ok ? pos : 0;
}

namespace detail {
// Next unescaped byte of a single frame starting at in[*pos].
inline FrameError next_byte(const uint8_t* in, size_t size, size_t* pos, bool esc, uint8_t* b) {
  if (*pos >= size) return FrameError::kTruncated;
  uint8_t c = in[(*pos)++];
  if (!esc) {
    *b = c;
    return FrameError::kNone;
  }
  if (c == kStartByte) return FrameError::kTruncated;  // a new frame began inside this one
  if (c == kEscapeByte) {
    if (*pos >= size) return FrameError::kTruncated;
    c = static_cast<uint8_t>(in[(*pos)++] ^ kEscapeXor);
    if (!needs_escape(c)) return FrameError::kBadEscape;
  }
  *b = c;
  return FrameError::kNone;
}
}  // namespace detail

/// Decodes exactly one frame occupying all of `in`; the unescaped frame data goes to `out`
/// (capacity bytes) and its length to *out_size.
inline FrameError decode_frame(const uint8_t* in, size_t size, ApiMode mode, uint8_t* out,
                               size_t capacity, size_t* out_size) {
  *out_size = 0;
  if (size == 0) return FrameError::kTruncated;
  if (in[0] != kStartByte) return FrameError::kBadStart;
  const bool esc = mode == ApiMode::kEscaped;
  size_t pos = 1;
  uint8_t hi = 0, lo = 0;
  FrameError e = detail::next_byte(in, size, &pos, esc, &hi);
  if (e == FrameError::kNone) e = detail::next_byte(in, size, &pos, esc, &lo);
  if (e != FrameError::kNone) return e;
  const size_t length = (static_cast<size_t>(hi) << 8) | lo;
  if (length == 0) return FrameError::kEmpty;
  if (length > capacity) return FrameError::kOversized;
  uint8_t sum = 0;
  for (size_t i = 0; i < length; ++i) {
    e = detail::next_byte(in, size, &pos, esc, &out[i]);
    if (e != FrameError::kNone) return e;
    sum = static_cast<uint8_t>(sum + out[i]);
  }
  uint8_t check = 0;
  e = detail::next_byte(in, size, &pos, esc, &check);
  if (e != FrameError::kNone) return e;
  if (static_cast<uint8_t>(sum + check) != 0xFF) return FrameError::kBadChecksum;
  if (pos != size) return FrameError::kTrailingBytes;
  *out_size = length;
  return FrameError::kNone;
}

/// What a FrameParser has seen; every rejected frame or skipped byte is counted exactly once.
struct ParserStats {
  uint32_t frames = 0;
  uint32_t garbage_bytes = 0;  // bytes outside any frame
  uint32_t truncated = 0;
  uint32_t oversized = 0;
  uint32_t bad_checksum = 0;
  uint32_t bad_escape = 0;
  uint32_t empty = 0;
  uint32_t rejected() const { return truncated + oversized + bad_checksum + bad_escape + empty; }
};

/// Byte-at-a-time receiver with a fixed buffer of Capacity bytes of frame data. It never blocks and
/// never allocates; after a bad frame it waits for the next start byte.
/// In API mode 2 a raw 7E always starts a new frame (7E cannot occur escaped data), so a frame cut
/// short by a new one is counted as truncated and the new one is still received.
template <size_t Capacity>
class FrameParser {
 public:
  explicit FrameParser(ApiMode mode = ApiMode::kUnescaped) : mode_(mode) {}

  /// Feeds one byte; true when it completed a valid frame, then data()/size() hold its frame data
  /// until the next call.
  bool feed(uint8_t byte) {
    const bool esc = mode_ == ApiMode::kEscaped;
    if (esc && byte == kStartByte) {
      if (state_ != kWaitStart) reject(FrameError::kTruncated);
      start();
      return false;
    }
    if (state_ == kWaitStart) {
      if (byte == kStartByte) {
        start();
      } else {
        ++stats_.garbage_bytes;
      }
      return false;
    }
    if (esc) {
      if (escape_pending_) {
        escape_pending_ = false;
        byte = static_cast<uint8_t>(byte ^ kEscapeXor);
        if (!needs_escape(byte)) {
          reject(FrameError::kBadEscape);
          return false;
        }
      } else if (byte == kEscapeByte) {
        escape_pending_ = true;
        return false;
      }
    }
    return take(byte);
  }

  const uint8_t* data() const { return buffer_; }
  size_t size() const { return length_; }
  const ParserStats& stats() const { return stats_; }
  FrameError last_error() const { return last_error_; }
  ApiMode mode() const { return mode_; }
  /// True while a frame has started but is not complete (used to count truncation at end of input).
  bool in_frame() const { return state_ != kWaitStart; }
  /// Abandons a partial frame (counted as truncated), e.g. after a read timeout.
  void flush() {
    if (state_ != kWaitStart) reject(FrameError::kTruncated);
  }

 private:
  enum State : uint8_t { kWaitStart, kLengthHigh, kLengthLow, kData, kChecksum };

  void start() {
    state_ = kLengthHigh;
    escape_pending_ = false;
    length_ = 0;
    pos_ = 0;
    sum_ = 0;
  }

  void reject(FrameError e) {
    last_error_ = e;
    switch (e) {
      case FrameError::kTruncated:
        ++stats_.truncated;
        break;
      case FrameError::kOversized:
        ++stats_.oversized;
        break;
      case FrameError::kBadChecksum:
        ++stats_.bad_checksum;
        break;
      case FrameError::kBadEscape:
        ++stats_.bad_escape;
        break;
      case FrameError::kEmpty:
        ++stats_.empty;
        break;
      default:
        break;
    }
    state_ = kWaitStart;
    escape_pending_ = false;
    length_ = 0;
  }

  bool take(uint8_t byte) {
    switch (state_) {
      case kLengthHigh:
        length_ = static_cast<size_t>(byte) << 8;
        state_ = kLengthLow;
        return false;
      case kLengthLow:
        length_ |= byte;
        if (length_ == 0) {
          reject(FrameError::kEmpty);
        } else if (length_ > Capacity) {
          reject(FrameError::kOversized);
        } else {
          state_ = kData;
        }
        return false;
      case kData:
        buffer_[pos_++] = byte;
        sum_ = static_cast<uint8_t>(sum_ + byte);
        if (pos_ == length_) state_ = kChecksum;
        return false;
      case kChecksum:
        if (static_cast<uint8_t>(sum_ + byte) != 0xFF) {
          reject(FrameError::kBadChecksum);
          return false;
        }
        state_ = kWaitStart;
        last_error_ = FrameError::kNone;
        ++stats_.frames;
        return true;
      case kWaitStart:
        break;
    }
    return false;
  }

  ApiMode mode_;
  State state_ = kWaitStart;
  bool escape_pending_ = false;
  size_t length_ = 0;
  size_t pos_ = 0;
  uint8_t sum_ = 0;
  FrameError last_error_ = FrameError::kNone;
  ParserStats stats_;
  uint8_t buffer_[Capacity];
};

// ---- the two frame layouts the firmware needs ---------------------------------------------------

inline uint64_t read_be64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}
inline void write_be64(uint64_t v, uint8_t* p) {
  for (int i = 7; i >= 0; --i) {
    p[i] = static_cast<uint8_t>(v & 0xFF);
    v >>= 8;
  }
}

/// A 0x90 receive packet, pointing into the frame data it was parsed from.
struct ReceivePacketView {
  uint64_t source64;
  uint16_t source16;
  uint8_t options;
  const uint8_t* payload;
  size_t payload_size;
};

/// Parses 0x90 frame data; false if it is another type or shorter than the fixed header.
inline bool parse_receive_packet(const uint8_t* fd, size_t size, ReceivePacketView* out) {
  if (size < kReceivePacketHeaderBytes || fd[0] != kReceivePacket) return false;
  out->source64 = read_be64(fd + 1);
  out->source16 = static_cast<uint16_t>((fd[9] << 8) | fd[10]);
  out->options = fd[11];
  out->payload = fd + kReceivePacketHeaderBytes;
  out->payload_size = size - kReceivePacketHeaderBytes;
  return true;
}

/// Writes 0x10 transmit-request frame data into out; returns its length or 0 if out is too small.
inline size_t build_transmit_request(uint8_t frame_id, uint64_t dest64, uint16_t dest16,
                                     uint8_t radius, uint8_t options, const uint8_t* payload,
                                     size_t payload_size, uint8_t* out, size_t capacity) {
  const size_t total = kTransmitRequestHeaderBytes + payload_size;
  if (total > capacity) return 0;
  out[0] = kTransmitRequest;
  out[1] = frame_id;
  write_be64(dest64, out + 2);
  out[10] = static_cast<uint8_t>(dest16 >> 8);
  out[11] = static_cast<uint8_t>(dest16 & 0xFF);
  out[12] = radius;
  out[13] = options;
  for (size_t i = 0; i < payload_size; ++i) out[kTransmitRequestHeaderBytes + i] = payload[i];
  return total;
}

}  // namespace xbee
}  // namespace codecs
}  // namespace swarm

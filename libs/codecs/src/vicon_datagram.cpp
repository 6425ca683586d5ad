#include "swarm/codecs/vicon_datagram.hpp"

#include <cmath>
#include <cstring>

namespace swarm::codecs {
namespace {

std::uint64_t read_le64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

double read_f64(const std::uint8_t* p) {
  const std::uint64_t bits = read_le64(p);
  double v = 0.0;
  static_assert(sizeof(v) == sizeof(bits));
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

void write_f64(double v, std::uint8_t* p) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof(v));
  for (int i = 0; i < 8; ++i) {
    p[i] = static_cast<std::uint8_t>(bits & 0xFF);
    bits >>= 8;
  }
}

}  // namespace

Decoded<ViconDatagram> decode_vicon_datagram(const std::uint8_t* data, std::size_t size) {
  Decoded<ViconDatagram> result;
  if (size == 0) {
    result.error = DecodeError::kEmpty;
    return result;
  }
  if (size > kViconMaxDatagramBytes) {
    result.error = DecodeError::kOversized;
    return result;
  }
  if (size < kViconHeaderBytes) {
    result.error = DecodeError::kTruncated;
    return result;
  }
  ViconDatagram out;
  out.frame_number =
      static_cast<std::uint32_t>(data[0]) | (static_cast<std::uint32_t>(data[1]) << 8) |
      (static_cast<std::uint32_t>(data[2]) << 16) | (static_cast<std::uint32_t>(data[3]) << 24);
  const unsigned items = data[4];
  std::size_t pos = kViconHeaderBytes;
  for (unsigned i = 0; i < items; ++i) {
    if (size - pos < kViconItemHeaderBytes) {
      result.error = DecodeError::kTruncated;
      return result;
    }
    const std::uint8_t id = data[pos];
    const std::size_t item_size =
        static_cast<std::size_t>(data[pos + 1]) | (static_cast<std::size_t>(data[pos + 2]) << 8);
    const std::size_t body = pos + kViconItemHeaderBytes;
    if (size - body < item_size) {
      result.error = DecodeError::kTruncated;
      return result;
    }
    if (id != kViconObjectItemId) {
      ++out.skipped_items;  // documented: skip unknown item ids
    } else if (item_size != kViconObjectDataBytes) {
      result.error = DecodeError::kBadLength;
      return result;
    } else {
      const auto* p = data + body;
      const auto* name_end = static_cast<const std::uint8_t*>(std::memchr(p, 0, kViconNameBytes));
      const std::size_t name_len =
          name_end ? static_cast<std::size_t>(name_end - p) : kViconNameBytes;
      ViconObject obj;
      obj.name.assign(reinterpret_cast<const char*>(p), name_len);
      bool finite = true;
      for (std::size_t k = 0; k < 3; ++k) {
        obj.translation_mm[k] = read_f64(p + kViconNameBytes + 8 * k);
        obj.rotation_rad[k] = read_f64(p + kViconNameBytes + 24 + 8 * k);
        finite =
            finite && std::isfinite(obj.translation_mm[k]) && std::isfinite(obj.rotation_rad[k]);
      }
      if (finite) {
        out.objects.push_back(std::move(obj));
      } else {
        ++out.non_finite_objects;
      }
    }
    pos = body + item_size;
  }
  if (pos != size) {
    result.error = DecodeError::kTrailingBytes;
    return result;
  }
  result.value = std::move(out);
  return result;
}

Decoded<std::vector<std::uint8_t>> encode_vicon_datagram(std::uint32_t frame_number,
                                                         const std::vector<ViconObject>& objects) {
  Decoded<std::vector<std::uint8_t>> result;
  if (objects.size() > 255) {
    result.error = DecodeError::kBadValue;
    return result;
  }
  std::vector<std::uint8_t> out(
      kViconHeaderBytes + objects.size() * (kViconItemHeaderBytes + kViconObjectDataBytes), 0);
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(frame_number >> (8 * i));
  out[4] = static_cast<std::uint8_t>(objects.size());
  std::size_t pos = kViconHeaderBytes;
  for (const auto& obj : objects) {
    if (obj.name.size() > kViconNameBytes || obj.name.find('\0') != std::string::npos) {
      result.error = DecodeError::kBadValue;
      return result;
    }
    out[pos] = kViconObjectItemId;
    out[pos + 1] = static_cast<std::uint8_t>(kViconObjectDataBytes & 0xFF);
    out[pos + 2] = static_cast<std::uint8_t>(kViconObjectDataBytes >> 8);
    std::uint8_t* p = out.data() + pos + kViconItemHeaderBytes;
    std::memcpy(p, obj.name.data(), obj.name.size());
    for (std::size_t k = 0; k < 3; ++k) {
      write_f64(obj.translation_mm[k], p + kViconNameBytes + 8 * k);
      write_f64(obj.rotation_rad[k], p + kViconNameBytes + 24 + 8 * k);
    }
    pos += kViconItemHeaderBytes + kViconObjectDataBytes;
  }
  result.value = std::move(out);
  return result;
}

}  // namespace swarm::codecs

#include "swarm/codecs/xbee_frame.hpp"

namespace swarm::codecs {
namespace {

void put_be64(Bytes& out, std::uint64_t v) {
  for (int i = 7; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_be16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
std::uint16_t get_be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

struct Encoder {
  Bytes out;
  void operator()(const AtCommand& f) {
    out = {xbee::kAtCommand, f.frame_id, static_cast<std::uint8_t>(f.command[0]),
           static_cast<std::uint8_t>(f.command[1])};
    out.insert(out.end(), f.parameter.begin(), f.parameter.end());
  }
  void operator()(const AtCommandResponse& f) {
    out = {xbee::kAtCommandResponse, f.frame_id, static_cast<std::uint8_t>(f.command[0]),
           static_cast<std::uint8_t>(f.command[1]), f.status};
    out.insert(out.end(), f.data.begin(), f.data.end());
  }
  void operator()(const TransmitRequest& f) {
    out = {xbee::kTransmitRequest, f.frame_id};
    put_be64(out, f.destination64);
    put_be16(out, f.destination16);
    out.push_back(f.radius);
    out.push_back(f.options);
    out.insert(out.end(), f.data.begin(), f.data.end());
  }
  void operator()(const TransmitStatus& f) {
    out = {xbee::kTransmitStatus, f.frame_id};
    put_be16(out, f.destination16);
    out.push_back(f.retries);
    out.push_back(f.delivery_status);
    out.push_back(f.discovery_status);
  }
  void operator()(const ReceivePacket& f) {
    out = {xbee::kReceivePacket};
    put_be64(out, f.source64);
    put_be16(out, f.source16);
    out.push_back(f.options);
    out.insert(out.end(), f.data.begin(), f.data.end());
  }
};

template <typename T>
Decoded<ApiFrame> ok(T frame) {
  Decoded<ApiFrame> r;
  r.value = std::move(frame);
  return r;
}
Decoded<ApiFrame> fail(DecodeError e) {
  Decoded<ApiFrame> r;
  r.error = e;
  return r;
}

}  // namespace

Bytes encode_frame_data(const ApiFrame& frame) {
  Encoder enc;
  std::visit(enc, frame);
  return std::move(enc.out);
}

Decoded<ApiFrame> decode_frame_data(const std::uint8_t* d, std::size_t size) {
  if (size == 0) return fail(DecodeError::kEmpty);
  switch (d[0]) {
    case xbee::kAtCommand: {
      if (size < 4) return fail(DecodeError::kTruncated);
      AtCommand f;
      f.frame_id = d[1];
      f.command = {static_cast<char>(d[2]), static_cast<char>(d[3])};
      f.parameter.assign(d + 4, d + size);
      return ok(std::move(f));
    }
    case xbee::kAtCommandResponse: {
      if (size < 5) return fail(DecodeError::kTruncated);
      AtCommandResponse f;
      f.frame_id = d[1];
      f.command = {static_cast<char>(d[2]), static_cast<char>(d[3])};
      f.status = d[4];
      f.data.assign(d + 5, d + size);
      return ok(std::move(f));
    }
    case xbee::kTransmitRequest: {
      if (size < xbee::kTransmitRequestHeaderBytes) return fail(DecodeError::kTruncated);
      TransmitRequest f;
      f.frame_id = d[1];
      f.destination64 = xbee::read_be64(d + 2);
      f.destination16 = get_be16(d + 10);
      f.radius = d[12];
      f.options = d[13];
      f.data.assign(d + xbee::kTransmitRequestHeaderBytes, d + size);
      return ok(std::move(f));
    }
    case xbee::kTransmitStatus: {
      if (size < 7) return fail(DecodeError::kTruncated);
      if (size > 7) return fail(DecodeError::kTrailingBytes);
      TransmitStatus f;
      f.frame_id = d[1];
      f.destination16 = get_be16(d + 2);
      f.retries = d[4];
      f.delivery_status = d[5];
      f.discovery_status = d[6];
      return ok(f);
    }
    case xbee::kReceivePacket: {
      xbee::ReceivePacketView view{};
      if (!xbee::parse_receive_packet(d, size, &view)) return fail(DecodeError::kTruncated);
      ReceivePacket f;
      f.source64 = view.source64;
      f.source16 = view.source16;
      f.options = view.options;
      f.data.assign(view.payload, view.payload + view.payload_size);
      return ok(std::move(f));
    }
    default:
      return fail(DecodeError::kUnknownType);
  }
}

Bytes encode_frame(const Bytes& frame_data, ApiMode mode) {
  if (frame_data.empty() || frame_data.size() > kXbeeMaxFrameData) return {};
  Bytes out(xbee::max_encoded_size(frame_data.size()));
  const std::size_t n =
      xbee::encode_frame(frame_data.data(), frame_data.size(), mode, out.data(), out.size());
  out.resize(n);
  return out;
}

Decoded<Bytes> decode_frame(const std::uint8_t* data, std::size_t size, ApiMode mode) {
  Decoded<Bytes> result;
  Bytes out(kXbeeMaxFrameData);
  std::size_t n = 0;
  result.error = from_frame_error(xbee::decode_frame(data, size, mode, out.data(), out.size(), &n));
  if (result.ok()) {
    out.resize(n);
    result.value = std::move(out);
  }
  return result;
}

void FrameReader::feed(const std::uint8_t* data, std::size_t size, const FrameHandler& on_frame) {
  for (std::size_t i = 0; i < size; ++i) {
    if (parser_.feed(data[i])) {
      scratch_.assign(parser_.data(), parser_.data() + parser_.size());
      if (on_frame) on_frame(scratch_);
    }
  }
}

const char* frame_type_name(std::uint8_t type) {
  switch (type) {
    case xbee::kAtCommand:
      return "AT command";
    case xbee::kAtCommandResponse:
      return "AT command response";
    case xbee::kTransmitRequest:
      return "transmit request";
    case xbee::kTransmitStatus:
      return "transmit status";
    case xbee::kReceivePacket:
      return "receive packet";
    default:
      return "unknown frame type";
  }
}

}  // namespace swarm::codecs

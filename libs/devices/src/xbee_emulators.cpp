#include "swarm/devices/xbee_emulators.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace swarm::devices {
namespace asio = boost::asio;

XbeeEmulatorPort::XbeeEmulatorPort(asio::io_context& io, codecs::ApiMode mode, std::string name,
                                   LogFn log) {
  raw_fd_ = ::dup(pty_.master_fd());
  asio::posix::stream_descriptor stream(io, pty_.release_master());
  channel_ = std::make_shared<Channel>(std::move(stream), mode, std::move(name), std::move(log));
}

XbeeEmulatorPort::~XbeeEmulatorPort() {
  channel_->close();
  if (raw_fd_ >= 0) ::close(raw_fd_);
}

void XbeeEmulatorPort::send_raw(const codecs::Bytes& bytes) {
  // Small test writes into a pty buffer: a direct write is fine and keeps ordering simple.
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(raw_fd_, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// ---- RSSI radio -----------------------------------------------------------------------------

RssiRadioEmulator::RssiRadioEmulator(asio::io_context& io, RssiEmulatorOptions options,
                                     std::function<double()> rssi_dbm, LogFn log)
    : port_(io, options.mode, "rssi emulator", std::move(log)),
      options_(options),
      rssi_dbm_(std::move(rssi_dbm)),
      timer_(io) {
  port_.start([this](const codecs::Bytes& fd) { on_frame(fd); });
  if (options_.inject_period_s > 0) schedule();
}

RssiRadioEmulator::~RssiRadioEmulator() { stop(); }

void RssiRadioEmulator::stop() {
  *alive_ = false;
  timer_.cancel();
  port_.close();
}

std::uint8_t RssiRadioEmulator::to_db_byte(double dbm) {
  const double v = std::clamp(-dbm, 1.0, 255.0);
  return static_cast<std::uint8_t>(std::lround(v));
}

void RssiRadioEmulator::schedule() {
  timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.inject_period_s)));
  timer_.async_wait([this, alive = alive_](const boost::system::error_code& ec) {
    if (ec || !*alive) return;
    inject_source_packet();
    schedule();
  });
}

void RssiRadioEmulator::inject_source_packet() {
  last_rssi_byte_ = to_db_byte(rssi_dbm_ ? rssi_dbm_() : -50.0);
  ++source_packets_;
  codecs::ReceivePacket p;
  p.source64 = options_.source_address64;
  p.source16 = 0x1234;
  p.options = 0x01;
  p.data = {'S', static_cast<std::uint8_t>(source_packets_ & 0xFF)};
  port_.send(p);
  if (options_.foreign_after_source) inject_foreign_packet(options_.foreign_dbm);
}

void RssiRadioEmulator::inject_foreign_packet(double dbm) {
  last_rssi_byte_ = to_db_byte(dbm);
  codecs::ReceivePacket p;
  p.source64 = options_.foreign_address64;
  p.source16 = 0x4321;
  p.options = 0x01;
  p.data = {'F'};
  port_.send(p);
}

void RssiRadioEmulator::on_frame(const codecs::Bytes& fd) {
  const auto decoded = codecs::decode_frame_data(fd);
  const auto* at = decoded.ok() ? std::get_if<codecs::AtCommand>(&decoded.value) : nullptr;
  if (!at) return;
  codecs::AtCommandResponse r;
  r.frame_id = at->frame_id;
  r.command = at->command;
  if (at->command[0] == 'D' && at->command[1] == 'B') {
    ++db_queries_;
    if (!options_.answer_db) return;
    if (last_rssi_byte_ == 0) {
      r.status = 1;  // nothing received yet: the module reports an error
    } else {
      r.data = {last_rssi_byte_};
    }
  } else if (at->command[0] == 'A' && at->command[1] == 'P') {
    r.data = {static_cast<std::uint8_t>(options_.mode == codecs::ApiMode::kEscaped ? 2 : 1)};
  } else {
    r.status = 2;  // bad command: the emulator knows DB and AP only
  }
  if (at->frame_id != 0) port_.send(r);
}

// ---- robot radio ----------------------------------------------------------------------------

RobotRadioEmulator::RobotRadioEmulator(asio::io_context& io, RobotEmulatorOptions options,
                                       CommandHandler on_command, LogFn log)
    : port_(io, options.mode, "robot emulator", log),
      options_(std::move(options)),
      on_command_(std::move(on_command)),
      log_(std::move(log)) {
  port_.start([this](const codecs::Bytes& fd) { on_frame(fd); });
}

void RobotRadioEmulator::fail_next(std::uint64_t robot64, int n, std::uint8_t status) {
  fail_remaining_[robot64] = n;
  fail_status_[robot64] = status;
}

void RobotRadioEmulator::send_from_robot(std::uint64_t robot64, const codecs::robot::Message& m) {
  std::uint8_t buf[codecs::robot::kMaxMessageBytes];
  const std::size_t n = codecs::robot::encode_message(m, buf, sizeof(buf));
  if (n == 0) return;
  codecs::ReceivePacket p;
  p.source64 = robot64;
  p.source16 = 0x0001;
  p.options = 0x01;
  p.data.assign(buf, buf + n);
  port_.send(p);
}

void RobotRadioEmulator::on_frame(const codecs::Bytes& fd) {
  const auto decoded = codecs::decode_frame_data(fd);
  const auto* tx = decoded.ok() ? std::get_if<codecs::TransmitRequest>(&decoded.value) : nullptr;
  if (!tx) return;
  ++stats_.transmit_requests;
  codecs::TransmitStatus st;
  st.frame_id = tx->frame_id;
  st.retries = 0;
  st.discovery_status = 0;
  const auto& robots = options_.robot_addresses;
  const auto it = std::find(robots.begin(), robots.end(), tx->destination64);
  if (it == robots.end()) {
    ++stats_.unknown_address;
    st.delivery_status = codecs::kDeliveryAddressNotFound;
  } else if (fail_remaining_[tx->destination64] > 0) {
    --fail_remaining_[tx->destination64];
    ++stats_.failed;
    st.delivery_status = fail_status_[tx->destination64];
    st.retries = 3;
  } else {
    ++stats_.delivered;
    st.delivery_status = codecs::kDeliverySuccess;
    st.destination16 = static_cast<std::uint16_t>(0x1000 + (it - robots.begin()));
    codecs::robot::Message m;
    if (codecs::robot::decode_message(tx->data.data(), tx->data.size(), &m) ==
        codecs::robot::DecodeStatus::kOk) {
      if (on_command_) on_command_(tx->destination64, m);
    } else {
      ++stats_.bad_payloads;
    }
  }
  if (tx->frame_id != 0) port_.send(st);
}

}  // namespace swarm::devices

#pragma once
// XBee radios emulated on pseudo-terminals, speaking real API frames, for tests and labs without
// hardware. The code under test opens device_path() as its serial port.
//  - RssiRadioEmulator: the rssi service's radio. Answers AT DB with the RSSI of the last packet
//    it "received" and injects 0x90 packets from the source periodically (RSSI from a callback).
//  - RobotRadioEmulator: the gateway's radio and the robots behind it. Decodes 0x10 commands for
//    several robot addresses, answers 0x8B, calls back with each robot's decoded command; can fail
//    deliveries on purpose and send robot replies (0x90) to the host.
// Both run on the io_context given; all calls must come from its thread.
#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "swarm/codecs/robot_protocol.hpp"
#include "swarm/devices/frame_channel.hpp"
#include "swarm/devices/pty.hpp"

namespace swarm::devices {

/// A pty whose master end speaks XBee frames.
class XbeeEmulatorPort {
 public:
  using Channel = FrameChannel<boost::asio::posix::stream_descriptor>;
  XbeeEmulatorPort(boost::asio::io_context& io, codecs::ApiMode mode, std::string name, LogFn log);
  ~XbeeEmulatorPort();
  const std::string& device_path() const { return pty_.slave_path(); }
  void start(Channel::FrameHandler on_frame) { channel_->start(std::move(on_frame)); }
  void send(const codecs::ApiFrame& frame) {
    channel_->send_frame_data(codecs::encode_frame_data(frame));
  }
  /// Raw bytes onto the line (garbage, broken frames) for robustness tests.
  void send_raw(const codecs::Bytes& bytes);
  void close() { channel_->close(); }
  const codecs::xbee::ParserStats& stats() const { return channel_->stats(); }

 private:
  PseudoTerminal pty_;
  std::shared_ptr<Channel> channel_;
  int raw_fd_ = -1;
};

struct RssiEmulatorOptions {
  codecs::ApiMode mode = codecs::ApiMode::kUnescaped;
  std::uint64_t source_address64 = 0x0013A20040AD142Eull;
  double inject_period_s = 0.02;      // a source packet this often; 0 = only inject_source_packet()
  bool answer_db = true;              // false: DB queries go unanswered (timeout tests)
  bool foreign_after_source = false;  // each source packet is followed at once by a foreign one
  std::uint64_t foreign_address64 = 0x0013A20040FFFF01ull;
  double foreign_dbm = -90.0;
};

class RssiRadioEmulator {
 public:
  /// rssi_dbm() gives the RSSI of each injected source packet (dBm, clamped to [-255, -1]).
  RssiRadioEmulator(boost::asio::io_context& io, RssiEmulatorOptions options,
                    std::function<double()> rssi_dbm, LogFn log = {});
  ~RssiRadioEmulator();
  const std::string& device_path() const { return port_.device_path(); }

  void inject_source_packet();
  void inject_foreign_packet(double dbm);
  void set_answer_db(bool on) { options_.answer_db = on; }
  void set_foreign_after_source(bool on) { options_.foreign_after_source = on; }
  void stop();

  std::uint64_t db_queries() const { return db_queries_; }
  std::uint64_t source_packets() const { return source_packets_; }
  XbeeEmulatorPort& port() { return port_; }

 private:
  void on_frame(const codecs::Bytes& fd);
  void schedule();
  static std::uint8_t to_db_byte(double dbm);

  XbeeEmulatorPort port_;
  RssiEmulatorOptions options_;
  std::function<double()> rssi_dbm_;
  boost::asio::steady_timer timer_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
  std::uint8_t last_rssi_byte_ = 0;  // what DB reports: the last packet received, 0 = none yet
  std::uint64_t db_queries_ = 0;
  std::uint64_t source_packets_ = 0;
};

struct RobotEmulatorOptions {
  codecs::ApiMode mode = codecs::ApiMode::kUnescaped;
  std::vector<std::uint64_t> robot_addresses;
  std::uint64_t host_address64 = 0x0013A20040000001ull;  // where robot replies come from (0x90)
};

class RobotRadioEmulator {
 public:
  using CommandHandler = std::function<void(std::uint64_t robot64, const codecs::robot::Message&)>;
  RobotRadioEmulator(boost::asio::io_context& io, RobotEmulatorOptions options,
                     CommandHandler on_command, LogFn log = {});
  const std::string& device_path() const { return port_.device_path(); }

  /// The next n transmissions to robot64 fail with `status` (0x21 network ACK failure by
  /// default): the robot does not get them and the host sees a failed 0x8B.
  void fail_next(std::uint64_t robot64, int n,
                 std::uint8_t status = codecs::kDeliveryNetworkAckFailure);
  /// A robot's reply (e.g. a status) as a 0x90 packet to the host.
  void send_from_robot(std::uint64_t robot64, const codecs::robot::Message& message);
  void stop() { port_.close(); }

  struct Stats {
    std::uint64_t transmit_requests = 0;
    std::uint64_t delivered = 0;
    std::uint64_t failed = 0;  // injected failures
    std::uint64_t unknown_address = 0;
    std::uint64_t bad_payloads = 0;  // delivered, but the robot protocol rejected them
  };
  const Stats& stats() const { return stats_; }
  XbeeEmulatorPort& port() { return port_; }

 private:
  void on_frame(const codecs::Bytes& fd);

  XbeeEmulatorPort port_;
  RobotEmulatorOptions options_;
  CommandHandler on_command_;
  LogFn log_;
  std::map<std::uint64_t, int> fail_remaining_;
  std::map<std::uint64_t, std::uint8_t> fail_status_;
  Stats stats_;
};

}  // namespace swarm::devices

#pragma once
// XBee frames over any Asio byte stream (serial_port for a radio, stream_descriptor for an
// emulator's pty master): a read loop that feeds a FrameReader and a write queue.
// Create with std::make_shared and call start(); the pending operations keep it alive until
// close() has cancelled them and the io_context has run their handlers.
#include <boost/asio/buffer.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/write.hpp>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "swarm/codecs/xbee_frame.hpp"
#include "swarm/devices/frame_port.hpp"
#include "swarm/devices/log.hpp"

namespace swarm::devices {

template <typename Stream>
class FrameChannel : public FramePort, public std::enable_shared_from_this<FrameChannel<Stream>> {
 public:
  using FrameHandler = std::function<void(const codecs::Bytes& frame_data)>;

  FrameChannel(Stream stream, codecs::ApiMode mode, std::string name, LogFn log)
      : stream_(std::move(stream)),
        reader_(mode),
        mode_(mode),
        name_(std::move(name)),
        log_(std::move(log)) {}

  void start(FrameHandler on_frame) {
    on_frame_ = std::move(on_frame);
    open_ = true;
    read();
  }

  void send_frame_data(const codecs::Bytes& frame_data) override {
    if (!open_) return;
    codecs::Bytes wire = codecs::encode_frame(frame_data, mode_);
    if (wire.empty()) {
      ++send_rejected_;
      return;
    }
    queue_.push_back(std::move(wire));
    if (queue_.size() == 1) write();
  }

  void close() {
    open_ = false;
    boost::system::error_code ec;
    stream_.cancel(ec);
    stream_.close(ec);
  }

  const codecs::xbee::ParserStats& stats() const { return reader_.stats(); }
  unsigned long long send_rejected() const { return send_rejected_; }
  codecs::ApiMode mode() const { return mode_; }
  Stream& stream() { return stream_; }

 private:
  void read() {
    auto self = this->shared_from_this();
    stream_.async_read_some(
        boost::asio::buffer(buffer_), [self](const boost::system::error_code& ec, std::size_t n) {
          if (!self->open_ || ec == boost::asio::error::operation_aborted) return;
          if (ec) {
            log_to(self->log_, LogLevel::kError, self->name_ + ": read failed: " + ec.message());
            self->open_ = false;
            return;
          }
          self->reader_.feed(self->buffer_, n, [&](const codecs::Bytes& fd) {
            if (self->on_frame_) self->on_frame_(fd);
          });
          self->read();
        });
  }

  void write() {
    auto self = this->shared_from_this();
    boost::asio::async_write(stream_, boost::asio::buffer(queue_.front()),
                             [self](const boost::system::error_code& ec, std::size_t) {
                               if (ec) {
                                 if (ec != boost::asio::error::operation_aborted) {
                                   log_to(self->log_, LogLevel::kError,
                                          self->name_ + ": write failed: " + ec.message());
                                 }
                                 self->queue_.clear();
                                 return;
                               }
                               self->queue_.pop_front();
                               if (!self->queue_.empty()) self->write();
                             });
  }

  Stream stream_;
  codecs::FrameReader reader_;
  codecs::ApiMode mode_;
  std::string name_;
  LogFn log_;
  FrameHandler on_frame_;
  std::deque<codecs::Bytes> queue_;
  std::uint8_t buffer_[512];
  bool open_ = false;
  unsigned long long send_rejected_ = 0;
};

}  // namespace swarm::devices

// A minimal Foxglove WebSocket server for the end-to-end test of the protocol: the swarm_foxglove
// Session of each client on a Boost.Beast socket, fed with every topic's serialized samples by
// raw DDS readers. (It used readers that also decoded every sample to JSON, which can fall behind
// an as-fast-as-possible search on a loaded machine; once the check missed one final health
// sample, likely still queued when the server stopped.) A test tool, not a product: one thread,
// an unbounded queue per client, no HTTP beyond the upgrade (the product is swarm-dashboard).
//
// Usage: test_foxglove_server --domain D [--port P]; prints its ws:// address once it listens
// (P = 0 picks a free port) and serves until SIGINT or SIGTERM.
#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "swarm/dds/raw_reader.hpp"
#include "swarm/foxglove/session.hpp"

namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
namespace fx = swarm::foxglove;

struct Frame {
  bool binary;
  std::string bytes;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, const std::vector<fx::Channel>& channels)
      : ws_(std::move(socket)), session_("swarm foxglove test server", channels) {}

  void start() {
    http::async_read(ws_.next_layer(), buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (!ec) self->accept();
                     });
  }

  bool open() const { return open_; }

  void deliver(std::uint32_t channel_id, std::uint64_t log_time_ns,
               const std::vector<std::uint8_t>& cdr) {
    if (!open_) return;
    for (auto& f : session_.message_frames(channel_id, log_time_ns, cdr)) {
      send({true, std::string(f.begin(), f.end())});
    }
  }

 private:
  void accept() {
    const std::string protocol =
        fx::choose_subprotocol(std::string(request_[http::field::sec_websocket_protocol]));
    if (!websocket::is_upgrade(request_) || protocol.empty()) {
      std::cerr << "refused an upgrade without a Foxglove subprotocol\n";
      return;  // dropping the socket closes the connection
    }
    ws_.set_option(websocket::stream_base::decorator([protocol](websocket::response_type& res) {
      res.set(http::field::sec_websocket_protocol, protocol);
    }));
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open_ = true;
      for (auto& text : self->session_.opening_messages()) self->send({false, std::move(text)});
      self->buffer_.clear();
      self->read();
    });
  }

  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->open_ = false;
        return;
      }
      self->handle(beast::buffers_to_string(self->buffer_.data()), self->ws_.got_text());
      self->buffer_.consume(self->buffer_.size());
      if (self->open_) self->read();
    });
  }

  void handle(const std::string& bytes, bool text) {
    try {
      if (text) {
        for (auto& reply : session_.on_client_text(bytes)) send({false, std::move(reply)});
      } else {
        session_.on_client_binary(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                  bytes.size());
      }
    } catch (const fx::ProtocolError& e) {
      std::cerr << "closing a client: " << e.what() << '\n';
      open_ = false;
      ws_.async_close(websocket::close_code::policy_error,
                      [self = shared_from_this()](beast::error_code) {});
    }
  }

  void send(Frame frame) {
    queue_.push_back(std::move(frame));
    if (queue_.size() == 1) write_next();
  }

  void write_next() {
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(queue_.front().bytes),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      if (ec) {
                        self->open_ = false;
                        self->queue_.clear();
                        return;
                      }
                      self->queue_.pop_front();
                      if (!self->queue_.empty()) self->write_next();
                    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  fx::Session session_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  std::deque<Frame> queue_;
  bool open_ = false;
};

struct Server {
  net::io_context io;
  tcp::acceptor acceptor{io};
  std::vector<fx::Channel> channels = fx::system_channels();
  std::vector<std::weak_ptr<Connection>> connections;

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;
      auto connection = std::make_shared<Connection>(std::move(socket), channels);
      connections.push_back(connection);
      connection->start();
      accept();
    });
  }

  // Called on the io thread.
  void deliver(std::uint32_t channel_id, std::uint64_t log_time_ns,
               const std::vector<std::uint8_t>& cdr) {
    for (auto& weak : connections) {
      if (auto c = weak.lock()) c->deliver(channel_id, log_time_ns, cdr);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  int domain = -1;
  unsigned short port = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--domain") domain = std::atoi(argv[i + 1]);
    if (flag == "--port") port = static_cast<unsigned short>(std::atoi(argv[i + 1]));
  }
  if (domain < 0) {
    std::cerr << "usage: test_foxglove_server --domain D [--port P]\n";
    return 2;
  }
  Server server;
  const tcp::endpoint endpoint(net::ip::make_address("127.0.0.1"), port);
  server.acceptor.open(endpoint.protocol());
  server.acceptor.set_option(net::socket_base::reuse_address(true));
  server.acceptor.bind(endpoint);
  server.acceptor.listen();
  server.accept();

  swarm::dds::ParticipantOptions options;
  options.domain_id = domain;
  options.name = "test-foxglove-server";
  swarm::dds::Participant participant(options);
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;
  for (const auto& channel : server.channels) {
    const auto* spec = swarm::dds::find_topic(channel.topic);
    const std::uint32_t id = channel.id;
    readers.push_back(std::make_unique<swarm::dds::RawReader>(
        participant, *spec, [&server, id](swarm::dds::RawSample&& s) {
          net::post(server.io, [&server, id, time = s.receive_stamp_ns, cdr = std::move(s.cdr)] {
            server.deliver(id, static_cast<std::uint64_t>(time), cdr);
          });
        }));
  }
  net::signal_set signals(server.io, SIGINT, SIGTERM);
  signals.async_wait([&](beast::error_code, int) { server.io.stop(); });
  std::cout << "test_foxglove_server: ws://127.0.0.1:" << server.acceptor.local_endpoint().port()
            << "/" << std::endl;
  server.io.run();
  readers.clear();  // no DDS callback may post into the stopped io_context's server after this
  return 0;
}

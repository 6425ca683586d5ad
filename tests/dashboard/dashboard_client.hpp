#pragma once
// Test support for swarm-dashboard: start the real program on a free port, and talk to it as a
// browser would (HTTP GET, WebSocket with an Origin) with Boost.Beast's synchronous client.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "support/process.hpp"

namespace swarm::test {

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
using tcp = boost::asio::ip::tcp;

/// A TCP port of 127.0.0.1 that was free a moment ago (bound to 0, then released).
inline int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

/// swarm-dashboard on port 0 (any free port); port() once it printed its URL.
class DashboardProcess {
 public:
  DashboardProcess(int domain, const std::string& log_prefix, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{bin("swarm-dashboard"), "--port", "0", "--domain",
                                  std::to_string(domain)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process_ = std::make_unique<ChildProcess>(argv, std::vector<std::string>{}, log_prefix);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    const std::regex url(R"(http://127\.0\.0\.1:(\d+)/)");
    while (std::chrono::steady_clock::now() < end) {
      std::smatch m;
      const auto out = process_->out();
      if (std::regex_search(out, m, url)) {
        port_ = std::stoi(m[1]);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    throw std::runtime_error("swarm-dashboard printed no URL; stderr: " + process_->err());
  }
  int port() const { return port_; }
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }
  ChildProcess& process() { return *process_; }

 private:
  std::unique_ptr<ChildProcess> process_;
  int port_ = 0;
};

struct HttpReply {
  int status = 0;
  std::string body;
};

inline HttpReply http_get(int port, const std::string& target) {
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(stream, buffer, res);
  return {static_cast<int>(res.result_int()), res.body()};
}

inline nlohmann::json stats(int port) { return nlohmann::json::parse(http_get(port, "/stats").body); }

/// The HTTP status a WebSocket upgrade request gets (101 when accepted).
inline int upgrade_status(int port, const std::string& target, const std::string& origin,
                          const std::string& subprotocol = "") {
  boost::asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  req.set(http::field::upgrade, "websocket");
  req.set(http::field::connection, "upgrade");
  req.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  req.set(http::field::sec_websocket_version, "13");
  if (!origin.empty()) req.set(http::field::origin, origin);
  if (!subprotocol.empty()) req.set(http::field::sec_websocket_protocol, subprotocol);
  http::write(stream, req);
  beast::flat_buffer buffer;
  http::response_parser<http::empty_body> res;
  res.skip(true);  // a 101 has no body to wait for
  http::read_header(stream, buffer, res);
  return static_cast<int>(res.get().result_int());
}

/// A WebSocket client; `handshake_status` is 101 when accepted, else the server's answer.
class WsClient {
 public:
  WsClient(int port, const std::string& target, const std::string& origin,
           std::optional<int> receive_buffer = std::nullopt)
      : ws_(ioc_) {
    auto& sock = beast::get_lowest_layer(ws_).socket();
    sock.open(tcp::v4());
    if (receive_buffer) sock.set_option(boost::asio::socket_base::receive_buffer_size(*receive_buffer));
    sock.connect(tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    ws_.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
      if (!origin.empty()) req.set(http::field::origin, origin);
    }));
    websocket::response_type res;
    beast::error_code ec;
    ws_.handshake(res, "127.0.0.1:" + std::to_string(port), target, ec);
    handshake_status = static_cast<int>(res.result_int());
  }
  /// The next message, or nullopt when the connection closed or `timeout` passed.
  std::optional<std::string> read(std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
    beast::get_lowest_layer(ws_).expires_after(timeout);
    beast::flat_buffer buffer;
    beast::error_code ec;
    ws_.read(buffer, ec);
    if (ec) return std::nullopt;
    return beast::buffers_to_string(buffer.data());
  }
  bool write_text(const std::string& text) {
    beast::error_code ec;
    ws_.text(true);
    ws_.write(boost::asio::buffer(text), ec);
    return !ec;
  }
  bool write_binary(const std::string& bytes) {
    beast::error_code ec;
    ws_.binary(true);
    ws_.write(boost::asio::buffer(bytes), ec);
    return !ec;
  }
  /// True when the server closed the connection within `timeout` (reading until it does).
  bool closed_by_server(std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      beast::get_lowest_layer(ws_).expires_after(end - std::chrono::steady_clock::now());
      beast::flat_buffer buffer;
      beast::error_code ec;
      ws_.read(buffer, ec);
      if (ec) return ec != beast::error::timeout;
    }
    return false;
  }

  int handshake_status = 0;

 private:
  boost::asio::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
};

}  // namespace swarm::test

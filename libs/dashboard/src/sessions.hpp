#pragma once
// Internal to the server: its state shared with the sessions, and the two kinds of session.
// Everything here runs on the server's one I/O thread.
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "swarm/dashboard/client_queue.hpp"
#include "swarm/dashboard/server.hpp"

namespace swarm::dashboard {

namespace beast = boost::beast;
namespace http = boost::beast::http;
namespace websocket = boost::beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

class WsSession;

struct Server::Impl {
  ServerOptions options;
  ProtocolFactory factory;
  std::shared_ptr<spdlog::logger> log;
  ServerStats* stats = nullptr;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::vector<std::weak_ptr<WsSession>> sessions;
  std::set<std::string> refused_clients;  ///< addresses already logged for a bad token

  void accept();
  /// Live sessions (expired ones are pruned).
  std::vector<std::shared_ptr<WsSession>> live();
};

/// One HTTP connection: serves files and /stats, or hands an upgrade to a WsSession.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, Server::Impl& server);
  void start() { read(); }

 private:
  void read();
  void on_request();
  void upgrade(http::request<http::string_body> request);
  void respond(http::status status, std::string body, const std::string& content_type,
               bool close = false);
  /// False (after answering 401, counted, logged once per client address) when the server wants
  /// a token and the request has not the right one.
  bool authorized(const http::request<http::string_body>& request);

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::unique_ptr<http::request_parser<http::string_body>> parser_;
  Server::Impl& server_;
};

/// One WebSocket client with its protocol and its bounded queue.
class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(beast::tcp_stream stream, Server::Impl& server,
            std::unique_ptr<ClientProtocol> protocol, std::string subprotocol);
  ~WsSession();
  void start(http::request<http::string_body> request);
  void send(Outgoing message);
  ClientProtocol& protocol() { return *protocol_; }

 private:
  void read();
  void on_message();
  void write();
  void reject(const std::string& why);

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  Server::Impl& server_;
  std::unique_ptr<ClientProtocol> protocol_;
  std::string subprotocol_;
  ClientQueue queue_;
  bool writing_ = false, open_ = false, closing_ = false;
  Outgoing current_;
  std::string peer_;
};

}  // namespace swarm::dashboard

#include "swarm/dashboard/server.hpp"

#include "sessions.hpp"
#include "swarm/core/error.hpp"

namespace swarm::dashboard {

nlohmann::json ServerStats::to_json() const {
  return {{"clients", clients.load()},
          {"foxglove_clients", foxglove_clients.load()},
          {"clients_total", clients_total.load()},
          {"http_requests", http_requests.load()},
          {"not_found", not_found.load()},
          {"refused_origin", refused_origin.load()},
          {"refused_full", refused_full.load()},
          {"rejected_frames", rejected_frames.load()},
          {"dropped_messages", dropped_messages.load()},
          {"unauthorized", unauthorized.load()}};
}

void Server::Impl::accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->start();
    accept();
  });
}

std::vector<std::shared_ptr<WsSession>> Server::Impl::live() {
  std::vector<std::shared_ptr<WsSession>> out;
  std::vector<std::weak_ptr<WsSession>> kept;
  for (auto& w : sessions) {
    if (auto s = w.lock()) {
      out.push_back(s);
      kept.push_back(w);
    }
  }
  sessions = std::move(kept);
  return out;
}

Server::Server(ServerOptions options, ProtocolFactory factory, std::shared_ptr<spdlog::logger> log)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->factory = std::move(factory);
  impl_->log = std::move(log);
  impl_->stats = &stats_;
  const auto& o = impl_->options;
  beast::error_code ec;
  const auto address = net::ip::make_address(o.bind, ec);
  if (ec) throw_input_error("--bind", "", "not an IP address", o.bind);
  const tcp::endpoint endpoint(address, o.port);
  auto& a = impl_->acceptor;
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    const std::string where = o.bind + ":" + std::to_string(o.port);
    if (ec == net::error::address_in_use) {
      throw_input_error("--port", "", "already in use on " + o.bind, std::to_string(o.port));
    }
    if (ec == boost::system::errc::address_not_available) {
      throw_input_error("--bind", "", "not an address of this host", o.bind);
    }
    throw_input_error("--bind/--port", "", "cannot listen there: " + ec.message(), where);
  }
  port_ = a.local_endpoint().port();
}

Server::~Server() {
  stop();
  impl_.reset();  // the sessions' destructors still count into stats_
}

void Server::start() {
  impl_->accept();
  thread_ = std::thread([this] {
    try {
      impl_->ioc.run();
    } catch (const std::exception& e) {
      impl_->log->error("server stopped: {}", e.what());
    }
  });
}

void Server::stop() {
  if (!thread_.joinable()) return;
  net::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->ioc.stop();
  });
  thread_.join();
}

std::string Server::url() const {
  const auto& b = impl_->options.bind;
  const bool v6 = b.find(':') != std::string::npos;
  const auto& token = impl_->options.token;
  return "http://" + (v6 ? "[" + b + "]" : b) + ":" + std::to_string(port_) + "/" +
         (token.empty() ? "" : "?token=" + token);
}

void Server::broadcast(std::shared_ptr<const std::string> text) {
  net::post(impl_->ioc, [this, text = std::move(text)] {
    for (auto& s : impl_->live()) {
      if (!s->protocol().wants_samples()) s->send(Outgoing{text, false});
    }
  });
}

void Server::forward(BusBatch batch) {
  net::post(impl_->ioc, [this, batch = std::move(batch)] {
    for (auto& s : impl_->live()) {
      if (!s->protocol().wants_samples()) continue;
      for (auto& m : s->protocol().on_samples(batch)) s->send(std::move(m));
    }
  });
}

}  // namespace swarm::dashboard

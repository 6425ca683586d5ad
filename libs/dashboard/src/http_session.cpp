// HTTP: the page's files, /stats, and the WebSocket upgrades (origin check, protocol choice).
#include <chrono>

#include "sessions.hpp"
#include "swarm/dashboard/access.hpp"
#include "swarm/dashboard/web_assets.hpp"

namespace swarm::dashboard {
namespace {

constexpr std::size_t kMaxRequestBytes = 16 * 1024;
constexpr auto kRequestTimeout = std::chrono::seconds(30);

std::string path_of(beast::string_view target) {
  const std::string t(target);
  return t.substr(0, t.find('?'));
}

// A browser names the page that opens a WebSocket in Origin; only the dashboard's own page (the
// Host it was loaded from) and the --allow-origin list may. Tools without Origin pass.
bool origin_allowed(const http::request<http::string_body>& req, const ServerOptions& options) {
  const auto origin = std::string(req[http::field::origin]);
  if (origin.empty()) return true;
  const auto host = std::string(req[http::field::host]);
  if (!host.empty() && (origin == "http://" + host || origin == "https://" + host)) return true;
  for (const auto& allowed : options.allowed_origins) {
    if (origin == allowed) return true;
  }
  return false;
}

}  // namespace

HttpSession::HttpSession(tcp::socket socket, Server::Impl& server)
    : stream_(std::move(socket)), server_(server) {}

void HttpSession::read() {
  parser_ = std::make_unique<http::request_parser<http::string_body>>();
  parser_->body_limit(kMaxRequestBytes);
  parser_->header_limit(static_cast<std::uint32_t>(kMaxRequestBytes));
  stream_.expires_after(kRequestTimeout);
  http::async_read(
      stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
        // Garbage is an HTTP parse error; anything else is a closed connection.
        const auto& http_errors = http::make_error_code(http::error::end_of_stream).category();
        if (ec == http::error::end_of_stream || (ec && ec.category() != http_errors)) {
          beast::error_code ignored;
          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
          return;
        }
        if (ec) {  // garbage, too long, ...: answer once and close
          ++self->server_.stats->rejected_frames;
          self->respond(http::status::bad_request, "bad request\n", "text/plain", true);
          return;
        }
        self->on_request();
      });
}

void HttpSession::on_request() {
  ++server_.stats->http_requests;
  auto req = parser_->release();
  if (websocket::is_upgrade(req)) {
    if (!authorized(req)) return;
    return upgrade(std::move(req));
  }
  if (req.method() != http::verb::get && req.method() != http::verb::head) {
    return respond(http::status::method_not_allowed, "only GET\n", "text/plain");
  }
  const auto path = path_of(req.target());
  // The page's script and style hold no data of the run: only the page and /stats need the token.
  if ((path == "/" || path == "/index.html" || path == "/stats") && !authorized(req)) return;
  if (path == "/stats") {
    auto j = server_.stats->to_json();
    if (server_.factory.extra_stats) j.update(server_.factory.extra_stats());
    return respond(http::status::ok, j.dump() + "\n", "application/json");
  }
  if (const auto* asset = find_web_asset(path)) {
    return respond(http::status::ok, std::string(asset->body), std::string(asset->content_type));
  }
  ++server_.stats->not_found;
  respond(http::status::not_found, "not found: " + path + "\n", "text/plain");
}

void HttpSession::upgrade(http::request<http::string_body> req) {
  if (!origin_allowed(req, server_.options)) {
    ++server_.stats->refused_origin;
    server_.log->warn("refused a WebSocket from origin {}", std::string(req[http::field::origin]));
    return respond(http::status::forbidden, "origin not allowed\n", "text/plain", true);
  }
  const auto offered = std::string(req[http::field::sec_websocket_protocol]);
  std::string sub;
  if (!offered.empty() && server_.factory.choose_subprotocol) {
    sub = server_.factory.choose_subprotocol(offered);
  }
  std::unique_ptr<ClientProtocol> protocol;
  if (!sub.empty()) {
    protocol = server_.factory.make(sub);
  } else if (path_of(req.target()) == "/ws") {
    protocol = server_.factory.dashboard();
  }
  if (!protocol) {
    ++server_.stats->not_found;
    return respond(http::status::not_found, "no WebSocket here\n", "text/plain", true);
  }
  if (server_.stats->clients.load() >= server_.options.max_clients) {
    ++server_.stats->refused_full;
    return respond(http::status::service_unavailable, "too many clients\n", "text/plain", true);
  }
  std::make_shared<WsSession>(std::move(stream_), server_, std::move(protocol), sub)
      ->start(std::move(req));
}

bool HttpSession::authorized(const http::request<http::string_body>& req) {
  const auto& token = server_.options.token;
  if (token.empty()) return true;
  const auto target = req.target();
  const auto authorization = req[http::field::authorization];
  const auto offered = token_of(std::string_view(target.data(), target.size()),
                                std::string_view(authorization.data(), authorization.size()));
  if (same_secret(offered, token)) return true;
  ++server_.stats->unauthorized;
  beast::error_code ec;
  const auto peer = stream_.socket().remote_endpoint(ec);
  const auto client = ec ? std::string("unknown") : peer.address().to_string();
  if (server_.refused_clients.insert(client).second) {
    server_.log->warn("refused {} from {}: wrong or missing token (logged once per client)",
                      path_of(req.target()), client);
  }
  respond(http::status::unauthorized, "a token is required: open the URL swarm-dashboard printed\n",
          "text/plain", true);
  return false;
}

void HttpSession::respond(http::status status, std::string body, const std::string& content_type,
                          bool close) {
  auto res = std::make_shared<http::response<http::string_body>>(status, 11);
  res->set(http::field::server, "swarm-dashboard");
  res->set(http::field::content_type, content_type);
  res->set(http::field::cache_control, "no-store");
  // The page runs only its own scripts, is never framed, and names nobody it came from.
  res->set("Content-Security-Policy", kContentSecurityPolicy);
  res->set("X-Content-Type-Options", "nosniff");
  res->set("Referrer-Policy", "no-referrer");
  res->set("X-Frame-Options", "DENY");
  if (status == http::status::unauthorized) res->set(http::field::www_authenticate, "Bearer");
  res->keep_alive(!close);
  res->body() = std::move(body);
  res->prepare_payload();
  http::async_write(stream_, *res,
                    [self = shared_from_this(), res, close](beast::error_code ec, std::size_t) {
                      if (ec || close) {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
                        return;
                      }
                      self->read();
                    });
}

}  // namespace swarm::dashboard

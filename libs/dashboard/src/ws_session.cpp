// A WebSocket client: its protocol, its bounded queue, one write in flight at a time.
#include "sessions.hpp"
#include "swarm/dashboard/page_protocol.hpp"

namespace swarm::dashboard {
namespace {
constexpr int kSendBuffer = 64 * 1024;
}  // namespace

WsSession::WsSession(beast::tcp_stream stream, Server::Impl& server,
                     std::unique_ptr<ClientProtocol> protocol, std::string subprotocol)
    : ws_(std::move(stream)),
      server_(server),
      protocol_(std::move(protocol)),
      subprotocol_(std::move(subprotocol)),
      queue_(protocol_->wants_samples() ? server.options.sample_queue_messages
                                        : server.options.queue_messages) {
  beast::error_code ec;
  const auto ep = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  peer_ = ec ? "?" : ep.address().to_string() + ":" + std::to_string(ep.port());
}

WsSession::~WsSession() {
  if (!open_) return;
  --server_.stats->clients;
  if (protocol_->wants_samples()) --server_.stats->foxglove_clients;
  server_.log->info("{} client {} left ({} message(s) dropped for it)", protocol_->name(), peer_,
                    queue_.dropped());
}

void WsSession::start(http::request<http::string_body> request) {
  beast::get_lowest_layer(ws_).expires_never();
  // A fixed, small kernel buffer per client: a stalled browser holds at most this much there,
  // and its queue (dropping the oldest) takes over at once instead of after megabytes.
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(net::socket_base::send_buffer_size(kSendBuffer),
                                                   ignored);
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(
      websocket::stream_base::decorator([sub = subprotocol_](websocket::response_type& res) {
        res.set(http::field::server, "swarm-dashboard");
        if (!sub.empty()) res.set(http::field::sec_websocket_protocol, sub);
      }));
  ws_.read_message_max(server_.options.max_client_message_bytes);
  auto req = std::make_shared<http::request<http::string_body>>(std::move(request));
  ws_.async_accept(*req, [self = shared_from_this(), req](beast::error_code ec) {
    if (ec) return;
    self->open_ = true;
    ++self->server_.stats->clients;
    ++self->server_.stats->clients_total;
    if (self->protocol_->wants_samples()) ++self->server_.stats->foxglove_clients;
    self->server_.sessions.push_back(self);
    self->server_.log->info("{} client {} connected", self->protocol_->name(), self->peer_);
    for (auto& m : self->protocol_->opening()) self->send(std::move(m));
    self->read();
  });
}

void WsSession::read() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (!ec) return self->on_message();
    self->closing_ = true;
    // Only WebSocket protocol errors are the client's bad input (oversized or malformed frames,
    // bad masking, bad UTF-8); a closed or lost connection is not.
    const auto& websocket_errors = websocket::make_error_code(websocket::error::closed).category();
    if (ec == websocket::error::closed || ec.category() != websocket_errors) return;
    ++self->server_.stats->rejected_frames;
    self->server_.log->warn("{} client {} dropped: {}", self->protocol_->name(), self->peer_,
                            ec.message());
  });
}

void WsSession::on_message() {
  const auto data = buffer_.data();
  const auto* bytes = static_cast<const std::uint8_t*>(data.data());
  try {
    if (ws_.got_text()) {
      const std::string_view text(reinterpret_cast<const char*>(bytes), data.size());
      for (auto& m : protocol_->on_text(text)) send(std::move(m));
    } else {
      protocol_->on_binary(bytes, data.size());
    }
  } catch (const std::exception& e) {
    buffer_.consume(buffer_.size());
    return reject(e.what());
  }
  buffer_.consume(buffer_.size());
  read();
}

void WsSession::reject(const std::string& why) {
  ++server_.stats->rejected_frames;
  server_.log->warn("{} client {} sent bad input, closing: {}", protocol_->name(), peer_, why);
  closing_ = true;
  queue_.clear();
  ws_.async_close(websocket::close_reason(websocket::close_code::policy_error, "bad message"),
                  [self = shared_from_this()](beast::error_code) {});
}

void WsSession::send(Outgoing message) {
  if (!open_ || closing_) return;
  if (queue_.push(std::move(message))) ++server_.stats->dropped_messages;
  write();
}

void WsSession::write() {
  if (writing_ || closing_ || queue_.empty()) return;
  if (protocol_->resync_on_overflow() && queue_.take_overflow()) {
    // The page missed frames: start it again from a snapshot, and tell it how many it missed.
    queue_.clear();
    for (auto& m : protocol_->opening()) queue_.push(std::move(m));
    queue_.push(text_message(page_json({{"t", "drops"}, {"dropped", queue_.dropped()}})));
    queue_.take_overflow();
  }
  current_ = *queue_.pop();
  writing_ = true;
  ws_.binary(current_.binary);
  ws_.async_write(net::buffer(*current_.data),
                  [self = shared_from_this()](beast::error_code ec, std::size_t) {
                    self->writing_ = false;
                    self->current_ = {};
                    if (ec) {
                      self->closing_ = true;
                      return;
                    }
                    self->write();
                  });
}

}  // namespace swarm::dashboard

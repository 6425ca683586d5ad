// Which WebSocket protocols the server speaks: the page's and Foxglove's. Every topic of the table
// is one Foxglove channel (swarm::foxglove::system_channels(): id = its index + 1, the bus's
// BusSample::channel_id).
#include "swarm/dashboard/protocols.hpp"

#include "swarm/foxglove/session.hpp"

namespace swarm::dashboard {
namespace {

class FoxgloveProtocol : public ClientProtocol {
 public:
  explicit FoxgloveProtocol(std::string subprotocol)
      : subprotocol_(std::move(subprotocol)),
        session_("swarm-dashboard", swarm::foxglove::system_channels()) {}
  std::string name() const override { return subprotocol_; }
  std::vector<Outgoing> opening() override { return texts(session_.opening_messages()); }
  bool resync_on_overflow() const override { return false; }
  std::vector<Outgoing> on_text(std::string_view text) override {
    return texts(session_.on_client_text(text));
  }
  void on_binary(const std::uint8_t* data, std::size_t size) override {
    session_.on_client_binary(data, size);
  }
  std::vector<Outgoing> on_samples(const BusBatch& batch) override {
    std::vector<Outgoing> out;
    for (const auto& s : batch) {
      for (auto& f : session_.message_frames(s->channel_id, s->log_time_ns, s->cdr)) {
        out.push_back({std::make_shared<const std::string>(f.begin(), f.end()), true});
      }
    }
    return out;
  }
  bool wants_samples() const override { return true; }

 private:
  static std::vector<Outgoing> texts(std::vector<std::string> messages) {
    std::vector<Outgoing> out;
    for (auto& m : messages) out.push_back(text_message(std::move(m)));
    return out;
  }
  std::string subprotocol_;
  swarm::foxglove::Session session_;
};

}  // namespace

ProtocolFactory make_protocol_factory(std::function<std::vector<Outgoing>()> greeting,
                                      std::function<nlohmann::json()> extra_stats,
                                      std::function<void(const ReplayRequest&)> replay) {
  ProtocolFactory f;
  f.dashboard = [greeting, replay] { return std::make_unique<PageProtocol>(greeting, replay); };
  f.extra_stats = std::move(extra_stats);
  f.choose_subprotocol = [](const std::string& offered) {
    return swarm::foxglove::choose_subprotocol(offered);
  };
  f.make = [](const std::string& sub) -> std::unique_ptr<ClientProtocol> {
    return std::make_unique<FoxgloveProtocol>(sub);
  };
  return f;
}

}  // namespace swarm::dashboard

// The dashboard's HTTP and WebSocket endpoints under a seeded fuzzing run while a sim search
// streams: random bytes, mutated requests, oversized headers, random and oversized WebSocket
// frames, wrong tokens and origins, and clients that send half a request and stall. The program
// must not crash, must keep serving, must refuse and count what does not belong, and the search
// beside it must end as it would without it.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <random>

#include "dashboard/dashboard_client.hpp"
#include "system/system_support.hpp"

namespace {

using namespace std::chrono_literals;
using boost::asio::ip::tcp;
using swarm::test::ChildProcess;

constexpr const char* kToken = "0123456789abcdef0123456789abcdef";

/// One raw connection: connect, send `bytes`, read what comes for `wait`, close (or keep it, for a
/// stalled client). Never throws: a refused or reset connection is an answer too.
struct Raw {
  boost::asio::io_context io;
  tcp::socket socket{io};
  bool open(int port) {
    boost::system::error_code ec;
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)},
                   ec);
    return !ec;
  }
  void send(const std::string& bytes) {
    boost::system::error_code ec;
    boost::asio::write(socket, boost::asio::buffer(bytes), ec);
  }
  std::string read_for(std::chrono::milliseconds wait) {
    std::string got;
    const auto end = std::chrono::steady_clock::now() + wait;
    socket.non_blocking(true);
    char buf[4096];
    while (std::chrono::steady_clock::now() < end) {
      boost::system::error_code ec;
      const auto n = socket.read_some(boost::asio::buffer(buf), ec);
      if (ec == boost::asio::error::would_block) {
        std::this_thread::sleep_for(5ms);
        continue;
      }
      if (ec) break;
      got.append(buf, n);
      if (got.size() > 1 << 20) break;
    }
    return got;
  }
};

std::string random_bytes(std::mt19937& rng, std::size_t n) {
  std::string s(n, '\0');
  for (auto& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

/// A WebSocket frame from the client: masked (as a client must) or not, any opcode, a payload
/// length field that may lie about the payload.
std::string frame(std::mt19937& rng, std::uint8_t opcode, const std::string& payload, bool masked,
                  std::uint64_t claimed) {
  std::string f;
  f += static_cast<char>(0x80 | (opcode & 0x0f));
  const std::uint8_t mask_bit = masked ? 0x80 : 0;
  if (claimed < 126) {
    f += static_cast<char>(mask_bit | claimed);
  } else if (claimed < 65536) {
    f += static_cast<char>(mask_bit | 126);
    f += static_cast<char>(claimed >> 8);
    f += static_cast<char>(claimed & 0xff);
  } else {
    f += static_cast<char>(mask_bit | 127);
    for (int i = 7; i >= 0; --i) f += static_cast<char>((claimed >> (8 * i)) & 0xff);
  }
  std::string key = random_bytes(rng, 4);
  if (masked) f += key;
  for (std::size_t i = 0; i < payload.size(); ++i) {
    f += masked ? static_cast<char>(payload[i] ^ key[i % 4]) : payload[i];
  }
  return f;
}

std::string upgrade(int port, const std::string& target, const std::string& origin) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
         "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n"
         "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n" +
         (origin.empty() ? "" : "Origin: " + origin + "\r\n") + "\r\n";
}

TEST(DashboardFuzz, MalformedHttpAndWebSocketTrafficNeverCrashItAndTheSearchGoesOn) {
  swarm::test::TempDir dir;
  const int domain = swarm::test::test_domain();
  swarm::test::DashboardProcess dashboard(domain, dir.file("dashboard"), {"--token", kToken});
  const int port = dashboard.port();
  const std::string own = "http://127.0.0.1:" + std::to_string(port);
  auto launch = swarm::test::default_launch();
  launch["output_dir"] = dir.file("out");
  const auto file = dir.write("launch.json", launch.dump(2));
  ChildProcess search({swarm::test::bin("swarm-launch"), file, "--json", dir.file("result.json"),
                       "--domain", std::to_string(domain)},
                      {}, dir.file("launch"));

  std::mt19937 rng(20261224);
  const std::string good = "GET /?token=" + std::string(kToken) + " HTTP/1.1\r\nHost: x\r\n\r\n";
  int bad_tokens = 0, bad_origins = 0, answered = 0;
  std::vector<std::unique_ptr<Raw>> stalled;
  const auto until = std::chrono::steady_clock::now() + 20s;
  int cases = 0;
  for (; cases < 400 && std::chrono::steady_clock::now() < until; ++cases) {
    auto c = std::make_unique<Raw>();
    if (!c->open(port)) continue;
    switch (rng() % 7) {
      case 0:  // noise
        c->send(random_bytes(rng, 1 + rng() % 4096));
        break;
      case 1: {  // a good request with a few bytes flipped, inserted or cut
        std::string req = good;
        for (int k = 0, n = 1 + static_cast<int>(rng() % 6); k < n; ++k) {
          const std::size_t at = rng() % req.size();
          switch (rng() % 3) {
            case 0:
              req[at] = static_cast<char>(rng() & 0xff);
              break;
            case 1:
              req.insert(at, 1, static_cast<char>(rng() & 0xff));
              break;
            default:
              req.erase(at, 1);
          }
        }
        c->send(req);
        break;
      }
      case 2:  // a header far over the limit
        c->send("GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(70000 + rng() % 50000, 'a') +
                "\r\n\r\n");
        break;
      case 3:  // a wrong token on the page, /stats or a WebSocket
        ++bad_tokens;
        c->send(rng() % 2 ? "GET /stats?token=wrong HTTP/1.1\r\nHost: x\r\n\r\n"
                          : upgrade(port, "/ws?token=" + random_bytes(rng, 8), own));
        break;
      case 4:  // the right token, another page's origin
        ++bad_origins;
        c->send(upgrade(port, "/ws?token=" + std::string(kToken), "http://evil.example"));
        break;
      case 5: {  // a WebSocket, then frames of any kind
        c->send(upgrade(port, "/ws?token=" + std::string(kToken), own));
        c->read_for(100ms);
        for (int k = 0, n = 1 + static_cast<int>(rng() % 4); k < n; ++k) {
          const std::string payload = random_bytes(rng, rng() % 300);
          const auto opcode = static_cast<std::uint8_t>(rng() % 16);
          const std::uint64_t claimed =
              rng() % 4 == 0 ? (std::uint64_t{1} << (20 + rng() % 40)) : payload.size();
          c->send(frame(rng, opcode, payload, rng() % 5 != 0, claimed));
        }
        break;
      }
      default:  // half a request, then nothing: the server must time it out, not wait
        c->send(good.substr(0, 1 + rng() % (good.size() - 2)));
        stalled.push_back(std::move(c));
        continue;
    }
    if (!c->read_for(30ms).empty()) ++answered;
  }
  // The program serves on as before.
  EXPECT_TRUE(dashboard.process().running()) << dashboard.process().err();
  EXPECT_EQ(swarm::test::http_get(port, "/?token=" + std::string(kToken)).status, 200);
  const auto stats = nlohmann::json::parse(
      swarm::test::http_get(port, "/stats?token=" + std::string(kToken)).body);
  EXPECT_GE(stats["unauthorized"].get<int>(), 1) << stats.dump();
  EXPECT_GE(stats["refused_origin"].get<int>(), 1) << stats.dump();
  EXPECT_GT(stats["rejected_frames"].get<int>(), 0) << stats.dump();
  std::printf(
      "%d fuzz cases (%d wrong tokens, %d wrong origins, %zu stalled, %d answered); "
      "server counted %s\n",
      cases, bad_tokens, bad_origins, stalled.size(), answered, stats.dump().c_str());
  stalled.clear();
  // And the search beside it ended as any search does.
  ASSERT_EQ(search.wait(240s), 0) << search.err();
  const auto result = nlohmann::json::parse(swarm::test::read_file(dir.file("result.json")));
  EXPECT_TRUE(result["completed"].get<bool>()) << result.dump();
  EXPECT_EQ(result["termination"], "stalled") << result.dump();
  EXPECT_TRUE(dashboard.process().running()) << dashboard.process().err();
}

}  // namespace

// Who may watch, and what the page may run: every response carries the strict headers; on
// loopback no token is needed; with a token (given, or generated for a bind beyond loopback) the
// page, /stats and both WebSocket endpoints refuse a wrong or missing one with 401, counted and
// logged once per client; the page's own script and style need none.
#include <gtest/gtest.h>

#include <regex>

#include "dashboard/dashboard_client.hpp"
#include "lab/lab_network.hpp"

namespace {

using swarm::test::DashboardProcess;

constexpr const char* kToken = "lab-token-0123456789";

/// GET `target` with optional extra headers; status, the named response headers, body.
struct Reply {
  int status = 0;
  std::map<std::string, std::string> headers;
};

Reply get(int port, const std::string& target, const std::string& authorization = "") {
  namespace http = boost::beast::http;
  boost::asio::io_context ioc;
  boost::beast::tcp_stream stream(ioc);
  stream.connect(boost::asio::ip::tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"),
                                                static_cast<unsigned short>(port)));
  http::request<http::empty_body> req{http::verb::get, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!authorization.empty()) req.set(http::field::authorization, authorization);
  http::write(stream, req);
  boost::beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(stream, buffer, res);
  Reply r{static_cast<int>(res.result_int()), {}};
  for (const auto& f : res) r.headers[std::string(f.name_string())] = std::string(f.value());
  return r;
}

TEST(DashboardAccess, EveryResponseCarriesAStrictContentSecurityPolicyAndNoSniff) {
  swarm::test::TempDir dir;
  DashboardProcess d(swarm::test::test_domain(), dir.file("d"));
  for (const char* target : {"/", "/dashboard.js", "/dashboard.css", "/stats", "/nowhere"}) {
    auto r = get(d.port(), target);
    const auto& csp = r.headers["Content-Security-Policy"];
    EXPECT_NE(csp.find("default-src 'none'"), std::string::npos) << target << ": " << csp;
    EXPECT_NE(csp.find("script-src 'self'"), std::string::npos) << target;
    EXPECT_NE(csp.find("style-src 'self'"), std::string::npos) << target;
    EXPECT_NE(csp.find("connect-src 'self'"), std::string::npos) << target;
    EXPECT_NE(csp.find("frame-ancestors 'none'"), std::string::npos) << target;
    EXPECT_EQ(csp.find("unsafe-inline"), std::string::npos) << target;
    EXPECT_EQ(r.headers["X-Content-Type-Options"], "nosniff") << target;
    EXPECT_EQ(r.headers["Referrer-Policy"], "no-referrer") << target;
  }
  // The page holds no inline script or style for the policy to refuse.
  const auto page = swarm::test::http_get(d.port(), "/").body;
  EXPECT_EQ(page.find("<script>"), std::string::npos);
  EXPECT_EQ(page.find("<style"), std::string::npos);
  EXPECT_EQ(page.find("style=\""), std::string::npos);
}

TEST(DashboardAccess, OnLoopbackNoTokenIsNeeded) {
  swarm::test::TempDir dir;
  DashboardProcess d(swarm::test::test_domain(), dir.file("d"));
  EXPECT_EQ(get(d.port(), "/").status, 200);
  EXPECT_EQ(get(d.port(), "/stats").status, 200);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws", ""), 101);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/", "", "foxglove.websocket.v1"), 101);
  EXPECT_EQ(swarm::test::stats(d.port())["unauthorized"], 0);
  EXPECT_EQ(d.process().out().find("token="), std::string::npos) << d.process().out();
}

TEST(DashboardAccess, ATokenGuardsThePageStatsAndBothWebSocketsAndIsCountedAndLoggedOnce) {
  swarm::test::TempDir dir;
  DashboardProcess d(swarm::test::test_domain(), dir.file("d"), {"--token", kToken});
  const std::string token = kToken;
  EXPECT_NE(d.process().out().find("?token=" + token), std::string::npos) << d.process().out();
  EXPECT_EQ(get(d.port(), "/").status, 401);
  EXPECT_EQ(get(d.port(), "/?token=lab-token-0123456780").status, 401);  // one character off
  EXPECT_EQ(get(d.port(), "/index.html?token=").status, 401);
  EXPECT_EQ(get(d.port(), "/stats").status, 401);
  EXPECT_EQ(get(d.port(), "/stats", "Bearer wrong").status, 401);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws", ""), 401);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/", "", "foxglove.websocket.v1"), 401);
  // The page's code carries nothing of the run.
  EXPECT_EQ(get(d.port(), "/dashboard.js").status, 200);
  // The right token, in the URL or as a bearer.
  EXPECT_EQ(get(d.port(), "/?token=" + token).status, 200);
  EXPECT_EQ(get(d.port(), "/stats", "Bearer " + token).status, 200);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/ws?token=" + token, ""), 101);
  EXPECT_EQ(swarm::test::upgrade_status(d.port(), "/?token=" + token, "", "foxglove.websocket.v1"),
            101);
  const auto counters =
      nlohmann::json::parse(swarm::test::http_get(d.port(), "/stats?token=" + token).body);
  EXPECT_EQ(counters["unauthorized"], 7);
  d.process().signal(SIGTERM);
  d.process().wait(std::chrono::seconds(10));
  const auto log = d.process().err();
  const std::regex refused("refused .* from 127\\.0\\.0\\.1: wrong or missing token");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(log.begin(), log.end(), refused), std::sregex_iterator()),
      1)
      << log;
  EXPECT_EQ(log.find(token), std::string::npos) << "the token in the log: " << log;
}

TEST(DashboardAccess, ABindBeyondLoopbackGeneratesATokenPrintedInTheUrl) {
  // A lab interface: an address of a network namespace of the test's own.
  swarm::test::LabNetwork net(1);
  swarm::test::TempDir dir;
  auto argv = net.in_host(0);
  for (const auto& a : {swarm::test::bin("swarm-dashboard"), std::string("--bind"), net.address(0),
                        std::string("--port"), std::string("18080"), std::string("--domain"),
                        std::to_string(swarm::test::test_domain())})
    argv.push_back(a);
  swarm::test::ChildProcess d(argv, {}, dir.file("d"));
  const std::regex url("http://" + std::regex_replace(net.address(0), std::regex("\\."), "\\.") +
                       ":18080/\\?token=([0-9a-f]{32})");
  std::smatch m;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::string out;
  while (!std::regex_search(out = d.out(), m, url) && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(m.empty()) << out << d.err();
  const std::string base = "http://" + net.address(0) + ":18080/";
  const auto status = [&](const std::string& target) {
    const std::string command = "ip netns exec " + net.ns(0) +
                                " curl -s -o /dev/null -w '%{http_code}' '" + base + target + "'";
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[16] = {0};
    const auto n = std::fread(buffer, 1, sizeof buffer - 1, pipe);
    ::pclose(pipe);
    return std::string(buffer, n);
  };
  EXPECT_EQ(status(""), "401");
  EXPECT_EQ(status("?token=" + m[1].str()), "200");
  d.signal(SIGTERM);
  EXPECT_EQ(d.wait(std::chrono::seconds(10)), 0) << d.err();
}

TEST(DashboardAccess, ABadTokenIsOneLineNamingTheOptionAndExit2) {
  swarm::test::TempDir dir;
  swarm::test::ChildProcess p({swarm::test::bin("swarm-dashboard"), "--token", "short<script>"}, {},
                              dir.file("p"));
  EXPECT_EQ(p.wait(std::chrono::seconds(20)), 2);
  const auto err = p.err();
  EXPECT_EQ(err.rfind("swarm-dashboard: error: --token: must be 16-128 characters", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

}  // namespace

#include "swarm/dashboard/access.hpp"

#include <boost/asio/ip/address.hpp>
#include <random>

#include "swarm/core/error.hpp"

namespace swarm::dashboard {

bool is_loopback_bind(std::string_view bind) {
  if (bind == "localhost") return true;
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(std::string(bind), ec);
  return !ec && address.is_loopback();
}

std::string generate_token() {
  std::random_device source;  // the kernel's random source on Linux
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 8; ++i) {
    const auto word = source();
    for (int nibble = 0; nibble < 4; ++nibble) token += kHex[(word >> (4 * nibble)) & 0xF];
  }
  return token;
}

void check_token(std::string_view token) {
  const bool safe = token.find_first_not_of(
                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                        "0123456789._~-") == std::string_view::npos;
  if (token.size() < 16 || token.size() > 128 || !safe) {
    throw_input_error("--token", "",
                      "must be 16-128 characters of letters, digits and . _ ~ - (it goes into the "
                      "page's URL unescaped)",
                      std::string(token.substr(0, 128)));
  }
}

bool same_secret(std::string_view a, std::string_view b) {
  unsigned char difference = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) difference |= static_cast<unsigned char>(a[i] ^ b[i]);
  return difference == 0;
}

std::string token_of(std::string_view target, std::string_view authorization) {
  const auto query = target.find('?');
  if (query != std::string_view::npos) {
    auto rest = target.substr(query + 1);
    while (!rest.empty()) {
      const auto end = rest.find('&');
      const auto pair = rest.substr(0, end);
      if (pair.substr(0, 6) == "token=") return std::string(pair.substr(6));
      if (end == std::string_view::npos) break;
      rest = rest.substr(end + 1);
    }
  }
  constexpr std::string_view kBearer = "Bearer ";
  if (authorization.substr(0, kBearer.size()) == kBearer)
    return std::string(authorization.substr(kBearer.size()));
  return "";
}

}  // namespace swarm::dashboard

#pragma once
// Who may watch: the token a dashboard bound beyond loopback requires (on the page, /stats and
// both WebSocket endpoints), compared in constant time, and the headers that keep the page's own
// scripts the only ones that run.
#include <string>
#include <string_view>

namespace swarm::dashboard {

/// True for an address only this host can reach (127.0.0.0/8, ::1, localhost).
bool is_loopback_bind(std::string_view bind);

/// A fresh token: 32 hex digits from the system's random source.
std::string generate_token();

/// A token given on the command line: 16-128 characters of [A-Za-z0-9._~-] (safe in a URL
/// unescaped). InputError naming --token otherwise.
void check_token(std::string_view token);

/// Equal strings, in time that depends on their lengths only, not on where they differ.
bool same_secret(std::string_view a, std::string_view b);

/// The token a request carries: `?token=T` in its target, else `Authorization: Bearer T`; "".
std::string token_of(std::string_view target, std::string_view authorization);

/// Content-Security-Policy of every response: scripts, styles and connections to this server
/// only, no frames, no plugins, no forms.
inline constexpr const char* kContentSecurityPolicy =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

}  // namespace swarm::dashboard

#include "swarm/core/shutdown.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <thread>

namespace swarm {
namespace {
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};

extern "C" void on_signal(int sig) {
  // Async-signal-safe: only lock-free atomics here.
  g_signal.store(sig);
  g_requested.store(true);
}
}  // namespace

void Shutdown::install_signal_handlers() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool Shutdown::requested() { return g_requested.load(); }
void Shutdown::request() { g_requested.store(true); }
int Shutdown::signal_number() { return g_signal.load(); }

bool Shutdown::wait_for(std::chrono::nanoseconds timeout) {
  // Polling in small steps keeps this async-signal-safe (no condition variable in the handler).
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!requested()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= end) break;
    std::this_thread::sleep_for(
        std::min<std::chrono::nanoseconds>(end - now, std::chrono::milliseconds(10)));
  }
  return requested();
}

Deadline::Deadline(std::optional<double> seconds) {
  if (seconds && *seconds > 0) {
    at_ = std::chrono::steady_clock::now() +
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(*seconds));
  }
}

bool Deadline::expired() const { return at_ && std::chrono::steady_clock::now() >= *at_; }

std::chrono::nanoseconds Deadline::remaining(std::chrono::nanoseconds cap) const {
  if (!at_) return cap;
  const auto left = *at_ - std::chrono::steady_clock::now();
  if (left <= std::chrono::nanoseconds::zero()) return std::chrono::nanoseconds::zero();
  return std::min<std::chrono::nanoseconds>(left, cap);
}

}  // namespace swarm

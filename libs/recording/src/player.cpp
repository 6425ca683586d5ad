#include "swarm/recording/player.hpp"

#include <algorithm>
#include <limits>

namespace swarm::recording {

const char* to_string(TimeBase base) { return base == TimeBase::kSource ? "source" : "receive"; }

Player::Player(std::vector<std::int64_t> receive_ns, std::vector<std::int64_t> source_ns,
               std::vector<std::size_t> iteration_starts, double rate, TimeBase base,
               std::int64_t now_ns)
    : receive_ns_(std::move(receive_ns)),
      source_ns_(std::move(source_ns)),
      iteration_starts_(std::move(iteration_starts)),
      rate_(rate > 0 ? rate : 0.0),
      base_(base),
      anchor_now_ns_(now_ns) {
  if (source_ns_.size() != receive_ns_.size()) source_ns_ = receive_ns_;
}

std::int64_t Player::stamp(std::size_t i) const {
  const auto& s = base_ == TimeBase::kSource ? source_ns_ : receive_ns_;
  return s.empty() ? 0 : s[i] - s.front();
}

std::int64_t Player::media_ns(std::int64_t now_ns) const {
  if (paused_ || rate_ == 0.0) return anchor_media_ns_;
  return anchor_media_ns_ +
         static_cast<std::int64_t>(static_cast<double>(now_ns - anchor_now_ns_) * rate_);
}

std::int64_t Player::length_ns() const { return size() == 0 ? 0 : stamp(size() - 1); }

std::optional<std::size_t> Player::take_due(std::int64_t now_ns) {
  if (paused_ || finished()) return std::nullopt;
  if (rate_ != 0.0 && stamp(position_) > media_ns(now_ns)) return std::nullopt;
  if (rate_ == 0.0) anchor_media_ns_ = std::max(anchor_media_ns_, stamp(position_));
  return position_++;
}

std::optional<std::int64_t> Player::next_due_ns(std::int64_t now_ns) const {
  if (paused_ || finished()) return std::nullopt;
  const std::int64_t ahead = stamp(position_) - media_ns(now_ns);
  if (rate_ == 0.0 || ahead <= 0) return now_ns;
  return now_ns + static_cast<std::int64_t>(static_cast<double>(ahead) / rate_);
}

void Player::pause(std::int64_t now_ns) {
  if (paused_) return;
  anchor_media_ns_ = media_ns(now_ns);
  anchor_now_ns_ = now_ns;
  paused_ = true;
}

void Player::resume(std::int64_t now_ns) {
  if (!paused_) return;
  anchor_now_ns_ = now_ns;
  paused_ = false;
}

bool Player::set_rate(double rate, std::int64_t now_ns) {
  if (!(rate >= 0) || rate > 1e6) return false;
  anchor_media_ns_ = media_ns(now_ns);
  anchor_now_ns_ = now_ns;
  rate_ = rate;
  return true;
}

void Player::anchor_at_position(std::int64_t now_ns) {
  anchor_media_ns_ = finished() ? length_ns() : stamp(position_);
  anchor_now_ns_ = now_ns;
}

bool Player::seek_iteration(std::size_t k, std::int64_t now_ns) {
  if (k >= iteration_starts_.size()) return false;
  position_ = std::min(iteration_starts_[k], size());
  anchor_at_position(now_ns);
  return true;
}

void Player::set_time_base(TimeBase base, std::int64_t now_ns) {
  if (base == base_) return;
  base_ = base;
  anchor_at_position(now_ns);
}

std::size_t Player::iteration() const {
  const auto it = std::upper_bound(iteration_starts_.begin(), iteration_starts_.end(), position_);
  return it == iteration_starts_.begin()
             ? 0
             : static_cast<std::size_t>(it - iteration_starts_.begin()) - 1;
}

}  // namespace swarm::recording

#pragma once
// The timing of a replay that a person steers: which recorded message is due when, through
// pauses, changes of rate, seeks to an iteration and a switch of time base. Pure: the caller owns
// the clock (any monotonic ns), the messages and the writers; tests drive it with made-up times.
//
// Media time is the recording's own time since its first message, in the chosen time base: the
// receive stamps (when the recorder took each message: the run as the recorder saw it) or the
// source stamps (when each writer wrote it). While playing it advances at `rate` times the
// caller's clock; paused, it stands. Message i is due once media time reaches its stamp (minus
// the first message's). Messages are written in recorded (receive) order either way; with source
// stamps a message stamped earlier than one before it is due at once. Rate 0: no waiting at all.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swarm::recording {

enum class TimeBase { kReceive, kSource };
const char* to_string(TimeBase base);

class Player {
 public:
  /// `receive_ns` and `source_ns`: each message's stamps, in recorded order (same size);
  /// `iteration_starts[k]`: the index of the first message of iteration k (ascending; may be
  /// empty when the recording has no iterations).
  Player(std::vector<std::int64_t> receive_ns, std::vector<std::int64_t> source_ns,
         std::vector<std::size_t> iteration_starts, double rate, TimeBase base,
         std::int64_t now_ns);

  /// The next message, when it is due at `now_ns` (then the position moves past it); nothing
  /// while paused, before it is due, or once finished.
  std::optional<std::size_t> take_due(std::int64_t now_ns);
  /// When the next message will be due (caller's clock); nothing while paused or finished.
  std::optional<std::int64_t> next_due_ns(std::int64_t now_ns) const;

  void pause(std::int64_t now_ns);
  void resume(std::int64_t now_ns);
  void toggle(std::int64_t now_ns) { paused_ ? resume(now_ns) : pause(now_ns); }
  /// Rate > 0 (1 = as recorded), or 0 (no waiting). Returns false (and keeps the rate) otherwise.
  bool set_rate(double rate, std::int64_t now_ns);
  /// Moves to the first message of iteration k; false when the recording has no iteration k.
  bool seek_iteration(std::size_t k, std::int64_t now_ns);
  void set_time_base(TimeBase base, std::int64_t now_ns);

  bool finished() const { return position_ >= size(); }
  bool paused() const { return paused_; }
  double rate() const { return rate_; }
  TimeBase time_base() const { return base_; }
  std::size_t position() const { return position_; }  ///< the next message to write
  std::size_t size() const { return receive_ns_.size(); }
  /// The iteration of the next message (the last one whose first message has been reached).
  std::size_t iteration() const;
  std::size_t iterations() const { return iteration_starts_.size(); }
  /// Media time now, ns since the first message, in the current time base.
  std::int64_t media_ns(std::int64_t now_ns) const;
  /// Media time of the whole recording (its last message), in the current time base.
  std::int64_t length_ns() const;

 private:
  std::int64_t stamp(std::size_t i) const;  ///< message i's media time
  /// Media time continues from the message at the position (after a seek or a base switch).
  void anchor_at_position(std::int64_t now_ns);

  std::vector<std::int64_t> receive_ns_, source_ns_;
  std::vector<std::size_t> iteration_starts_;
  double rate_;
  TimeBase base_;
  bool paused_ = false;
  std::size_t position_ = 0;
  std::int64_t anchor_now_ns_;  ///< caller's time at which media time was anchor_media_ns_
  std::int64_t anchor_media_ns_ = 0;
};

}  // namespace swarm::recording

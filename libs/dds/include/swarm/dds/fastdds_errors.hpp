#pragma once
// The errors Fast DDS logs, kept so that a caller can tell whether one step (loading an XML
// profiles file, creating a secured participant) logged any, and name it. Fast DDS reports a
// profile it could not add (a transport or profile name already taken) only in its log, and
// carries on with what it had: a secured run must not.
#include <cstddef>
#include <string>
#include <vector>

namespace swarm::dds {

/// Registers the consumer that keeps Fast DDS's errors (once per process; forward_fastdds_log
/// keeps it registered).
void capture_fastdds_errors();

/// How many errors Fast DDS has logged so far in this process, after every log entry queued
/// before the call has been consumed. A mark for fastdds_errors_since().
std::size_t fastdds_error_mark();

/// The errors logged after `mark` (at most the last 32), oldest first, as "[CATEGORY] message".
std::vector<std::string> fastdds_errors_since(std::size_t mark);

namespace detail {
/// Registers the capturing consumer with Fast DDS's log (forward_fastdds_log, after it cleared
/// the consumers).
void register_error_capture();
}  // namespace detail

}  // namespace swarm::dds

#pragma once
// The optional resume file: the latest swarm state written to disk every iteration (write to a
// temporary file, then rename, so a kill at any moment leaves the previous or the new state, never
// half of one). Transient-local DDS data lives in its writer: when the optimizer is killed its
// swarm state is gone from the bus unless another participant re-publishes it, so this file is
// what lets a restarted optimizer resume on its own.
#include <optional>
#include <string>

#include "swarm/msg/types.hpp"

namespace swarm::optimizer {

/// Writes the fields a resume needs (run id, iteration, termination, particles' liveness, Gbest,
/// engine state). Returns false (and leaves the old file) when it cannot write.
bool save_state_file(const std::string& path, const swarm::msg::SwarmState& state);

/// The state saved in `path`; nothing when there is no file. A file that cannot be read back is
/// reported in `problem` and gives nothing.
std::optional<swarm::msg::SwarmState> load_state_file(const std::string& path,
                                                      std::string* problem);

}  // namespace swarm::optimizer

#pragma once
// The text of every idl/*.idl file, embedded in the build (idl/embed_idl_texts.cmake), in the order
// fastddsgen is given them (Common first: every other file but Foxglove.idl includes it and nothing
// else).
#include <string>
#include <vector>

namespace swarm::msg {

struct IdlFile {
  const char* name;  ///< file name, e.g. "Pose.idl"
  const char* text;  ///< the whole file as written
};

const std::vector<IdlFile>& idl_files();

}  // namespace swarm::msg

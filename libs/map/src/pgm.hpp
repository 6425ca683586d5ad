#pragma once
// Netpbm grey images (PGM): binary P5 (8 or 16 bits a sample) and ASCII P2, with comments in the
// header. What map_server images are; nothing more of Netpbm is needed.
#include <cstdint>
#include <string>
#include <vector>

namespace swarm::map::detail {

struct GreyImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<std::uint16_t> samples;  ///< row by row from the top row, as stored
};

/// Parses a PGM file's bytes; throws swarm::InputError naming `source` and what is wrong (not
/// P5/P2, a bad header value, fewer or more samples than the header says).
GreyImage parse_pgm(const std::string& bytes, const std::string& source);

}  // namespace swarm::map::detail

#pragma once
// Reading a floor map in the ROS map_server format, what navigation2, slam_toolbox and
// cartographer write: a YAML file
//
//   image: flat.pgm          # relative to the YAML file
//   resolution: 0.04         # metres per cell, > 0
//   origin: [0.0, 0.0, 0.0]  # world position (m) of the image's lower-left cell, and yaw (0 only)
//   negate: 0                # 1: white is occupied
//   occupied_thresh: 0.65    # occupancy p above this: occupied
//   free_thresh: 0.196       # below this: free; between: unknown
//   mode: trinary            # or scale (values between the thresholds are unknown here too)
//   unknown: occupied        # this project's own key: "free" lets robots plan through unknown
//
// and a PGM image (P5 or P2; row 0 at the top). A cell's occupancy is p = (maxval - v) / maxval
// (v / maxval with negate: 1).
#include <filesystem>
#include <string>

#include "swarm/map/occupancy_grid.hpp"

namespace swarm::map {

struct MapFile {
  std::filesystem::path yaml_path;   ///< absolute
  std::filesystem::path image_path;  ///< absolute
  OccupancyGrid grid;
  bool unknown_is_free = false;
  /// "fnv1a64:<16 hex digits>" over the YAML's and the image's bytes, for a run's provenance
  /// (which map it ran on; not a security measure).
  std::string digest;
};

/// Reads and checks a map; every problem is one swarm::InputError naming the file, the key and
/// the value: a missing file, an image that is not P5/P2 or whose size does not match its header,
/// a resolution <= 0, an origin that is not three numbers (or a yaw that is not 0), thresholds
/// outside [0, 1] or free_thresh >= occupied_thresh, an unknown mode.
MapFile load_map_file(const std::filesystem::path& yaml_path);

}  // namespace swarm::map

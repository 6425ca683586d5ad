#pragma once
// The pictures of a run, drawn from its recording: robot trajectories over the field (with the
// obstacles, the source and the swarm's estimate), and Gbest per iteration.
#include <filesystem>
#include <string>

#include "swarm/world/world.hpp"

namespace swarm::launch {

struct RunPictures {
  std::filesystem::path trajectories;
  std::filesystem::path gbest;
};

RunPictures draw_run_pictures(const swarm::world::World& world,
                              const std::filesystem::path& recording, const std::string& run_id,
                              const std::filesystem::path& out_dir);

}  // namespace swarm::launch

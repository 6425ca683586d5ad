#include "swarm/recording/floor_map_row.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "swarm/map/map_file.hpp"

namespace swarm::recording {
namespace {

std::vector<std::uint8_t> bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::optional<MapRow> floor_map_of_run(const std::string& config_json, std::string& why) {
  why.clear();
  const auto config = nlohmann::json::parse(config_json, nullptr, false);
  if (!config.is_object()) return std::nullopt;
  const auto world = config.find("resolved_world");
  if (world == config.end() || !world->is_object()) return std::nullopt;
  const auto obstacles = world->find("obstacles");
  if (obstacles == world->end() || !obstacles->is_object() || !obstacles->contains("map") ||
      !(*obstacles)["map"].is_string()) {
    return std::nullopt;
  }
  const std::string named = (*obstacles)["map"].get<std::string>();
  const std::string digest = obstacles->value("digest", "");
  try {
    const map::MapFile file = map::load_map_file(named);
    if (!digest.empty() && file.digest != digest) {
      why = named + " is not the map the run named (" + file.digest + ", the run " + digest + ")";
      return std::nullopt;
    }
    MapRow row;
    row.digest = file.digest;
    row.yaml_name = file.yaml_path.filename().string();
    row.yaml = bytes_of(file.yaml_path);
    row.image_name = file.image_path.filename().string();
    row.image = bytes_of(file.image_path);
    return row;
  } catch (const std::exception& e) {
    why = e.what();
    return std::nullopt;
  }
}

}  // namespace swarm::recording

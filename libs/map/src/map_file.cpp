#include "swarm/map/map_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "pgm.hpp"
#include "swarm/core/error.hpp"

namespace swarm::map {
namespace {

std::string read_bytes(const std::filesystem::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path.string(), "", std::string("cannot open the ") + what);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string fnv1a64(const std::string& a, const std::string& b) {
  std::uint64_t h = 14695981039346656037ull;
  for (const std::string* part : {&a, &b}) {
    for (unsigned char c : *part) {
      h ^= c;
      h *= 1099511628211ull;
    }
  }
  std::ostringstream out;
  out << "fnv1a64:" << std::hex << std::setw(16) << std::setfill('0') << h;
  return out.str();
}

/// The node's text as given, for messages.
std::string text_of(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

double number(const YAML::Node& node, const std::string& source, const std::string& key) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw_input_error(source, key, "must be a number", text_of(node));
  }
  return value;
}

double optional_threshold(const YAML::Node& root, const std::string& source, const std::string& key,
                          double fallback) {
  if (!root[key]) return fallback;
  const double value = number(root[key], source, key);
  if (value < 0.0 || value > 1.0) {
    throw_input_error(source, key, "must be within [0, 1]", text_of(root[key]));
  }
  return value;
}

}  // namespace

MapFile load_map_file(const std::filesystem::path& yaml_path_in) {
  const std::filesystem::path yaml_path = std::filesystem::absolute(yaml_path_in);
  const std::string source = yaml_path_in.string();
  const std::string yaml_bytes = read_bytes(yaml_path, "map file");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_bytes);
  } catch (const YAML::Exception& e) {
    throw_input_error(source + ":" + std::to_string(e.mark.line + 1), "",
                      "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw_input_error(source, "", "a map file is a YAML mapping of keys");

  if (!root["image"] || !root["image"].IsScalar() || root["image"].Scalar().empty()) {
    throw_input_error(source, "image", "missing: the map's PGM image file");
  }
  const double resolution_m = [&] {
    if (!root["resolution"]) throw_input_error(source, "resolution", "missing (metres per cell)");
    const double r = number(root["resolution"], source, "resolution");
    if (r <= 0.0)
      throw_input_error(source, "resolution", "must be positive", text_of(root["resolution"]));
    return r;
  }();
  const YAML::Node origin = root["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3) {
    throw_input_error(source, "origin", "must be three numbers [x, y, yaw]",
                      origin ? text_of(origin) : "missing");
  }
  const double ox = number(origin[0], source, "origin[0]");
  const double oy = number(origin[1], source, "origin[1]");
  const double yaw = number(origin[2], source, "origin[2]");
  if (yaw != 0.0) {
    throw_input_error(source, "origin[2]", "a rotated map (yaw other than 0) is not supported",
                      text_of(origin[2]));
  }
  int negate = 0;
  if (root["negate"]) {
    const double n = number(root["negate"], source, "negate");
    if (n != 0.0 && n != 1.0)
      throw_input_error(source, "negate", "must be 0 or 1", text_of(root["negate"]));
    negate = static_cast<int>(n);
  }
  const double occupied_thresh = optional_threshold(root, source, "occupied_thresh", 0.65);
  const double free_thresh = optional_threshold(root, source, "free_thresh", 0.196);
  if (free_thresh >= occupied_thresh) {
    throw_input_error(source, "free_thresh", "must be below occupied_thresh",
                      std::to_string(free_thresh) + " >= " + std::to_string(occupied_thresh));
  }
  if (root["mode"]) {
    const std::string mode =
        root["mode"].IsScalar() ? root["mode"].Scalar() : text_of(root["mode"]);
    if (mode != "trinary" && mode != "scale") {
      throw_input_error(source, "mode", "must be trinary or scale", mode);
    }
  }
  bool unknown_is_free = false;
  if (root["unknown"]) {
    const std::string unknown = text_of(root["unknown"]);
    if (unknown != "occupied" && unknown != "free") {
      throw_input_error(source, "unknown", "must be occupied or free", unknown);
    }
    unknown_is_free = unknown == "free";
  }

  std::filesystem::path image_path = root["image"].Scalar();
  if (image_path.is_relative()) image_path = yaml_path.parent_path() / image_path;
  if (!std::filesystem::exists(image_path)) {
    throw_input_error(source, "image", "the image file does not exist", image_path.string());
  }
  const std::string image_bytes = read_bytes(image_path, "map image");
  const detail::GreyImage image = detail::parse_pgm(image_bytes, image_path.string());

  std::vector<Cell> cells(image.samples.size());
  const double max_value = image.max_value;
  for (int image_row = 0; image_row < image.height; ++image_row) {
    const int row = image.height - 1 - image_row;  // the image's top row is the grid's last
    for (int col = 0; col < image.width; ++col) {
      const double v =
          image
              .samples[static_cast<std::size_t>(image_row) * static_cast<std::size_t>(image.width) +
                       static_cast<std::size_t>(col)];
      const double p = negate ? v / max_value : (max_value - v) / max_value;
      const Cell state = p > occupied_thresh ? Cell::kOccupied
                         : p < free_thresh   ? Cell::kFree
                                             : Cell::kUnknown;
      cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(col)] = state;
    }
  }
  OccupancyGrid grid(image.width, image.height, resolution_m * 1000.0,
                     Eigen::Vector2d(ox * 1000.0, oy * 1000.0), std::move(cells));
  return MapFile{yaml_path, std::filesystem::absolute(image_path), std::move(grid), unknown_is_free,
                 fnv1a64(yaml_bytes, image_bytes)};
}

}  // namespace swarm::map

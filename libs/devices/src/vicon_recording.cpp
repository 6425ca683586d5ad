// Loading recorded Vicon frames (CSV or JSONL) for swarm-vicon-replay.
#include <cmath>
#include <fstream>
#include <sstream>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/devices/vicon_emulator.hpp"

namespace swarm::devices {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double parse_double(const std::string& where, const char* field, const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw_input_error(where, field, "must be a finite number", text);
}

void add_frame(std::vector<ViconFrame>& frames, std::uint32_t number, codecs::ViconObject obj,
               const std::string& where) {
  if (obj.name.empty() || obj.name.size() > codecs::kViconNameBytes) {
    throw_input_error(where, "object", "must be 1 to 24 characters", obj.name);
  }
  if (frames.empty() || frames.back().frame_number != number) {
    if (!frames.empty() && number < frames.back().frame_number) {
      throw_input_error(where, "frame", "frame numbers must increase", std::to_string(number));
    }
    frames.push_back({number, {}});
  }
  if (frames.back().objects.size() >= 255) {
    throw_input_error(where, "object", "more than 255 objects in one frame", obj.name);
  }
  frames.back().objects.push_back(std::move(obj));
}

std::uint32_t parse_frame_number(const std::string& where, const std::string& text) {
  try {
    std::size_t used = 0;
    const unsigned long long v = std::stoull(text, &used);
    if (used == text.size() && v <= 0xFFFFFFFFull && text.find('-') == std::string::npos) {
      return static_cast<std::uint32_t>(v);
    }
  } catch (const std::exception&) {
  }
  throw_input_error(where, "frame", "must be an integer in [0, 4294967295]", text);
}

}  // namespace

std::vector<ViconFrame> load_vicon_recording(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw_input_error(name, "", "cannot be read");
  const std::string ext = file.extension().string();
  if (ext != ".csv" && ext != ".jsonl") {
    throw_input_error(name, "", "must end in .csv or .jsonl");
  }
  std::vector<ViconFrame> frames;
  std::string line;
  std::size_t line_no = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = name + ":" + std::to_string(line_no);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line.compare(first, 2, "//") == 0) {
      continue;  // blank lines and comments
    }
    if (ext == ".csv") {
      const auto cells = split_csv(line);
      if (!header_seen) {
        header_seen = true;
        if (cells.size() != 8 || cells[0] != "frame" || cells[1] != "object") {
          throw_input_error(where, "header",
                            "must be frame,object,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad", line);
        }
        continue;
      }
      if (cells.size() != 8)
        throw_input_error(where, "", "expected 8 columns", std::to_string(cells.size()));
      codecs::ViconObject o;
      o.name = cells[1];
      const char* fields[] = {"x_mm", "y_mm", "z_mm", "rx_rad", "ry_rad", "rz_rad"};
      for (int k = 0; k < 3; ++k) {
        o.translation_mm[k] = parse_double(where, fields[k], cells[2 + k]);
        o.rotation_rad[k] = parse_double(where, fields[3 + k], cells[5 + k]);
      }
      add_frame(frames, parse_frame_number(where, cells[0]), std::move(o), where);
    } else {
      const ConfigNode node = ConfigNode::parse(line, where);
      node.reject_unknown_keys({"frame", "objects"});
      const auto number =
          static_cast<std::uint32_t>(node.integer("frame", std::nullopt, 0, 0xFFFFFFFFll));
      const auto objects = node.elements("objects");
      if (objects.empty()) {
        if (!frames.empty() && number <= frames.back().frame_number) {
          throw_input_error(where, "frame", "frame numbers must increase", std::to_string(number));
        }
        frames.push_back({number, {}});
      }
      for (const ConfigNode& obj : objects) {
        obj.reject_unknown_keys({"name", "t", "r"});
        codecs::ViconObject o;
        o.name = obj.string("name", std::nullopt);
        const auto t = obj.numbers("t", -1e7, 1e7);
        const auto r =
            obj.has("r") ? obj.numbers("r", -100.0, 100.0) : std::vector<double>{0, 0, 0};
        if (t.size() != 3) obj.fail("t", "must be [x_mm, y_mm, z_mm]");
        if (r.size() != 3) obj.fail("r", "must be [rx_rad, ry_rad, rz_rad]");
        for (int k = 0; k < 3; ++k) {
          o.translation_mm[k] = t[k];
          o.rotation_rad[k] = r[k];
        }
        add_frame(frames, number, std::move(o), where);
      }
    }
  }
  if (frames.empty()) throw_input_error(name, "", "holds no frames");
  return frames;
}

}  // namespace swarm::devices

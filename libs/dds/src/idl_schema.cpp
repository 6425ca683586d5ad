#include "swarm/dds/idl_schema.hpp"

#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "swarm/dds/dynamic.hpp"
#include "swarm/msg/idl_texts.hpp"

namespace swarm::dds {
namespace {

std::string without_preprocessor_lines(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '#') continue;
    out += line;
    out += '\n';
  }
  return out;
}

// "swarm::msg::RobotPose" -> "RobotPose".
std::string short_name(const std::string& idl_name) {
  const auto colon = idl_name.rfind("::");
  return colon == std::string::npos ? idl_name : idl_name.substr(colon + 2);
}

IdlSchema build_schema(const std::string& idl_name) {
  const auto& files = msg::idl_files();
  const std::regex defines("\\b(struct|enum)\\s+" + short_name(idl_name) + "\\s*\\{");
  for (const auto& file : files) {
    if (!std::regex_search(file.text, defines)) continue;
    IdlSchema schema{idl_name, ""};
    const std::string own = file.name;
    // Common.idl first when the file builds on it (Foxglove.idl stands alone).
    const bool uses_common =
        std::string(file.text).find("#include \"" + std::string(files.front().name) + "\"") !=
        std::string::npos;
    if (own != files.front().name && uses_common) {
      schema.text = without_preprocessor_lines(files.front().text);
    }
    schema.text += without_preprocessor_lines(file.text);
    return schema;
  }
  throw std::invalid_argument("type '" + idl_name + "' is defined by no file of idl/");
}

}  // namespace

const IdlSchema& idl_schema(const std::string& type_name) {
  static std::mutex mutex;
  static std::map<std::string, IdlSchema> cache;
  const std::string idl_name = idl_type_name(type_name);
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(idl_name);
  if (it == cache.end()) it = cache.emplace(idl_name, build_schema(idl_name)).first;
  return it->second;
}

}  // namespace swarm::dds

#pragma once
// Typed access to JSON configuration files. Every accessor checks type and range and, on a bad
// field, throws InputError naming the file, the JSON path of the field and the offending value,
// e.g. "sim.json: robots[1].rate_hz: must be in [0.1, 1000] (got -5)".
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm {

class ConfigNode {
 public:
  /// Reads and parses a JSON file; a missing, unreadable or malformed file is an InputError.
  static ConfigNode load_file(const std::filesystem::path& file);
  /// Parses JSON text; `source` names it in errors (a file name, "--set", "<stdin>").
  static ConfigNode parse(std::string_view text, std::string source);
  /// Wraps an existing document (e.g. defaults built in code).
  static ConfigNode from_json(nlohmann::json doc, std::string source);

  bool has(std::string_view key) const;
  bool is_object() const;
  bool is_array() const;
  std::size_t size() const;

  double number(std::string_view key, std::optional<double> fallback, double lo, double hi) const;
  std::int64_t integer(std::string_view key, std::optional<std::int64_t> fallback, std::int64_t lo,
                       std::int64_t hi) const;
  bool boolean(std::string_view key, std::optional<bool> fallback) const;
  /// A string; when `allowed` is not empty the value must be one of them.
  std::string string(std::string_view key, std::optional<std::string> fallback,
                     std::initializer_list<std::string_view> allowed = {}) const;
  std::string string(std::string_view key, std::optional<std::string> fallback,
                     const std::vector<std::string_view>& allowed) const;
  std::vector<double> numbers(std::string_view key, double lo, double hi) const;

  ConfigNode child(std::string_view key) const;  ///< required object or array member
  ConfigNode at(std::size_t index) const;        ///< element of an array node
  std::vector<ConfigNode> elements(std::string_view key) const;  ///< required array member

  /// Keys present in this object that are not in `known` are an error (typos must not pass).
  void reject_unknown_keys(std::initializer_list<std::string_view> known) const;
  void reject_unknown_keys(const std::vector<std::string_view>& known) const;

  /// Throws InputError about `key` of this node.
  [[noreturn]] void fail(std::string_view key, std::string_view problem) const;

  const nlohmann::json& json() const { return *node_; }
  const std::string& source() const;
  /// JSON path of this node ("" for the root, "sets[2].pso").
  const std::string& path() const { return path_; }

 private:
  struct Document;  // the parsed document and its name (config.cpp)
  ConfigNode(std::shared_ptr<const Document> doc, const nlohmann::json* node, std::string path);
  std::string path_of(std::string_view key) const;
  const nlohmann::json* find(std::string_view key) const;

  std::shared_ptr<const Document> doc_;
  const nlohmann::json* node_;
  std::string path_;
};

}  // namespace swarm

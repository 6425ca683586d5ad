#include "swarm/core/config.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "swarm/core/error.hpp"

namespace swarm {
namespace {

std::string shown(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

template <typename T>
std::string range_text(T lo, T hi) {
  std::ostringstream out;
  out << "must be in [" << lo << ", " << hi << "]";
  return out.str();
}

}  // namespace

struct ConfigNode::Document {
  nlohmann::json root;
  std::string source;
};

const std::string& ConfigNode::source() const { return doc_->source; }

ConfigNode::ConfigNode(std::shared_ptr<const Document> doc, const nlohmann::json* node,
                       std::string path)
    : doc_(std::move(doc)), node_(node), path_(std::move(path)) {}

ConfigNode ConfigNode::load_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw_input_error(file.string(), "", "configuration file does not exist");
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw_input_error(file.string(), "", "is a directory, expected a JSON file");
  }
  std::ifstream in(file);
  if (!in) throw_input_error(file.string(), "", "cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

ConfigNode ConfigNode::parse(std::string_view text, std::string source) {
  nlohmann::json root;
  try {
    // Comments are allowed so that example configurations can explain themselves.
    root = nlohmann::json::parse(text.begin(), text.end(), nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    std::string what = e.what();
    // nlohmann's message starts with "[json.exception.parse_error.101] "; keep the useful part.
    if (auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
    throw_input_error(source, "", "invalid JSON: " + what);
  }
  return from_json(std::move(root), std::move(source));
}

ConfigNode ConfigNode::from_json(nlohmann::json doc, std::string source) {
  auto owned = std::make_shared<Document>(Document{std::move(doc), std::move(source)});
  const nlohmann::json* root = &owned->root;
  return ConfigNode(std::move(owned), root, "");
}

std::string ConfigNode::path_of(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (!key.empty() && key.front() == '[') return path_ + std::string(key);
  return path_ + "." + std::string(key);
}

void ConfigNode::fail(std::string_view key, std::string_view problem) const {
  const nlohmann::json* value = find(key);
  throw_input_error(doc_->source, path_of(key), problem, value ? shown(*value) : "");
}

const nlohmann::json* ConfigNode::find(std::string_view key) const {
  if (!node_->is_object()) return nullptr;
  auto it = node_->find(std::string(key));
  return it == node_->end() ? nullptr : &*it;
}

bool ConfigNode::has(std::string_view key) const { return find(key) != nullptr; }
bool ConfigNode::is_object() const { return node_->is_object(); }
bool ConfigNode::is_array() const { return node_->is_array(); }
std::size_t ConfigNode::size() const { return node_->size(); }

double ConfigNode::number(std::string_view key, std::optional<double> fallback, double lo,
                          double hi) const {
  const nlohmann::json* v = find(key);
  if (!v) {
    if (!fallback) throw_input_error(doc_->source, path_of(key), "is required");
    return *fallback;
  }
  if (!v->is_number()) fail(key, "must be a number");
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) fail(key, range_text(lo, hi));
  return x;
}

std::int64_t ConfigNode::integer(std::string_view key, std::optional<std::int64_t> fallback,
                                 std::int64_t lo, std::int64_t hi) const {
  const nlohmann::json* v = find(key);
  if (!v) {
    if (!fallback) throw_input_error(doc_->source, path_of(key), "is required");
    return *fallback;
  }
  if (!v->is_number_integer()) fail(key, "must be a whole number");
  const std::int64_t x = v->is_number_unsigned()
                             ? static_cast<std::int64_t>(v->get<std::uint64_t>())
                             : v->get<std::int64_t>();
  if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
    fail(key, range_text(lo, hi));
  }
  if (x < lo || x > hi) fail(key, range_text(lo, hi));
  return x;
}

bool ConfigNode::boolean(std::string_view key, std::optional<bool> fallback) const {
  const nlohmann::json* v = find(key);
  if (!v) {
    if (!fallback) throw_input_error(doc_->source, path_of(key), "is required");
    return *fallback;
  }
  if (!v->is_boolean()) fail(key, "must be true or false");
  return v->get<bool>();
}

std::string ConfigNode::string(std::string_view key, std::optional<std::string> fallback,
                               std::initializer_list<std::string_view> allowed) const {
  return string(key, std::move(fallback), std::vector<std::string_view>(allowed));
}

std::string ConfigNode::string(std::string_view key, std::optional<std::string> fallback,
                               const std::vector<std::string_view>& allowed) const {
  const nlohmann::json* v = find(key);
  std::string s;
  if (!v) {
    if (!fallback) throw_input_error(doc_->source, path_of(key), "is required");
    s = *fallback;
  } else {
    if (!v->is_string()) fail(key, "must be a string");
    s = v->get<std::string>();
  }
  if (!allowed.empty()) {
    for (auto a : allowed) {
      if (s == a) return s;
    }
    std::string choices;
    for (auto a : allowed) {
      if (!choices.empty()) choices += ", ";
      choices += a;
    }
    throw_input_error(doc_->source, path_of(key), "must be one of: " + choices, "\"" + s + "\"");
  }
  return s;
}

std::vector<double> ConfigNode::numbers(std::string_view key, double lo, double hi) const {
  const nlohmann::json* v = find(key);
  if (!v) throw_input_error(doc_->source, path_of(key), "is required");
  if (!v->is_array()) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < v->size(); ++i) {
    const auto& e = (*v)[i];
    const std::string item = path_of(key) + "[" + std::to_string(i) + "]";
    if (!e.is_number()) throw_input_error(doc_->source, item, "must be a number", shown(e));
    const double x = e.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      throw_input_error(doc_->source, item, range_text(lo, hi), shown(e));
    }
    out.push_back(x);
  }
  return out;
}

ConfigNode ConfigNode::child(std::string_view key) const {
  const nlohmann::json* v = find(key);
  if (!v) throw_input_error(doc_->source, path_of(key), "is required");
  if (!v->is_object() && !v->is_array()) fail(key, "must be an object or an array");
  return ConfigNode(doc_, v, path_of(key));
}

ConfigNode ConfigNode::at(std::size_t index) const {
  if (!node_->is_array() || index >= node_->size()) {
    throw_input_error(doc_->source, path_, "has no element " + std::to_string(index));
  }
  return ConfigNode(doc_, &(*node_)[index], path_ + "[" + std::to_string(index) + "]");
}

std::vector<ConfigNode> ConfigNode::elements(std::string_view key) const {
  const nlohmann::json* v = find(key);
  if (!v) throw_input_error(doc_->source, path_of(key), "is required");
  if (!v->is_array()) fail(key, "must be an array");
  std::vector<ConfigNode> out;
  const std::string base = path_of(key);
  for (std::size_t i = 0; i < v->size(); ++i) {
    out.push_back(ConfigNode(doc_, &(*v)[i], base + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void ConfigNode::reject_unknown_keys(std::initializer_list<std::string_view> known) const {
  reject_unknown_keys(std::vector<std::string_view>(known));
}

void ConfigNode::reject_unknown_keys(const std::vector<std::string_view>& known) const {
  if (!node_->is_object()) {
    throw_input_error(doc_->source, path_.empty() ? "(top level)" : path_, "must be an object",
                      shown(*node_));
  }
  for (const auto& item : node_->items()) {
    bool ok = false;
    for (auto k : known) ok = ok || item.key() == k;
    if (!ok) {
      std::string choices;
      for (auto k : known) {
        if (!choices.empty()) choices += ", ";
        choices += k;
      }
      throw_input_error(doc_->source, path_of(item.key()),
                        "unknown field (known: " + choices + ")");
    }
  }
}

}  // namespace swarm

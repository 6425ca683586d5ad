#include "swarm/pso/params_config.hpp"

#include <limits>
#include <optional>

#include "swarm/core/error.hpp"
#include "swarm/pso/param_table.hpp"

namespace swarm::pso {
namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

/// The configuration's layers: each key from the first layer that has it.
class Layers {
 public:
  explicit Layers(const std::vector<ConfigNode>& layers) : layers_(layers) {}

  const ConfigNode* with(std::string_view key) const {
    for (const auto& layer : layers_) {
      if (layer.has(key)) return &layer;
    }
    return nullptr;
  }
  const ConfigNode& first() const { return layers_.front(); }
  /// The layer that has `key`, else the first (where an error about a default is reported).
  const ConfigNode& holder(std::string_view key) const {
    const ConfigNode* node = with(key);
    return node ? *node : first();
  }
  /// A key that must not be there.
  void forbid(std::string_view key, const std::string& why) const {
    if (const ConfigNode* node = with(key)) node->fail(key, why);
  }

 private:
  const std::vector<ConfigNode>& layers_;
};

/// One of the key's names; the surrogate shares every sample, so its topology is "full".
void read_choice(const Layers& cfg, const ParamKey& key, Params& p, bool required = false) {
  const ConfigNode* node = cfg.with(key.key);
  if (!node) {
    if (required) cfg.first().string(key.key, std::nullopt);  // "is required"
    return;
  }
  const bool surrogate_topology = key.key == "topology" && p.variant == Variant::kSurrogate;
  key.set_choice(
      p, node->string(key.key, std::nullopt,
                      surrogate_topology ? std::vector<std::string_view>{"full"} : key.choices));
}

/// phi (constriction): c1 = c2 = phi / 2, instead of c1 and c2.
void read_phi(const Layers& cfg, const ParamKey& key, Params& p) {
  const ConfigNode* node = cfg.with(key.key);
  if (!node) return;
  if (cfg.with("c1") || cfg.with("c2")) node->fail(key.key, "give either phi or c1 and c2");
  const double phi = node->number(key.key, std::nullopt, key.lo, key.hi);
  if (!(phi > 4.0)) node->fail(key.key, "must be > 4 for the constriction factor");
  p.c1 = p.c2 = phi / 2.0;
}

/// A number, whole number or flag the variant takes; not given: the variant's default.
void read_value(const Layers& cfg, const ParamKey& key, Params& p) {
  const ConfigNode* node = cfg.with(key.key);
  if (!node) return;
  switch (key.type) {
    case ParamType::kFlag:
      p.*key.flag = node->boolean(key.key, std::nullopt);
      return;
    case ParamType::kInteger: {
      const auto value = node->integer(key.key, std::nullopt, std::numeric_limits<int>::min(),
                                       std::numeric_limits<int>::max());
      if (!in_range(key, p, static_cast<double>(value))) node->fail(key.key, range_text(key, p));
      p.*key.integer = static_cast<int>(value);
      return;
    }
    case ParamType::kNumber: {
      const double value = node->number(key.key, std::nullopt, -kHuge, kHuge);
      if (!in_range(key, p, value)) node->fail(key.key, range_text(key, p));
      p.*key.number = value;
      return;
    }
    case ParamType::kChoice:
      break;
  }
}

}  // namespace

const std::vector<std::string_view>& param_keys() {
  static const std::vector<std::string_view> keys = [] {
    std::vector<std::string_view> names;
    for (const ParamKey& key : param_table()) names.push_back(key.key);
    return names;
  }();
  return keys;
}

Params params_from_config(const std::vector<ConfigNode>& layers, const Box& box) {
  if (layers.empty()) throw_input_error("pso parameters", "", "no configuration given");
  const Layers cfg(layers);
  const ParamKey& variant_key = param_key("variant");
  Params p;
  read_choice(cfg, variant_key, p, /*required=*/true);
  p = Params::defaults(p.variant);

  for (const ParamKey& key : param_table()) {
    if (key.key == variant_key.key) continue;
    if (!takes(key, p)) {
      cfg.forbid(key.key, refusal(key, p));
    } else if (key.type == ParamType::kChoice) {
      read_choice(cfg, key, p);
    } else if (key.key == "phi") {
      read_phi(cfg, key, p);
    } else {
      read_value(cfg, key, p);
    }
  }

  if (p.variant == Variant::kConstriction && !(p.c1 + p.c2 > 4.0)) {
    const char* key = cfg.with("c1") ? "c1" : "c2";
    cfg.holder(key).fail(key, "c1 + c2 (phi) must be > 4 for the constriction factor");
  }
  if (p.confinement == Confinement::kSpso && p.variant != Variant::kSpso2006 &&
      p.variant != Variant::kSpso2011) {
    cfg.holder("confinement")
        .fail("confinement",
              "\"spso\" does not apply to variant \"" + std::string(to_string(p.variant)) + "\"");
  }

  if (auto problem = find_problem(p, box)) {
    const ConfigNode* node = cfg.with(problem->field);
    throw_input_error(
        cfg.first().source(),
        node ? (node->path().empty() ? problem->field : node->path() + "." + problem->field)
             : problem->field,
        problem->problem, problem->value);
  }
  return p;
}

}  // namespace swarm::pso

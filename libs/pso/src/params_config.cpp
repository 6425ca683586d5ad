#include "swarm/pso/params_config.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "swarm/core/error.hpp"

namespace swarm::pso {
namespace {

constexpr double kHuge = std::numeric_limits<double>::max();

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

  double number(std::string_view key, std::optional<double> fallback, double lo, double hi) const {
    const ConfigNode* node = with(key);
    return node ? node->number(key, std::nullopt, lo, hi) : first().number(key, fallback, lo, hi);
  }
  bool boolean(std::string_view key, bool fallback) const {
    const ConfigNode* node = with(key);
    return node ? node->boolean(key, std::nullopt) : fallback;
  }
  int integer(std::string_view key, std::optional<int> fallback, int lo, int hi) const {
    const ConfigNode* node = with(key);
    const ConfigNode& n = node ? *node : first();
    return static_cast<int>(n.integer(key, fallback, lo, hi));
  }
  std::string string(std::string_view key, std::optional<std::string> fallback,
                     std::initializer_list<std::string_view> allowed) const {
    const ConfigNode* node = with(key);
    const ConfigNode& n = node ? *node : first();
    return n.string(key, fallback, allowed);
  }
  /// A key that must not be there for this variant/topology.
  void forbid(std::string_view key, std::string_view why) const {
    if (const ConfigNode* node = with(key)) node->fail(key, why);
  }

 private:
  const std::vector<ConfigNode>& layers_;
};

bool is_spso(Variant v) { return v == Variant::kSpso2006 || v == Variant::kSpso2011; }

constexpr std::string_view kSurrogateKeys[] = {
    "acquisition",    "kappa",        "distance_cost",    "spread",
    "explore_within", "cover_radius", "length_scale_min", "length_scale_max",
    "noise_min",      "grid_step"};

// The surrogate's own keys, with their ranges (the same as find_problem()'s).
void read_surrogate(const Layers& cfg, const std::string& why, Params& p) {
  for (auto key : {"c1", "c2", "phi", "w", "w_damping", "c", "informants", "confinement"}) {
    cfg.forbid(key, why);
  }
  p.acquisition = *parse_acquisition(cfg.string("acquisition", "ucb", {"ucb", "ei"}));
  if (p.acquisition == Acquisition::kUcb) {
    p.kappa = cfg.number("kappa", p.kappa, 0.0, 20.0);
    p.distance_cost = cfg.number("distance_cost", p.distance_cost, 0.0, 100.0);
  } else {
    for (auto key : {"kappa", "distance_cost"})
      cfg.forbid(key, "only applies to acquisition \"ucb\"");
  }
  p.spread = cfg.number("spread", p.spread, 0.0, 10.0);
  p.explore_within = cfg.number("explore_within", p.explore_within, 0.0, 1000.0);
  p.cover_radius = cfg.number("cover_radius", p.cover_radius, 10.0, 1000000.0);
  p.length_scale_min = cfg.number("length_scale_min", p.length_scale_min, 10.0, 100000.0);
  p.length_scale_max =
      cfg.number("length_scale_max", p.length_scale_max, p.length_scale_min, 100000.0);
  p.noise_min = cfg.number("noise_min", p.noise_min, 0.001, 20.0);
  p.grid_step = cfg.number("grid_step", p.grid_step, 10.0, 100000.0);
}

}  // namespace

const std::vector<std::string_view>& param_keys() {
  static const std::vector<std::string_view> keys = {"variant",
                                                     "swarm_size",
                                                     "c1",
                                                     "c2",
                                                     "phi",
                                                     "w",
                                                     "w_damping",
                                                     "c",
                                                     "topology",
                                                     "informants",
                                                     "v_max",
                                                     "confinement",
                                                     "remeasure",
                                                     "stall_iterations",
                                                     "max_iterations",
                                                     "acquisition",
                                                     "kappa",
                                                     "distance_cost",
                                                     "spread",
                                                     "explore_within",
                                                     "cover_radius",
                                                     "length_scale_min",
                                                     "length_scale_max",
                                                     "noise_min",
                                                     "grid_step"};
  return keys;
}

Params params_from_config(const std::vector<ConfigNode>& layers, const Box& box) {
  if (layers.empty()) throw_input_error("pso parameters", "", "no configuration given");
  const Layers cfg(layers);
  Params p;
  const std::string variant_name =
      cfg.string("variant", std::nullopt,
                 {"original", "inertia", "constriction", "spso2006", "spso2011", "surrogate"});
  p.variant = *parse_variant(variant_name);
  const std::string why = "does not apply to variant \"" + variant_name + "\"";

  p.swarm_size = cfg.integer("swarm_size", is_spso(p.variant) ? 12 : 5, 1, kMaxSwarmSize);

  if (p.variant != Variant::kSurrogate) {
    for (auto key : kSurrogateKeys) cfg.forbid(key, why);
  }
  if (p.variant == Variant::kSurrogate) {
    read_surrogate(cfg, why, p);
  } else if (is_spso(p.variant)) {
    for (auto key : {"c1", "c2", "phi", "w_damping"}) cfg.forbid(key, why);
    p.w = cfg.number("w", kSpsoInertia, 0.0, 10.0);
    p.c = cfg.number("c", kSpsoAcceleration, 0.0, 10.0);
  } else {
    cfg.forbid("c", why + " (use c1 and c2)");
    if (p.variant == Variant::kConstriction) {
      for (auto key : {"w", "w_damping"}) cfg.forbid(key, why);
      if (const ConfigNode* node = cfg.with("phi")) {
        if (cfg.with("c1") || cfg.with("c2")) node->fail("phi", "give either phi or c1 and c2");
        const double phi = node->number("phi", std::nullopt, 0.0, 20.0);
        if (!(phi > 4.0)) node->fail("phi", "must be > 4 for the constriction factor");
        p.c1 = p.c2 = phi / 2.0;
      } else {
        p.c1 = cfg.number("c1", 2.05, 0.0, 10.0);
        p.c2 = cfg.number("c2", 2.05, 0.0, 10.0);
        if (!(p.c1 + p.c2 > 4.0)) {
          const char* key = cfg.with("c1") ? "c1" : "c2";
          const ConfigNode* holder = cfg.with(key);
          (holder ? *holder : cfg.first())
              .fail(key, "c1 + c2 (phi) must be > 4 for the constriction factor");
        }
      }
    } else {
      cfg.forbid("phi", why);
      p.c1 = cfg.number("c1", 2.0, 0.0, 10.0);
      p.c2 = cfg.number("c2", 2.0, 0.0, 10.0);
      if (p.variant == Variant::kInertia) {
        p.w = cfg.number("w", 2.0, 0.0, 10.0);
        p.w_damping = cfg.number("w_damping", 0.95, 0.0, 1.0);
        if (!(p.w_damping > 0.0)) cfg.with("w_damping")->fail("w_damping", "must be in (0, 1]");
      } else {
        for (auto key : {"w", "w_damping"}) cfg.forbid(key, why + " (its weight is 1)");
        p.w = 1.0;
      }
    }
  }

  p.topology = *parse_topology(
      cfg.string("topology", "full",
                 p.variant == Variant::kSurrogate
                     ? std::initializer_list<std::string_view>{"full"}
                     : std::initializer_list<std::string_view>{"full", "ring", "adaptive_random"}));
  if (p.topology == Topology::kAdaptiveRandom) {
    p.informants = cfg.integer("informants", 3, 1, kMaxSwarmSize);
  } else {
    cfg.forbid("informants", "only applies to topology \"adaptive_random\"");
  }

  p.v_max_mm = cfg.number("v_max", 500.0, -kHuge, kHuge);
  if (!(p.v_max_mm > 0.0)) {
    (cfg.with("v_max") ? *cfg.with("v_max") : cfg.first())
        .fail("v_max", "must be > 0 (mm per iteration)");
  }
  if (p.variant != Variant::kSurrogate) {
    p.confinement = *parse_confinement(cfg.string("confinement", "paper", {"paper", "spso"}));
  }
  if (p.confinement == Confinement::kSpso && !is_spso(p.variant)) {
    cfg.with("confinement")->fail("confinement", "\"spso\" " + why);
  }
  if (p.variant == Variant::kSurrogate) {
    cfg.forbid("remeasure", why + " (its model averages noisy readings itself)");
  } else {
    p.remeasure = cfg.boolean("remeasure", false);
  }
  p.stall_iterations = cfg.integer(
      "stall_iterations",
      p.variant == Variant::kSurrogate ? Params::surrogate_search().stall_iterations : 20, 1,
      1000000);
  p.max_iterations = cfg.integer("max_iterations", 1000, 1, 10000000);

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

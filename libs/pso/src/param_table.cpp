#include "swarm/pso/param_table.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace swarm::pso {
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::max();
const VariantSet kSurrogateOnly{Variant::kSurrogate};
const VariantSet kSpsoVariants{Variant::kSpso2006, Variant::kSpso2011};
const VariantSet kAccelerationPair{Variant::kOriginal, Variant::kInertia, Variant::kConstriction};

ParamKey row_of(std::string_view key, ParamType type, VariantSet variants) {
  ParamKey row;
  row.key = key;
  row.type = type;
  row.variants = variants;
  return row;
}

/// A number (double member) or a whole number (int member) in [lo, hi].
template <typename T>
ParamKey ranged(std::string_view key, T Params::*member, VariantSet variants, double lo,
                double hi) {
  constexpr bool kWhole = std::is_same_v<T, int>;
  ParamKey row = row_of(key, kWhole ? ParamType::kInteger : ParamType::kNumber, variants);
  if constexpr (kWhole) {
    row.integer = member;
  } else {
    row.number = member;
  }
  row.lo = lo;
  row.hi = hi;
  return row;
}

/// One of the surrogate's own numbers (kept in its snapshots only).
ParamKey surrogate_number(std::string_view key, double Params::*member, double lo, double hi) {
  ParamKey row = ranged(key, member, kSurrogateOnly, lo, hi);
  row.snapshot = InSnapshot::kIfVariantTakesIt;
  return row;
}

template <typename Enum, Enum Params::*member>
std::string_view name_of(const Params& p) {
  return to_string(p.*member);
}

template <typename Enum, Enum Params::*member, std::optional<Enum> (*parse)(std::string_view)>
bool set_from_name(Params& p, std::string_view name) {
  const std::optional<Enum> value = parse(name);
  if (value) p.*member = *value;
  return value.has_value();
}

/// An enum member, named as to_string() names its values.
template <typename Enum, Enum Params::*member, std::optional<Enum> (*parse)(std::string_view)>
ParamKey choice(std::string_view key, std::initializer_list<Enum> values, VariantSet variants) {
  ParamKey row = row_of(key, ParamType::kChoice, variants);
  for (Enum v : values) row.choices.push_back(to_string(v));
  row.choice_of = &name_of<Enum, member>;
  row.set_choice = &set_from_name<Enum, member, parse>;
  return row;
}

std::vector<ParamKey> make_table() {
  std::vector<ParamKey> rows;

  rows.push_back(choice<Variant, &Params::variant, parse_variant>(
      "variant",
      {Variant::kOriginal, Variant::kInertia, Variant::kConstriction, Variant::kSpso2006,
       Variant::kSpso2011, Variant::kSurrogate},
      VariantSet::all()));

  rows.push_back(ranged("swarm_size", &Params::swarm_size, VariantSet::all(), 1.0, kMaxSwarmSize));

  rows.push_back(choice<Topology, &Params::topology, parse_topology>(
      "topology", {Topology::kFull, Topology::kRing, Topology::kAdaptiveRandom},
      VariantSet::all()));

  ParamKey informants =
      ranged("informants", &Params::informants, VariantSet::pso(), 1.0, kMaxSwarmSize);
  informants.condition = ParamCondition::kAdaptiveRandom;
  rows.push_back(informants);

  ParamKey acquisition = choice<Acquisition, &Params::acquisition, parse_acquisition>(
      "acquisition", {Acquisition::kUcb, Acquisition::kEi}, kSurrogateOnly);
  acquisition.snapshot = InSnapshot::kIfVariantTakesIt;
  rows.push_back(acquisition);

  for (ParamKey ucb : {surrogate_number("kappa", &Params::kappa, 0.0, 20.0),
                       surrogate_number("distance_cost", &Params::distance_cost, 0.0, 100.0)}) {
    ucb.condition = ParamCondition::kUcb;
    rows.push_back(ucb);
  }
  rows.push_back(surrogate_number("spread", &Params::spread, 0.0, 10.0));
  ParamKey explore_within =
      surrogate_number("explore_within", &Params::explore_within, 0.0, 1000.0);
  explore_within.before_key = 1000.0;  // no candidate was held back
  rows.push_back(explore_within);
  ParamKey cover_radius = surrogate_number("cover_radius", &Params::cover_radius, 10.0, 1000000.0);
  cover_radius.before_key = 10.0;  // no unmeasured corner was kept open
  rows.push_back(cover_radius);
  rows.push_back(surrogate_number("length_scale_min", &Params::length_scale_min, 10.0, 100000.0));
  ParamKey length_scale_max =
      surrogate_number("length_scale_max", &Params::length_scale_max, 10.0, 100000.0);
  length_scale_max.lo_from = &Params::length_scale_min;
  rows.push_back(length_scale_max);
  rows.push_back(surrogate_number("noise_min", &Params::noise_min, 0.001, 20.0));
  rows.push_back(surrogate_number("grid_step", &Params::grid_step, 10.0, 100000.0));

  // Before c1 and c2, which default to phi / 2 when it is given.
  ParamKey phi = ranged<double>("phi", nullptr, {Variant::kConstriction}, 0.0, 20.0);
  phi.snapshot = InSnapshot::kNever;
  rows.push_back(phi);
  rows.push_back(ranged("c1", &Params::c1, kAccelerationPair, 0.0, 10.0));
  rows.push_back(ranged("c2", &Params::c2, kAccelerationPair, 0.0, 10.0));

  ParamKey w = ranged("w", &Params::w, {Variant::kInertia, Variant::kSpso2006, Variant::kSpso2011},
                      0.0, 10.0);
  w.hint = " (its weight is 1)";
  w.hint_for = {Variant::kOriginal};
  rows.push_back(w);
  ParamKey w_damping = ranged("w_damping", &Params::w_damping, {Variant::kInertia}, 0.0, 1.0);
  w_damping.lo_open = true;
  w_damping.hint = w.hint;
  w_damping.hint_for = w.hint_for;
  rows.push_back(w_damping);
  ParamKey c = ranged("c", &Params::c, kSpsoVariants, 0.0, 10.0);
  c.hint = " (use c1 and c2)";
  c.hint_for = kAccelerationPair;
  rows.push_back(c);

  ParamKey v_max = ranged("v_max", &Params::v_max_mm, VariantSet::all(), 0.0, kUnbounded);
  v_max.lo_open = true;
  v_max.range_words = "must be > 0 (mm per iteration)";
  rows.push_back(v_max);

  rows.push_back(choice<Confinement, &Params::confinement, parse_confinement>(
      "confinement", {Confinement::kPaper, Confinement::kSpso}, VariantSet::pso()));

  ParamKey remeasure;
  remeasure.key = "remeasure";
  remeasure.type = ParamType::kFlag;
  remeasure.flag = &Params::remeasure;
  remeasure.variants = VariantSet::pso();
  remeasure.hint = " (its model averages noisy readings itself)";
  remeasure.hint_for = kSurrogateOnly;
  remeasure.snapshot = InSnapshot::kIfSet;
  rows.push_back(remeasure);

  rows.push_back(
      ranged("stall_iterations", &Params::stall_iterations, VariantSet::all(), 1.0, 1000000.0));
  rows.push_back(
      ranged("max_iterations", &Params::max_iterations, VariantSet::all(), 1.0, 10000000.0));
  return rows;
}

std::string bound_text(const ParamKey& key, double x) {
  if (key.type == ParamType::kInteger) return std::to_string(static_cast<long long>(x));
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

const std::vector<ParamKey>& param_table() {
  static const std::vector<ParamKey> table = make_table();
  return table;
}

const ParamKey& param_key(std::string_view key) {
  for (const ParamKey& row : param_table()) {
    if (row.key == key) return row;
  }
  throw std::logic_error("no PSO parameter \"" + std::string(key) + "\"");
}

bool takes(const ParamKey& key, const Params& p) {
  if (!key.variants.has(p.variant)) return false;
  switch (key.condition) {
    case ParamCondition::kAlways:
      return true;
    case ParamCondition::kAdaptiveRandom:
      return p.topology == Topology::kAdaptiveRandom;
    case ParamCondition::kUcb:
      return p.acquisition == Acquisition::kUcb;
  }
  return false;
}

std::string refusal(const ParamKey& key, const Params& p) {
  if (key.variants.has(p.variant)) {
    switch (key.condition) {
      case ParamCondition::kAlways:
        break;
      case ParamCondition::kAdaptiveRandom:
        return "only applies to topology \"adaptive_random\"";
      case ParamCondition::kUcb:
        return "only applies to acquisition \"ucb\"";
    }
  }
  std::string why = "does not apply to variant \"" + std::string(to_string(p.variant)) + "\"";
  if (key.hint_for.has(p.variant)) why += key.hint;
  return why;
}

double value_of(const ParamKey& key, const Params& p) {
  if (key.number) return p.*key.number;
  if (key.integer) return p.*key.integer;
  throw std::logic_error("PSO parameter \"" + std::string(key.key) + "\" holds no number");
}

std::string range_text(const ParamKey& key, const Params& p) {
  if (!key.range_words.empty()) return std::string(key.range_words);
  const double lo = key.lo_from ? p.*key.lo_from : key.lo;
  return std::string("must be in ") + (key.lo_open ? "(" : "[") + bound_text(key, lo) + ", " +
         bound_text(key, key.hi) + "]";
}

bool in_range(const ParamKey& key, const Params& p, double value) {
  const double lo = key.lo_from ? p.*key.lo_from : key.lo;
  return std::isfinite(value) && (key.lo_open ? value > lo : value >= lo) && value <= key.hi;
}

}  // namespace swarm::pso

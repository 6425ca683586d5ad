#pragma once
// The PSO parameters' keys, written once. Each row names a key as configuration files, engine
// snapshots and error messages spell it, the Params member it sets, its range, the variants that
// take it and what a snapshot keeps of it. Parsing (params_from_config), the problem checks
// (find_problem), the key list (param_keys) and the snapshots read this table, so a parameter
// is one row and its range cannot differ between them; the defaults are Params::defaults(variant).
//
// What a row cannot say stays code beside its readers: phi (constriction's c1 = c2 = phi / 2, an
// input only), c1 + c2 > 4 for constriction, "spso" confinement for the SPSO variants only and
// the surrogate's "full" topology.
#include <optional>
#include <string_view>
#include <vector>

#include "swarm/pso/params.hpp"

namespace swarm::pso {

/// A set of variants, a bit each.
class VariantSet {
 public:
  constexpr VariantSet() = default;
  constexpr VariantSet(std::initializer_list<Variant> variants) {
    for (Variant v : variants) bits_ |= bit(v);
  }
  constexpr bool has(Variant v) const { return (bits_ & bit(v)) != 0; }
  static constexpr VariantSet all() {
    return {Variant::kOriginal, Variant::kInertia,  Variant::kConstriction,
            Variant::kSpso2006, Variant::kSpso2011, Variant::kSurrogate};
  }
  /// Every variant but the surrogate (which is not PSO).
  static constexpr VariantSet pso() {
    return {Variant::kOriginal, Variant::kInertia, Variant::kConstriction, Variant::kSpso2006,
            Variant::kSpso2011};
  }

 private:
  static constexpr unsigned bit(Variant v) { return 1U << static_cast<unsigned>(v); }
  unsigned bits_ = 0;
};

enum class ParamType { kChoice, kNumber, kInteger, kFlag };

/// What a key needs, beside its variant, to apply.
enum class ParamCondition {
  kAlways,
  kAdaptiveRandom,  ///< topology "adaptive_random" (informants)
  kUcb,             ///< acquisition "ucb" (kappa, distance_cost)
};

/// When an engine snapshot holds the key.
enum class InSnapshot {
  kAlways,
  kIfVariantTakesIt,  ///< the surrogate's keys
  kIfSet,             ///< remeasure: written when true, absent = false
  kNever,             ///< phi: an input, kept as c1 and c2
};

struct ParamKey {
  std::string_view key;
  ParamType type = ParamType::kNumber;
  VariantSet variants = VariantSet::all();
  ParamCondition condition = ParamCondition::kAlways;

  double Params::*number = nullptr;  ///< kNumber (phi has none: it sets c1 and c2)
  int Params::*integer = nullptr;    ///< kInteger
  bool Params::*flag = nullptr;      ///< kFlag
  /// kChoice: the names, the member's name and setting the member from a name (false: unknown).
  std::vector<std::string_view> choices = {};
  std::string_view (*choice_of)(const Params&) = nullptr;
  bool (*set_choice)(Params&, std::string_view) = nullptr;

  /// kNumber / kInteger: the range, [lo, hi], or (lo, hi] when `lo_open`.
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  /// The lower bound is this member's value instead of `lo` (length_scale_max >= length_scale_min).
  double Params::*lo_from = nullptr;
  /// The range in words where "must be in [lo, hi]" does not say it best.
  std::string_view range_words = {};

  /// Appended to "does not apply to variant ..." for the variants in `hint_for`.
  std::string_view hint = {};
  VariantSet hint_for = {};

  InSnapshot snapshot = InSnapshot::kAlways;
  /// A snapshot written before the key existed: the value those versions behaved like.
  std::optional<double> before_key = std::nullopt;
};

/// Every key, in the order parsing reads them (a key after the keys it depends on).
const std::vector<ParamKey>& param_table();
/// The row of `key`; std::logic_error for a key that is not in the table (a programming error).
const ParamKey& param_key(std::string_view key);

/// Whether `p` (its variant, topology and acquisition) takes the key.
bool takes(const ParamKey& key, const Params& p);
/// Why `p` refuses the key, as the error says it ("does not apply to variant \"inertia\"").
std::string refusal(const ParamKey& key, const Params& p);

/// The number or whole number the key's member holds in `p`.
double value_of(const ParamKey& key, const Params& p);
/// The key's range for `p` in words ("must be in [1, 1024]", or the row's range_words).
std::string range_text(const ParamKey& key, const Params& p);
/// Whether `value` is in the key's range for `p`.
bool in_range(const ParamKey& key, const Params& p, double value);

}  // namespace swarm::pso

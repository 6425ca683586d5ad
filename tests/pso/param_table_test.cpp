// The PSO parameter table (swarm/pso/param_table.hpp) against its four readers: parsing, the
// problem checks, the key list and the snapshots. Each row is tried with every variant, so a
// range or an applicability that one reader gets wrong fails here.
#include "swarm/pso/param_table.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "swarm/core/error.hpp"
#include "swarm/pso/engine.hpp"
#include "swarm/pso/params_config.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};
constexpr Variant kVariants[] = {Variant::kOriginal, Variant::kInertia,  Variant::kConstriction,
                                 Variant::kSpso2006, Variant::kSpso2011, Variant::kSurrogate};

/// A configuration of `v` with the settings that make `key` apply when the variant takes it.
nlohmann::json config_for(Variant v, const ParamKey& key) {
  nlohmann::json j = {{"variant", to_string(v)}};
  if (key.condition == ParamCondition::kAdaptiveRandom && key.variants.has(v)) {
    j["topology"] = "adaptive_random";
  }
  return j;
}

std::string error_of(const nlohmann::json& j) {
  try {
    params_from_config({ConfigNode::from_json(j, "exp.json")}, kBox);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

/// `value` as the key's JSON: whole numbers as integers (a configuration's 5.0 is not one).
nlohmann::json as_json(const ParamKey& key, double value) {
  if (key.type == ParamType::kInteger) return static_cast<long long>(value);
  return value;
}

/// The parameters as a snapshot holds them: every member the table names, compared at once.
nlohmann::json kept(const Params& p) { return Engine(p, kBox, 1).snapshot()["params"]; }

/// A value of the key just outside its range for `p` (below, or above when below is open-ended).
std::optional<double> outside(const ParamKey& key, const Params& p) {
  const double lo = key.lo_from ? p.*key.lo_from : key.lo;
  const double step = key.type == ParamType::kInteger ? 1.0 : (lo == 0.0 ? 0.5 : lo * 0.5);
  if (key.lo_open) return lo;
  if (lo - step > -1e300) return lo - step;
  return std::nullopt;
}

TEST(ParamTable, KeysAreUniqueAndTheKeyListIsTheTable) {
  std::set<std::string_view> seen;
  for (const ParamKey& key : param_table()) EXPECT_TRUE(seen.insert(key.key).second) << key.key;
  EXPECT_EQ(param_keys().size(), param_table().size());
  for (auto name : param_keys()) EXPECT_EQ(param_key(name).key, name);
  EXPECT_THROW(param_key("inertia_weight"), std::logic_error);
}

TEST(ParamTable, NamingOnlyTheVariantGivesItsDefaults) {
  for (Variant v : kVariants) {
    SCOPED_TRACE(std::string(to_string(v)));
    const Params parsed =
        params_from_config({ConfigNode::from_json({{"variant", to_string(v)}}, "exp.json")}, kBox);
    EXPECT_EQ(kept(parsed), kept(Params::defaults(v)));
    EXPECT_FALSE(find_problem(Params::defaults(v), kBox).has_value());
  }
  // The paper's presets are the defaults of their variants.
  EXPECT_EQ(kept(Params::defaults(Variant::kInertia)), kept(Params::inertia_weight()));
  EXPECT_EQ(kept(Params::defaults(Variant::kConstriction)), kept(Params::constriction_factor()));
  EXPECT_EQ(kept(Params::defaults(Variant::kSpso2011)), kept(Params::spso()));
  EXPECT_EQ(kept(Params::defaults(Variant::kSurrogate)), kept(Params::surrogate_search()));
}

TEST(ParamTable, AKeyIsReadByTheVariantsThatTakeItAndRefusedByTheOthers) {
  for (const ParamKey& key : param_table()) {
    if (key.key == "variant" || key.type == ParamType::kChoice || key.key == "phi") continue;
    for (Variant v : kVariants) {
      SCOPED_TRACE(std::string(key.key) + " with " + std::string(to_string(v)));
      nlohmann::json j = config_for(v, key);
      Params defaults = Params::defaults(v);
      if (j.contains("topology")) defaults.topology = Topology::kAdaptiveRandom;
      if (key.type == ParamType::kFlag) {
        j[std::string(key.key)] = true;
      } else {
        j[std::string(key.key)] = as_json(key, value_of(key, defaults));
      }
      const std::string error = error_of(j);
      if (key.variants.has(v)) {
        EXPECT_EQ(error, "(accepted)");
      } else {
        EXPECT_NE(error.find(std::string(key.key) + ": does not apply to variant \"" +
                             std::string(to_string(v)) + "\""),
                  std::string::npos)
            << error;
      }
    }
  }
}

TEST(ParamTable, ParsingAndFindProblemRefuseTheSameOutOfRangeValues) {
  int tried = 0;
  for (const ParamKey& key : param_table()) {
    if ((!key.number && !key.integer)) continue;
    for (Variant v : kVariants) {
      if (!key.variants.has(v)) continue;
      Params p = Params::defaults(v);
      nlohmann::json j = config_for(v, key);
      if (j.contains("topology")) p.topology = Topology::kAdaptiveRandom;
      const auto bad = outside(key, p);
      if (!bad) continue;
      SCOPED_TRACE(std::string(key.key) + " = " + std::to_string(*bad) + " with " +
                   std::string(to_string(v)));
      j[std::string(key.key)] = as_json(key, *bad);
      const std::string error = error_of(j);
      EXPECT_NE(error.find("exp.json: " + std::string(key.key) + ": " + range_text(key, p)),
                std::string::npos)
          << error;
      if (key.number) p.*key.number = *bad;
      if (key.integer) p.*key.integer = static_cast<int>(*bad);
      const auto problem = find_problem(p, kBox);
      ASSERT_TRUE(problem.has_value());
      EXPECT_EQ(problem->field, key.key);
      EXPECT_EQ(problem->problem, range_text(key, p));
      ++tried;
    }
  }
  EXPECT_GT(tried, 30);  // every number of every variant that takes it
}

TEST(ParamTable, ASnapshotKeepsWhatTheTableSaysAndReadsItBack) {
  Params surrogate = Params::surrogate_search(Acquisition::kEi);
  surrogate.kappa = 3.0;
  Params inertia = Params::inertia_weight(1.5);
  inertia.remeasure = true;
  for (const Params& p :
       {surrogate, inertia, Params::spso(), Params::defaults(Variant::kOriginal)}) {
    SCOPED_TRACE(std::string(to_string(p.variant)));
    const nlohmann::json j = kept(p);
    for (const ParamKey& key : param_table()) {
      const bool expected =
          key.snapshot == InSnapshot::kAlways ||
          (key.snapshot == InSnapshot::kIfVariantTakesIt && key.variants.has(p.variant)) ||
          (key.snapshot == InSnapshot::kIfSet && p.*key.flag);
      EXPECT_EQ(j.contains(std::string(key.key)), expected) << key.key;
    }
    const Engine restored = Engine::restore(Engine(p, kBox, 7).snapshot());
    EXPECT_EQ(restored.snapshot()["params"], j);
  }
}

}  // namespace
}  // namespace swarm::pso

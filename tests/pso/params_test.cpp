// Parameter validation: every bad value is refused with a message naming it and its range.
#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "swarm/pso/params_config.hpp"

namespace swarm::pso {
namespace {

const Box kBox{{0.0, 0.0}, {5000.0, 5000.0}};

Params from(const std::string& text) {
  return params_from_config({ConfigNode::parse(text, "exp.json")}, kBox);
}

std::string error_of(const std::string& text) {
  try {
    from(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ParamsConfig, ReadsEachVariantWithPaperDefaults) {
  const Params inertia = from(R"({"variant": "inertia", "w": 3})");
  EXPECT_EQ(inertia.variant, Variant::kInertia);
  EXPECT_EQ(inertia.swarm_size, 5);
  EXPECT_EQ(inertia.w, 3.0);
  EXPECT_EQ(inertia.w_damping, 0.95);
  EXPECT_EQ(inertia.v_max_mm, 500.0);
  EXPECT_EQ(inertia.stall_iterations, 20);
  const Params con = from(R"({"variant": "constriction", "phi": 4.5, "v_max": 1000})");
  EXPECT_EQ(con.c1, 2.25);
  EXPECT_EQ(con.c2, 2.25);
  EXPECT_EQ(con.v_max_mm, 1000.0);
  const Params spso =
      from(R"({"variant": "spso2011", "topology": "adaptive_random", "informants": 6})");
  EXPECT_EQ(spso.swarm_size, 12);
  EXPECT_NEAR(spso.w, 0.7213, 1e-4);
  EXPECT_NEAR(spso.c, 1.1931, 1e-4);
  EXPECT_EQ(spso.informants, 6);
}

TEST(ParamsConfig, LaterLayersFillMissingKeys) {
  const auto set = ConfigNode::parse(R"({"w": 4})", "exp.json");
  const auto defaults =
      ConfigNode::parse(R"({"variant": "inertia", "w": 2, "v_max": 1000})", "exp.json");
  const Params p = params_from_config({set, defaults}, kBox);
  EXPECT_EQ(p.w, 4.0);
  EXPECT_EQ(p.v_max_mm, 1000.0);
}

TEST(ParamsConfig, SurrogateKeysAndRanges) {
  const auto ok = ConfigNode::parse(
      R"({"variant": "surrogate", "kappa": 1.5, "distance_cost": 2, "noise_min": 0.2,
          "explore_within": 6, "cover_radius": 2000})",
      "exp.json");
  const Params p = params_from_config({ok}, kBox);
  EXPECT_EQ(p.variant, Variant::kSurrogate);
  EXPECT_EQ(p.kappa, 1.5);
  EXPECT_EQ(p.distance_cost, 2.0);
  EXPECT_EQ(p.noise_min, 0.2);
  EXPECT_EQ(p.explore_within, 6.0);
  EXPECT_EQ(p.cover_radius, 2000.0);
  // Not given: the variant's own stall count (the PSO variants' is 20).
  EXPECT_EQ(p.stall_iterations, Params::surrogate_search().stall_iterations);
  EXPECT_EQ(error_of(R"({"variant": "surrogate", "explore_within": -1})"),
            "exp.json: explore_within: must be in [0, 1000] (got -1)");
  EXPECT_EQ(error_of(R"({"variant": "surrogate", "cover_radius": 5})"),
            "exp.json: cover_radius: must be in [10, 1e+06] (got 5)");
  EXPECT_NE(error_of(R"({"variant": "inertia", "cover_radius": 2000})")
                .find("cover_radius: does not apply to variant \"inertia\""),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"variant": "surrogate", "acquisition": "pi"})"),
            "exp.json: acquisition: must be one of: ucb, ei (got \"pi\")");
  EXPECT_EQ(error_of(R"({"variant": "surrogate", "noise_min": 0})"),
            "exp.json: noise_min: must be in [0.001, 20] (got 0)");
  EXPECT_EQ(error_of(R"({"variant": "surrogate", "length_scale_min": 5})"),
            "exp.json: length_scale_min: must be in [10, 100000] (got 5)");
  EXPECT_NE(
      error_of(R"({"variant": "surrogate", "length_scale_min": 900, "length_scale_max": 800})")
          .find("length_scale_max"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "surrogate", "w": 2})").find("w: does not apply"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "inertia", "kappa": 2})").find("kappa: does not apply"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "surrogate", "acquisition": "ei", "kappa": 2})").find("kappa"),
            std::string::npos);
}

TEST(ParamsConfig, ErrorsNameFileFieldAndValue) {
  EXPECT_EQ(error_of(R"({"variant": "turbo"})"),
            "exp.json: variant: must be one of: original, inertia, constriction, spso2006, "
            "spso2011, surrogate (got \"turbo\")");
  EXPECT_EQ(error_of(R"({"variant": "inertia", "topology": "star"})"),
            "exp.json: topology: must be one of: full, ring, adaptive_random (got \"star\")");
  EXPECT_EQ(error_of(R"({"variant": "constriction", "phi": 4})"),
            "exp.json: phi: must be > 4 for the constriction factor (got 4)");
  EXPECT_EQ(error_of(R"({"variant": "inertia", "v_max": -5})"),
            "exp.json: v_max: must be > 0 (mm per iteration) (got -5)");
  EXPECT_EQ(error_of(R"({"variant": "inertia", "swarm_size": 0})"),
            "exp.json: swarm_size: must be in [1, 1024] (got 0)");
  EXPECT_NE(error_of(R"({"variant": "inertia", "phi": 4.1})").find("phi: does not apply"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "spso2011", "informants": 3})").find("informants"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "constriction", "c1": 2, "c2": 2})").find("c1"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "inertia", "w_damping": 0})").find("w_damping"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"variant": "inertia", "confinement": "spso"})").find("confinement"),
            std::string::npos);
}

TEST(ParamsValidate, EachProblemNamesTheParameter) {
  struct Case {
    const char* field;
    Params p;
  };
  std::vector<Case> cases;
  Params p = Params::inertia_weight();
  p.v_max_mm = -1;
  cases.push_back({"v_max", p});
  p = Params::inertia_weight();
  p.swarm_size = kMaxSwarmSize + 1;
  cases.push_back({"swarm_size", p});
  p = Params::constriction_factor(4.1);
  p.c1 = 1.0;
  cases.push_back({"phi", p});
  p = Params::inertia_weight();
  p.w_damping = 1.5;
  cases.push_back({"w_damping", p});
  p = Params::spso();
  p.topology = Topology::kAdaptiveRandom;
  p.informants = 0;
  cases.push_back({"informants", p});
  p = Params::inertia_weight();
  p.stall_iterations = 0;
  cases.push_back({"stall_iterations", p});
  for (const auto& c : cases) {
    const auto problem = find_problem(c.p, kBox);
    ASSERT_TRUE(problem.has_value()) << c.field;
    EXPECT_EQ(problem->field, c.field);
    EXPECT_FALSE(problem->value.empty());
  }
  EXPECT_FALSE(find_problem(Params::inertia_weight(), kBox).has_value());
  EXPECT_EQ(find_problem(Params::inertia_weight(), Box{{0, 0}, {0, 10}})->field, "box.x");
}

}  // namespace
}  // namespace swarm::pso

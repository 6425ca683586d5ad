// Experiment files: the shipped paper tables, layering of defaults, and bad input named by file
// and field.
#include "swarm/experiment/experiment_file.hpp"

#include <gtest/gtest.h>

#include "swarm/core/error.hpp"

namespace swarm::experiment {
namespace {

const std::filesystem::path kPaperDir =
    std::filesystem::path(SWARM_SOURCE_DIR) / "deploy/experiments";

ExperimentFile parse(const std::string& text) {
  return parse_experiment(ConfigNode::parse(text, "bad.json"), "bad.json");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ExperimentFile, PaperTablesHoldSets1To17) {
  std::vector<int> ids;
  for (const char* name : {"paper-table1.json", "paper-table2.json", "paper-table3.json"}) {
    const ExperimentFile f = load_experiment(kPaperDir / name);
    for (const auto& s : f.sets) {
      ids.push_back(s.id);
      EXPECT_EQ(s.runs, 1000);
      EXPECT_TRUE(s.paper.has_value()) << s.id;
      EXPECT_EQ(s.params.stall_iterations, 20);
    }
  }
  ASSERT_EQ(ids.size(), 17u);
  for (int i = 0; i < 17; ++i) EXPECT_EQ(ids[i], i + 1);
  const ExperimentFile t1 = load_experiment(kPaperDir / "paper-table1.json");
  EXPECT_EQ(t1.sets[3].params.w, 5.0);
  EXPECT_EQ(t1.sets[4].params.v_max_mm, 1000.0);
  EXPECT_EQ(t1.sets[0].params.swarm_size, 5);
  EXPECT_DOUBLE_EQ(t1.sets[0].paper->avg_gbest, 28.1095);
  const ExperimentFile t2 = load_experiment(kPaperDir / "paper-table2.json");
  EXPECT_EQ(t2.sets[0].params.c1 + t2.sets[0].params.c2, 4.5);
  const ExperimentFile t3 = load_experiment(kPaperDir / "paper-table3.json");
  EXPECT_EQ(t3.sets[0].params.topology, pso::Topology::kRing);
  EXPECT_EQ(t3.sets[4].params.informants, 12);
  EXPECT_EQ(t3.sets[4].params.swarm_size, 12);
}

TEST(ExperimentFile, SetsOverrideDefaultsAndFileSettings) {
  const ExperimentFile f = parse(R"({
    // comments are allowed
    "runs": 10, "seed": 4, "success_tolerance_db": 1.0,
    "defaults": {"variant": "inertia", "w": 2, "v_max": 700},
    "sets": [{"w": 4}, {"set": 9, "runs": 3, "seed": 8, "variant": "spso2011", "label": "mine"}]
  })");
  ASSERT_EQ(f.sets.size(), 2u);
  EXPECT_EQ(f.sets[0].id, 1);
  EXPECT_EQ(f.sets[0].params.w, 4.0);
  EXPECT_EQ(f.sets[0].params.v_max_mm, 700.0);
  EXPECT_EQ(f.sets[0].runs, 10);
  EXPECT_EQ(f.sets[0].seed, 4u);
  EXPECT_EQ(f.sets[0].success_tolerance_db, 1.0);
  EXPECT_EQ(f.sets[1].id, 9);
  EXPECT_EQ(f.sets[1].runs, 3);
  EXPECT_EQ(f.sets[1].label, "mine");
  EXPECT_EQ(f.sets[1].params.variant, pso::Variant::kSpso2011);
}

TEST(ExperimentFile, BadInputNamesFileAndField) {
  EXPECT_EQ(error_of(R"({"sets": [{"variant": "inertia"}, {"variant": "warp"}]})"),
            "bad.json: sets[1].variant: must be one of: original, inertia, constriction, "
            "spso2006, spso2011, surrogate (got \"warp\")");
  EXPECT_EQ(
      error_of(R"({"sets": [{"variant": "spso2011", "topology": "star"}]})"),
      "bad.json: sets[0].topology: must be one of: full, ring, adaptive_random (got \"star\")");
  EXPECT_EQ(error_of(R"({"sets": [{"variant": "constriction", "phi": 3.9}]})"),
            "bad.json: sets[0].phi: must be > 4 for the constriction factor (got 3.9)");
  EXPECT_EQ(error_of(R"({"defaults": {"v_max": -500}, "sets": [{"variant": "inertia"}]})"),
            "bad.json: defaults.v_max: must be > 0 (mm per iteration) (got -500)");
  EXPECT_EQ(error_of(R"({"sets": [{"variant": "inertia", "swarm_size": 0}]})"),
            "bad.json: sets[0].swarm_size: must be in [1, 1024] (got 0)");
  EXPECT_NE(error_of(R"({"sets": [{"variant": "inertia", "vmax": 500}]})")
                .find("bad.json: sets[0].vmax: unknown field"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"sets": []})"), "bad.json: sets: must list at least one set (got [])");
  EXPECT_NE(
      error_of(R"({"sets": [{"set": 2, "variant": "inertia"}, {"set": 2, "variant": "inertia"}]})")
          .find("sets[1].set: set number used twice"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"runs": 0, "sets": [{"variant": "inertia"}]})").find("bad.json: runs"),
            std::string::npos);
}

TEST(ExperimentFile, FieldFromArgument) {
  EXPECT_EQ(field_from_argument("default").get(), field_from_argument("default").get());
  const auto survey =
      field_from_argument(std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv");
  EXPECT_GT(survey->bounds().width_mm(), 0.0);
  EXPECT_THROW(field_from_argument("/nonexistent/survey.csv"), InputError);
}

}  // namespace
}  // namespace swarm::experiment

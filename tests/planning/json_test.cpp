// The JSON formats and the swarm-plan command: the default map, the shipped examples, round trips,
// and bad input giving exit code 2 with one line that names file, field and value.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/planning/scenario.hpp"
#include "test_support.hpp"

namespace swarm::planning {
namespace {

namespace fs = std::filesystem;
const fs::path kMaps = fs::path(SWARM_SOURCE_DIR) / "deploy" / "maps";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("swarm-plan-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

struct CommandRun {
  int code;
  std::string out;
  std::string err;
};

CommandRun swarm_plan(const std::string& args) {
  const fs::path out = temp_file("stdout.txt", "");
  const fs::path err = temp_file("stderr.txt", "");
  const std::string cmd = std::string(SWARM_BIN_DIR) + "/swarm-plan " + args + " > " +
                          out.string() + " 2> " + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out), read_text(err)};
}

TEST(DefaultMap, SeveralConvexAndConcavePolygonsAroundAFreeSource) {
  const ObstacleMap map = load_obstacle_map(kMaps / "default-obstacles.json");
  ASSERT_GE(map.obstacles().size(), 5u);
  const PlanningProblem problem(map, PlanningOptions{});
  const Eigen::Vector2d source(2500, 2500);
  EXPECT_TRUE(problem.point_is_free(source));
  int concave = 0;
  for (const auto& o : map.obstacles()) {
    const auto& v = o.vertices_mm;
    double min_d = 1e300;
    int left = 0, right = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      min_d = std::min(min_d, testing::point_segment(source, v[i], v[(i + 1) % v.size()]));
      const double turn = testing::cross(v[(i + 1) % v.size()] - v[i],
                                         v[(i + 2) % v.size()] - v[(i + 1) % v.size()]);
      (turn > 0 ? left : right)++;
    }
    concave += left > 0 && right > 0;
    EXPECT_GT(min_d, 500.0) << o.name << " crowds the source";
  }
  EXPECT_GE(concave, 2);
  EXPECT_LT(concave, static_cast<int>(map.obstacles().size()));
  // The picture shipped beside it is the one swarm-plan draws.
  EXPECT_EQ(read_text(kMaps / "default-obstacles.svg"), render_svg(problem));
}

TEST(Examples, EveryShippedScenarioPlansAndItsPlanIsCurrent) {
  for (const char* name : {"default-strategy1", "u-trap-strategy2", "corridor-swap"}) {
    const Scenario s = load_scenario(kMaps / "examples" / (std::string(name) + ".json"));
    const SwarmMoves plan = plan_scenario(s);
    std::vector<Eigen::Vector2d> starts;
    std::vector<int> ids;
    for (const auto& r : s.robots) {
      starts.push_back(r.position_mm);
      ids.push_back(r.id);
    }
    const PlanningProblem problem(s.map, s.options);
    EXPECT_EQ(testing::check_plan(problem, starts, plan, 0, 5000), "") << name;
    const nlohmann::json shipped =
        nlohmann::json::parse(read_text(kMaps / "examples" / (std::string(name) + ".plan.json")));
    EXPECT_EQ(plan_to_json(plan, ids), shipped)
        << name << ": regenerate with swarm-plan (docs/planning.md)";
  }
}

TEST(Json, PlanRoundTrip) {
  const Scenario s = load_scenario(kMaps / "examples" / "u-trap-strategy2.json");
  const SwarmMoves plan = plan_scenario(s);
  const std::vector<int> ids{1};
  const nlohmann::json j = plan_to_json(plan, ids);
  std::vector<int> back_ids;
  const SwarmMoves back = plan_from_json(ConfigNode::from_json(j, "plan"), back_ids);
  EXPECT_EQ(back_ids, ids);
  EXPECT_EQ(plan_to_json(back, back_ids), j);
  ASSERT_TRUE(back.robots[0].final_value_dbm.has_value());
  EXPECT_EQ(back.robots[0].boundary_samples.size(), plan.robots[0].boundary_samples.size());
}

TEST(Json, ScenarioRoundTripGivesTheSamePlan) {
  const Scenario s = load_scenario(kMaps / "examples" / "default-strategy1.json");
  const Scenario back = parse_scenario(ConfigNode::from_json(scenario_to_json(s), "copy"), kMaps);
  std::vector<int> ids;
  for (const auto& r : s.robots) ids.push_back(r.id);
  EXPECT_EQ(plan_to_json(plan_scenario(back), ids), plan_to_json(plan_scenario(s), ids));
}

TEST(Json, BadPlanFilesAreNamed) {
  std::vector<int> ids;
  const auto bad = [&](const char* text) {
    try {
      plan_from_json(ConfigNode::parse(text, "p.json"), ids);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(
      bad(R"({"format":"swarm-plan/2","mode":"sequential","robots":[]})").find("p.json: format"),
      std::string::npos);
  EXPECT_NE(bad(R"({"format":"swarm-plan/1","mode":"sideways","robots":[]})").find("mode"),
            std::string::npos);
  EXPECT_NE(bad(R"({"format":"swarm-plan/1","mode":"sequential","robots":[],"turn_order":[3]})")
                .find("turn_order[0]"),
            std::string::npos);
}

TEST(SwarmPlan, WritesAPlanAndExitsZero) {
  const CommandRun r =
      swarm_plan((kMaps / "examples" / "corridor-swap.json").string() + " --compact");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "swarm-plan/1");
  EXPECT_EQ(j["mode"], "sequential");
  EXPECT_EQ(j["turn_order"], nlohmann::json::parse("[4, 9, 4]"));
}

TEST(SwarmPlan, HelpTellsTheTruth) {
  const CommandRun r = swarm_plan("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* word : {"--out", "--svg", "--map", "--seed", "--compact", "scenario"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

void expect_bad(const std::string& file_text, const std::vector<std::string>& words) {
  const fs::path p = temp_file("bad.json", file_text);
  const CommandRun r = swarm_plan(p.string());
  EXPECT_EQ(r.code, 2) << file_text;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("swarm-plan: error: ", 0), 0u) << r.err;
  for (const auto& w : words)
    EXPECT_NE(r.err.find(w), std::string::npos) << "missing '" << w << "' in: " << r.err;
}

const std::string kArena = R"("arena": {"min_mm": [0, 0], "max_mm": [5000, 5000]})";

TEST(SwarmPlan, BadInputExitsTwoWithOneLine) {
  expect_bad(
      "{" + kArena +
          R"(, "obstacles": [{"name": "bow", "vertices_mm": [[0,0],[400,400],[400,0],[0,300]]}],
              "robots": []})",
      {"bad.json", "obstacles[0] \"bow\"", "self-intersecting"});
  expect_bad("{" + kArena + R"(, "obstacles": [{"vertices_mm": [[0,0],[400,400]]}], "robots": []})",
             {"bad.json", "obstacles[0].vertices_mm", "at least 3"});
  expect_bad("{" + kArena +
                 R"(, "obstacles": [{"vertices_mm": [[0,0],[400,NaN],[0,400]]}], "robots": []})",
             {"bad.json", "invalid JSON"});
  expect_bad("{" + kArena +
                 R"(, "obstacles": [{"name": "far", "vertices_mm": [[9000,0],[9400,0],[9000,400]]}],
              "robots": []})",
             {"obstacles[0] \"far\"", "outside the arena"});
  expect_bad(
      "{" + kArena +
          R"(, "obstacles": [{"name": "p", "vertices_mm": [[1000,1000],[1400,1000],[1400,1400],[1000,1400]]}],
              "robots": [{"id": 1, "position_mm": [3000, 3000], "target_mm": [0, 0]},
                         {"id": 2, "position_mm": [1200, 1200], "target_mm": [0, 0]}]})",
      {"bad.json", "robots[1].position_mm", "obstacles[0] \"p\"", "1200"});
  expect_bad(
      "{" + kArena + R"(, "robots": [{"id": 1, "position_mm": [3000, 3000], "target_mm": [0, 0]},
                                           {"id": 2, "position_mm": [3050, 3000], "target_mm": [0, 0]}]})",
      {"robots[0], robots[1]", "overlapping"});
  expect_bad(
      "{" + kArena + R"(, "robots": [{"id": 1, "position_mm": [3000, 3000], "target_mm": [0, 0]},
                                           {"id": 1, "position_mm": [1000, 3000], "target_mm": [0, 0]}]})",
      {"robots[1].id", "duplicate"});
  expect_bad("{" + kArena + R"(, "robot_radius": 80, "robots": []})",
             {"robot_radius", "unknown field"});
  expect_bad("{" + kArena + R"(, "strategy": "strategy2", "robots": []})", {"field", "required"});
  expect_bad("{" + kArena + R"(, "strategy": "bug", "robots": []})", {"strategy", "\"bug\""});
}

TEST(SwarmPlan, MissingFileExitsTwo) {
  const CommandRun r = swarm_plan("/nonexistent/scenario.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/scenario.json"), std::string::npos);
}

}  // namespace
}  // namespace swarm::planning

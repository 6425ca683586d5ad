// Obstacles in experiment files and on the command line: the shipped Table IV file, inline and
// file maps, bad input named by file, field and value (exit 2 from the tool), and trajectory
// pictures that show the obstacles and the detours.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/experiment/experiment_file.hpp"
#include "swarm/experiment/runner.hpp"

namespace swarm::experiment {
namespace {

const std::filesystem::path kSource(SWARM_SOURCE_DIR);
const std::string kTool = std::string(SWARM_BIN_DIR) + "/swarm-experiment";
const std::string kTable4 = (kSource / "deploy/experiments/paper-table4.json").string();

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("swarm-experiment-obstacles-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

struct Outcome {
  int code;
  std::string out, err;
};

Outcome run(const std::string& args) {
  const auto out = temp_dir() / "stdout.txt";
  const auto err = temp_dir() / "stderr.txt";
  const std::string cmd = kTool + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string error_of(const std::string& name, const std::string& text) {
  const auto file = write(name, text);
  try {
    load_experiment(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string kMap = (kSource / "deploy/maps/default-obstacles.json").string();
const std::string kInlineMap =
    R"({"arena": {"min_mm": [0, 0], "max_mm": [5000, 5000]},
        "obstacles": [{"name": "box", "vertices_mm": [[2000, 2000], [2400, 2000], [2400, 2400], [2000, 2400]]}]})";

TEST(ObstacleFile, Table4HoldsSets18To21WithBothStrategies) {
  const ExperimentFile f = load_experiment(kTable4);
  ASSERT_NE(f.obstacles, nullptr);
  EXPECT_EQ(f.obstacles->obstacles().size(), 7u);
  ASSERT_EQ(f.sets.size(), 4u);
  const int strategies[] = {1, 2, 1, 2};
  for (std::size_t i = 0; i < 4; ++i) {
    const ExperimentSet& s = f.sets[i];
    EXPECT_EQ(s.id, 18 + static_cast<int>(i));
    EXPECT_EQ(s.obstacle_strategy, strategies[i]);
    ASSERT_NE(s.planning, nullptr);
    EXPECT_FALSE(s.planning->options().collision_avoidance);
    EXPECT_EQ(s.planning->options().strategy, strategies[i] == 1
                                                  ? planning::StaticStrategy::kStrategy1
                                                  : planning::StaticStrategy::kStrategy2);
    EXPECT_TRUE(s.paper.has_value());
    EXPECT_TRUE(static_cast<bool>(movers_for(s)));
  }
  // Sets 18-19: set 2's parameters; 20-21: SPSO fully connected with 12 seekers.
  EXPECT_EQ(f.sets[0].params.variant, pso::Variant::kInertia);
  EXPECT_EQ(f.sets[0].params.w, 3.0);
  EXPECT_EQ(f.sets[0].params.swarm_size, 5);
  EXPECT_EQ(f.sets[2].params.variant, pso::Variant::kSpso2011);
  EXPECT_EQ(f.sets[2].params.swarm_size, 12);
  EXPECT_EQ(f.sets[2].params.topology, pso::Topology::kFull);
  EXPECT_DOUBLE_EQ(f.sets[1].paper->avg_gbest, 28.2634);
}

TEST(ObstacleFile, InlineMapAndPlanningOptions) {
  const auto file = write(
      "inline.json", R"({"defaults": {"variant": "spso2011"}, "obstacles": )" + kInlineMap + R"(,
      "planning": {"boundary_sample_spacing_mm": 50},
      "sets": [{"obstacle_strategy": 2, "planning": {"point_clearance_mm": 5}},
               {"obstacle_strategy": 1}]})");
  const ExperimentFile f = load_experiment(file);
  ASSERT_NE(f.obstacles, nullptr);
  EXPECT_EQ(f.obstacles->obstacles().at(0).name, "box");
  EXPECT_EQ(f.sets[0].planning->options().boundary_sample_spacing_mm, 50.0);
  EXPECT_EQ(f.sets[0].planning->options().point_clearance_mm, 5.0);
  EXPECT_EQ(f.sets[1].planning->options().boundary_sample_spacing_mm, 50.0);
  EXPECT_EQ(f.sets[1].planning->options().point_clearance_mm, 1.0);
}

TEST(ObstacleFile, MapFileIsRelativeToTheExperimentFile) {
  std::filesystem::create_directories(temp_dir() / "maps");
  write("maps/one.json", kInlineMap);
  const ExperimentFile f = load_experiment(write(
      "relative.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": "maps/one.json", "sets": [{"obstacle_strategy": 1}]})"));
  EXPECT_EQ(f.obstacles->obstacles().size(), 1u);
}

TEST(ObstacleFile, BadInputNamesFileFieldAndValue) {
  std::string e =
      error_of("s3.json", R"({"defaults": {"variant": "spso2011"}, "obstacles": ")" + kMap + R"(",
      "sets": [{"obstacle_strategy": 3}]})");
  EXPECT_NE(e.find("s3.json"), std::string::npos) << e;
  EXPECT_NE(e.find("sets[0].obstacle_strategy"), std::string::npos) << e;
  EXPECT_NE(e.find("3"), std::string::npos) << e;

  e = error_of(
      "missing.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": "no/such-map.json", "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("missing.json"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles"), std::string::npos) << e;
  EXPECT_NE(e.find("no/such-map.json"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;

  e = error_of("nomap.json",
               R"({"defaults": {"variant": "spso2011"}, "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("nomap.json"), std::string::npos) << e;
  EXPECT_NE(e.find("sets[0].obstacle_strategy"), std::string::npos) << e;
  EXPECT_NE(e.find("needs obstacles"), std::string::npos) << e;

  e = error_of("nostrategy.json", R"({"defaults": {"variant": "spso2011"}, "obstacles": ")" + kMap +
                                      R"(", "sets": [{"set": 4}]})");
  EXPECT_NE(e.find("sets[0].obstacle_strategy"), std::string::npos) << e;
  EXPECT_NE(e.find("required"), std::string::npos) << e;

  e = error_of("planning.json",
               R"({"defaults": {"variant": "spso2011"}, "obstacles": ")" + kMap + R"(",
      "planning": {"robot_radius_mm": 80}, "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("planning.robot_radius_mm"), std::string::npos) << e;

  // Planning numbers through the planning library's table: the path, range and value named.
  e = error_of("range.json",
               R"({"defaults": {"variant": "spso2011"}, "obstacles": ")" + kMap + R"(",
      "sets": [{"obstacle_strategy": 2, "planning": {"boundary_max_samples": 2}}]})");
  EXPECT_NE(e.find("range.json: sets[0].planning.boundary_max_samples: must be in [3, 1e+06] "
                   "(got 2)"),
            std::string::npos)
      << e;

  e = error_of("noplanning.json",
               R"({"defaults": {"variant": "spso2011"}, "planning": {}, "sets": [{}]})");
  EXPECT_NE(e.find("planning"), std::string::npos) << e;

  e = error_of(
      "kind.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": 5, "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("kind.json: obstacles"), std::string::npos) << e;

  e = error_of(
      "arena.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": {"arena": {"min_mm": [0, 0], "max_mm": [6000, 5000]},
      "obstacles": []}, "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("arena"), std::string::npos) << e;
  EXPECT_NE(e.find("6000"), std::string::npos) << e;

  e = error_of(
      "polygon.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": {"arena": {"min_mm": [0, 0], "max_mm": [5000, 5000]},
      "obstacles": [{"vertices_mm": [[0, 0], [10, 10]]}]}, "sets": [{"obstacle_strategy": 1}]})");
  EXPECT_NE(e.find("polygon.json"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles[0]"), std::string::npos) << e;
}

TEST(ObstacleCli, BadInputExitsWith2AndOneLine) {
  const auto bad = write(
      "cli-bad.json",
      R"({"defaults": {"variant": "spso2011"}, "obstacles": "nowhere.json", "sets": [{"obstacle_strategy": 1}]})");
  const Outcome o = run(bad.string() + " --runs 2");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err.rfind("swarm-experiment: error: ", 0), 0u) << o.err;
  EXPECT_NE(o.err.find("nowhere.json"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;

  const auto unknown = write(
      "cli-unknown.json", R"({"defaults": {"variant": "spso2011"}, "obstacles": ")" + kMap + R"(",
      "sets": [{"obstacle_strategy": "bug"}]})");
  EXPECT_EQ(run(unknown.string() + " --runs 2").code, 2);
}

TEST(ObstacleCli, Table4PrintsOursBesideThePapers) {
  const Outcome o = run(kTable4 + " --runs 4 --no-progress");
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* v : {"28.0229", "28.2634", "33.776", "50034"}) {
    EXPECT_NE(o.out.find(v), std::string::npos) << v << "\n" << o.out;
  }
  EXPECT_NE(o.out.find("4 sets, 16 runs"), std::string::npos) << o.out;
}

TEST(ObstacleCli, JsonNamesTheStrategyOnlyWithObstacles) {
  const auto json = temp_dir() / "strategies.json";
  const Outcome o =
      run(kTable4 + " " + (kSource / "deploy/experiments/paper-table1.json").string() +
          " --runs 3 --set 18 --set 19 --set 1 --no-progress --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["obstacle_strategy"], 1);
  EXPECT_EQ(j[1]["obstacle_strategy"], 2);
  EXPECT_FALSE(j[2].contains("obstacle_strategy"));
}

TEST(ObstacleCli, TrajectoriesShowObstaclesAndDetours) {
  for (int id : {18, 19}) {
    const auto svg = temp_dir() / ("t" + std::to_string(id) + ".svg");
    const Outcome o = run(kTable4 + " --runs 1 --set " + std::to_string(id) + " --picture-set " +
                          std::to_string(id) + " --trajectories " + svg.string());
    ASSERT_EQ(o.code, 0) << o.err;
    const std::string text = slurp(svg);
    std::size_t obstacles = 0;
    for (std::size_t at = 0; (at = text.find("class=\"obstacle\"", at)) != std::string::npos;
         ++at) {
      ++obstacles;
    }
    EXPECT_EQ(obstacles, 7u);
    EXPECT_NE(text.find("class=\"trajectory\""), std::string::npos);
  }
}

// A floor map as an experiment's obstacles (issue 24): the flat's own map under its survey.
const std::string kShared(SWARM_SHARED_DIR);
const std::string kFlatMap = kShared + "/data/maps/flat.yaml";
const std::string kFlatA1 = kShared + "/data/surveys/flat-ble-a1.csv";
const std::string kFlatFloor = (kSource / "deploy/experiments/flat-floor.json").string();

TEST(FloorFile, AMapAsObstaclesJudgesAtTheStrongestReachableSpot) {
  const auto file = write("floor.json", R"({"field": {"type": "survey", "file": ")" + kFlatA1 +
                                            R"("}, "obstacles": ")" + kFlatMap + R"(",
      "defaults": {"variant": "surrogate"}, "sets": [{"set": 1}, {"set": 2, "obstacle_strategy": 1}]})");
  const ExperimentFile f = load_experiment(file);
  ASSERT_TRUE(f.obstacles && f.obstacles->floor());
  ASSERT_EQ(f.sets.size(), 2u);
  EXPECT_EQ(f.sets[0].obstacle_strategy, 0);  // nearest reachable point, the map's default
  EXPECT_EQ(f.sets[1].obstacle_strategy, 1);
  for (const auto& set : f.sets) {
    ASSERT_TRUE(set.planning && set.strongest);
    EXPECT_DOUBLE_EQ(set.planning->clearance_mm(), 80.0);  // the robots' radius from the walls
    EXPECT_TRUE(set.planning->point_is_free(set.strongest->at_mm));
    EXPECT_LE(set.strongest->dbm, f.field->max_dbm());
    EXPECT_NEAR(f.field->rssi_dbm(set.strongest->at_mm), set.strongest->dbm, 1e-9);
  }
  // The same from the command line over a file without obstacles.
  const auto open = write("open.json", R"({"defaults": {"variant": "surrogate"}, "sets": [{}]})");
  ExperimentOverrides o;
  o.field = field_from_argument(kFlatA1);
  o.map = kFlatMap;
  const ExperimentFile g = load_experiment(open, o);
  ASSERT_TRUE(g.sets[0].strongest);
  EXPECT_EQ(g.sets[0].strongest->at_mm, f.sets[0].strongest->at_mm);
}

TEST(FloorFile, BadFloorInputNamesFileFieldAndValue) {
  std::string e = error_of("bug1.json", R"({"field": {"type": "survey", "file": ")" + kFlatA1 +
                                            R"("}, "obstacles": ")" + kFlatMap + R"(",
      "defaults": {"variant": "surrogate"}, "sets": [{"obstacle_strategy": 2}]})");
  EXPECT_NE(e.find("bug1.json: sets[0].obstacle_strategy: 2 (Bug 1) walks polygon obstacles only"),
            std::string::npos)
      << e;
  e = error_of("nomap.json", R"({"obstacles": "no/such-floor.yaml", "sets": [{}]})");
  EXPECT_NE(e.find("nomap.json: obstacles: floor map file not found"), std::string::npos) << e;
  EXPECT_NE(e.find("no/such-floor.yaml"), std::string::npos) << e;

  const Outcome missing = run(kFlatFloor + " --runs 1 --map /no/such.yaml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("--map: floor map file not found (got /no/such.yaml)"),
            std::string::npos)
      << missing.err;
  const Outcome polygons = run(kFlatFloor + " --runs 1 --map " + kMap);
  EXPECT_EQ(polygons.code, 2);
  EXPECT_NE(polygons.err.find("--map: must name a map_server YAML file"), std::string::npos)
      << polygons.err;
}

// The truth of a run on the floor: every point a robot drove through (its whole route, detours
// included) is where a robot can stand, checked every 10 mm along each leg.
TEST(FloorFile, RobotsDriveOnlyWhereARobotCanStand) {
  const ExperimentFile f = load_experiment(kFlatFloor);
  for (const auto& set : f.sets) {
    RunWorkspace ws(set.params, *f.field, movers_for(set)(), set.rssi_resolution_db);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      RunTrace trace;
      ws.run(pso::run_seed(set.seed, seed), &trace);
      int checked = 0;
      for (const auto& route : trace.routes) {
        for (std::size_t i = 1; i < route.size(); ++i) {
          const int steps = static_cast<int>((route[i] - route[i - 1]).norm() / 10.0) + 1;
          for (int k = 0; k <= steps; ++k) {
            const Eigen::Vector2d p =
                route[i - 1] + (route[i] - route[i - 1]) * (double(k) / steps);
            ASSERT_TRUE(set.planning->point_is_free(p))
                << "set " << set.id << " seed " << seed << ": " << p.transpose();
            ++checked;
          }
        }
      }
      EXPECT_GT(checked, 100);
    }
  }
}

// The shipped floor file: set 32 ends at the strongest reachable spot in most runs, the JSON says
// where that is, and the picture draws the map.
TEST(FloorCli, TheFlatFloorFileRunsAndDrawsTheMap) {
  const auto json = temp_dir() / "floor.json";
  const auto svg = temp_dir() / "floor.svg";
  const Outcome o = run(kFlatFloor + " --set 32 --runs 40 --no-progress --json " + json.string() +
                        " --trajectories " + svg.string() + " --picture-set 32");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("judged at the strongest reachable spot"), std::string::npos) << o.out;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["obstacle_strategy"], 0);
  EXPECT_TRUE(j[0].contains("strongest_reachable"));
  EXPECT_GE(j[0]["success_rate"].get<double>(), 0.85) << o.out;  // 99 % over 1000 runs
  const std::string picture = slurp(svg);
  EXPECT_NE(picture.find("class=\"map-obstacles\""), std::string::npos);
  EXPECT_NE(picture.find("class=\"inflation\""), std::string::npos);
  EXPECT_NE(picture.find("class=\"trajectory\""), std::string::npos);
}

}  // namespace
}  // namespace swarm::experiment

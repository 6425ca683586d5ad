// The swarm-experiment executable: exit codes, one-line errors, JSON output identical for any
// thread count, field export and pictures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

const std::string kTool = std::string(SWARM_BIN_DIR) + "/swarm-experiment";
const std::string kPaper = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";

struct Outcome {
  int code;
  std::string out, err;
};

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() /
             ("swarm-experiment-test-" + std::to_string(getpid()));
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

Outcome run(const std::string& args) {
  const auto out = temp_dir() / "stdout.txt";
  const auto err = temp_dir() / "stderr.txt";
  const std::string cmd = kTool + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

nlohmann::json without_seconds(nlohmann::json j) {
  for (auto& set : j) set.erase("seconds");
  return j;
}

TEST(Cli, OneAndTwoThreadsWriteIdenticalJson) {
  const auto j1 = temp_dir() / "one.json";
  const auto j2 = temp_dir() / "two.json";
  const std::string files = kPaper + "paper-table1.json " + kPaper + "paper-table3.json";
  ASSERT_EQ(run(files + " --runs 60 --seed 5 --threads 1 --json " + j1.string()).code, 0);
  ASSERT_EQ(run(files + " --runs 60 --seed 5 --threads 2 --json " + j2.string()).code, 0);
  const auto a = nlohmann::json::parse(slurp(j1));
  const auto b = nlohmann::json::parse(slurp(j2));
  ASSERT_EQ(a.size(), 11u);
  EXPECT_EQ(without_seconds(a), without_seconds(b));
  for (const char* key : {"set", "runs", "avg_gbest", "std_gbest", "avg_iterations",
                          "avg_total_distance_mm", "success_rate", "gbest_success_rate",
                          "avg_estimate_error_mm", "avg_readings", "avg_duration_s", "seconds"}) {
    EXPECT_TRUE(a[0].contains(key)) << key;
  }
  EXPECT_EQ(a[0].size(), 12u);
  // Without a sensor the paper's sets read the field exactly: nothing to count or time.
  EXPECT_TRUE(a[0]["avg_readings"].is_null());
  EXPECT_TRUE(a[0]["avg_duration_s"].is_null());
  // Noise-free PSO: the estimate is Gbest's position and the field there is Gbest itself, so
  // the truth and the paper's criterion agree.
  for (const auto& set : a) EXPECT_EQ(set["success_rate"], set["gbest_success_rate"]) << set;
  EXPECT_EQ(a[0]["set"], 1);
  EXPECT_EQ(a[0]["runs"], 60);
  EXPECT_GT(a[0]["avg_gbest"].get<double>(), 27.9);  // positive dB, as the paper prints it
}

TEST(Cli, PrintsThePapersValuesBesideOurs) {
  const Outcome o = run(kPaper + "paper-table2.json --runs 20 --set 7 --set 8");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("avgGbest"), std::string::npos);
  EXPECT_NE(o.out.find("29.2826"), std::string::npos);  // set 7's published avgGbest
  EXPECT_NE(o.out.find("28.6432"), std::string::npos);
  EXPECT_EQ(o.out.find("28.5366"), std::string::npos);  // set 9 was not selected
}

TEST(Cli, BadExperimentFileIsOneLineAndExitCode2) {
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {R"({"sets": [{"variant": "warp"}]})", "sets[0].variant"},
      {R"({"sets": [{"variant": "inertia", "topology": "star"}]})", "sets[0].topology"},
      {R"({"sets": [{"variant": "constriction", "phi": 4}]})", "sets[0].phi: must be > 4"},
      {R"({"sets": [{"variant": "inertia", "v_max": -1}]})", "sets[0].v_max: must be > 0"},
      {R"({"sets": [{"variant": "inertia", "swarm_size": 0}]})", "sets[0].swarm_size"},
      {R"({"sets": [{"variant": "inertia",}]})", "invalid JSON"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto file = write("bad" + std::to_string(i) + ".json", cases[i].text);
    const Outcome o = run(file.string());
    EXPECT_EQ(o.code, 2) << cases[i].text;
    EXPECT_EQ(o.err.rfind("swarm-experiment: error: " + file.string(), 0), 0u) << o.err;
    EXPECT_NE(o.err.find(cases[i].expect), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  EXPECT_EQ(run("/nonexistent/experiment.json").code, 2);
  EXPECT_EQ(run("--threads 0 " + kPaper + "paper-table1.json").code, 2);
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("--help").code, 0);
}

TEST(Cli, ExportsTheDefaultMapAndASurvey) {
  const auto csv = temp_dir() / "default.csv";
  ASSERT_EQ(run("--export-field " + csv.string() + " --step 100").code, 0);
  const std::string text = slurp(csv);
  EXPECT_NE(text.find("x_mm"), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') - std::count(text.begin(), text.end(), '#'),
            51 * 51 + 1);  // nodes and the header line (comment lines are '#' lines of one each)
  const auto survey_csv = temp_dir() / "survey.csv";
  const Outcome o = run("--export-field " + survey_csv.string() + " --field " +
                        std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv");
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(std::filesystem::exists(survey_csv));
  EXPECT_EQ(run("--export-field " + csv.string() + " --step -5").code, 2);
}

TEST(Cli, DrawsTrajectoriesAndGbestOfOneRun) {
  const auto traj = temp_dir() / "traj.svg";
  const auto gbest = temp_dir() / "gbest.svg";
  const Outcome o =
      run(kPaper + "paper-table1.json --runs 5 --set 2 --picture-set 2 --trajectories " +
          traj.string() + " --gbest-plot " + gbest.string());
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string t = slurp(traj), g = slurp(gbest);
  EXPECT_NE(t.find("<svg"), std::string::npos);
  EXPECT_NE(t.find("polyline"), std::string::npos);
  EXPECT_NE(g.find("<svg"), std::string::npos);
  EXPECT_EQ(
      run(kPaper + "paper-table1.json --runs 5 --picture-set 99 --trajectories " + traj.string())
          .code,
      2);
}

}  // namespace

TEST(Cli, WithNoiseTheTruthJudgesTheRunsAndReadingsAndDurationAreReported) {
  const auto json = temp_dir() / "noise.json";
  const Outcome o =
      run(kPaper + "paper-table1.json --set 2 --runs 100 --noise 3.5 --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("sensor of set 2: 3.50 dB gaussian noise, 1 reading of 100 ms"),
            std::string::npos)
      << o.out;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.size(), 1u);
  const auto& set = j[0];
  EXPECT_EQ(set["noise_db"], 3.5);
  // One reading per stop: readings = stops; the duration counts travel and 0.1 s a reading.
  EXPECT_GT(set["avg_readings"].get<double>(), 5 * 10.0);
  EXPECT_GT(set["avg_duration_s"].get<double>(), 0.1 * set["avg_iterations"].get<double>());
  // A lucky reading makes Gbest look stronger than the field anywhere: the paper's criterion
  // says success more often than the true field at the estimate does.
  EXPECT_LT(set["avg_gbest"].get<double>(), 28.0 - 1.0);  // over 1 dB stronger than the max
  EXPECT_GT(set["gbest_success_rate"].get<double>(), set["success_rate"].get<double>());
}

TEST(Cli, BadNoiseIsOneLineAndExitCode2) {
  const Outcome o = run(kPaper + "paper-table1.json --noise -3");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(o.err,
            "swarm-experiment: error: command line: --noise: must be a number of dB in [0, "
            "100] or \"auto\" (got -3)\n");
  const Outcome on_model = run(kPaper + "paper-table1.json --noise auto");
  EXPECT_EQ(on_model.code, 2);
  EXPECT_NE(on_model.err.find("--noise: \"auto\" needs a survey field"), std::string::npos)
      << on_model.err;
  const auto bad = write("bad-sensor.json", R"({"sensor": {"readings": 0}, "sets": [{}]})");
  const Outcome in_file = run(bad.string());
  EXPECT_EQ(in_file.code, 2);
  EXPECT_EQ(in_file.err, "swarm-experiment: error: " + bad.string() +
                             ": sensor.readings: must be in [1, 1000] (got 0)\n");
}

TEST(Cli, TheNoiseSweepRunsEverySetAtEveryLevelAndDrawsIt) {
  const auto json = temp_dir() / "sweep.json";
  const auto svg = temp_dir() / "sweep.svg";
  const Outcome o = run(kPaper +
                        "paper-table1.json --set 2 --set 3 --runs 60 --noise-sweep 0,8 "
                        "--plot " +
                        svg.string() + " --json " + json.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("Noise sweep:"), std::string::npos) << o.out;
  const auto j = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(j.size(), 4u);  // sets 2 and 3 at 0 dB, then at 8 dB
  EXPECT_EQ(j[0]["noise_db"], 0.0);
  EXPECT_EQ(j[2]["noise_db"], 8.0);
  EXPECT_EQ(j[0]["set"], j[2]["set"]);
  // 8 dB a reading: Gbest is a lucky reading far from the source, the truth says so.
  EXPECT_GT(j[0]["success_rate"].get<double>(), j[2]["success_rate"].get<double>());
  const std::string picture = slurp(svg);
  EXPECT_NE(picture.find("set 2: inertia w1=3 vmax=500"), std::string::npos);
  EXPECT_NE(picture.find("set 3: inertia w1=4 vmax=500"), std::string::npos);
  const Outcome bad = run(kPaper + "paper-table1.json --noise-sweep 0,-1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--noise-sweep: must be a number of dB"), std::string::npos) << bad.err;
}

// swarm-experiment --advise: the ranking, the Wilson interval, the Pareto front, the surrogate
// sets from experiment files, and bad input (exit 2, one line naming file, key and value).
#include "swarm/experiment/advise.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "swarm/experiment/experiment_file.hpp"
#include "swarm/field/synthetic.hpp"

namespace swarm::experiment {
namespace {

const std::string kTool = std::string(SWARM_BIN_DIR) + "/swarm-experiment";
const std::string kFiles = std::string(SWARM_SOURCE_DIR) + "/deploy/experiments/";

struct Outcome {
  int code;
  std::string out, err;
};

std::filesystem::path temp_file(const std::string& name) {
  const auto d =
      std::filesystem::temp_directory_path() / ("swarm-advise-test-" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d / name;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Outcome run(const std::string& args) {
  const auto out = temp_file("stdout.txt"), err = temp_file("stderr.txt");
  const int status =
      std::system((kTool + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

TEST(Advise, WilsonIntervalMatchesTheFormula) {
  double lo = 0, hi = 0;
  wilson_interval(95, 100, lo, hi);
  EXPECT_NEAR(lo, 0.8882, 1e-4);
  EXPECT_NEAR(hi, 0.9785, 1e-4);
  wilson_interval(0, 50, lo, hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.0714, 1e-4);
}

TEST(Advise, ParetoFrontKeepsOnlyUndominatedRows) {
  std::vector<AdviceRow> rows(4);
  const double rate[] = {0.9, 0.8, 0.95, 0.7}, metres[] = {50, 40, 90, 60};
  for (int i = 0; i < 4; ++i) {
    rows[i].summary.success_rate = rate[i];
    rows[i].summary.avg_total_distance_mm = metres[i] * 1000;
  }
  mark_pareto(rows);
  EXPECT_TRUE(rows[0].pareto);
  EXPECT_TRUE(rows[1].pareto);
  EXPECT_TRUE(rows[2].pareto);
  EXPECT_FALSE(rows[3].pareto);  // 0.8 at 40 m beats it on both
}

TEST(Advise, CandidatesHoldThePaperSetsTheSurrogateAndTheSweep) {
  const auto field = field::default_map();
  const auto c = advice_candidates(
      {kFiles + "paper-table1.json", kFiles + "paper-table2.json", kFiles + "paper-table3.json"},
      field);
  int paper = 0, surrogate = 0, sizes = 0;
  for (const auto& a : c) {
    paper += a.name.rfind("set ", 0) == 0;
    surrogate += a.params.variant == pso::Variant::kSurrogate;
    sizes |= a.params.swarm_size == 3 ? 1 : a.params.swarm_size == 12 ? 2 : 0;
  }
  EXPECT_EQ(paper, 17);
  EXPECT_GE(surrogate, 5);
  EXPECT_EQ(sizes, 3);
}

TEST(Advise, RanksBySuccessAndPrintsTheFront) {
  const auto r = run("--advise default --runs 8 --threads 2 --plot " + temp_file("a.svg").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rank"), std::string::npos);
  EXPECT_NE(r.out.find("surrogate ucb n=5"), std::string::npos);
  EXPECT_NE(r.out.find("set 2"), std::string::npos);
  EXPECT_NE(r.out.find("*"), std::string::npos);
  const std::string svg = slurp(temp_file("a.svg"));
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("Pareto"), std::string::npos);
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
}

// The distance axis reaches past the farthest setting: with 210 m, nice ticks of 50 m stopped at
// 200 m and the farthest points were drawn over the legend.
TEST(Advise, EveryPointLiesInsideThePlot) {
  std::vector<AdviceRow> rows(3);
  const double metres[] = {10.0, 95.0, 210.0};
  for (int i = 0; i < 3; ++i) {
    rows[i].candidate = {"sweep", "row " + std::to_string(i), pso::Params::inertia_weight()};
    rows[i].summary.avg_total_distance_mm = metres[i] * 1000.0;
    rows[i].summary.success_rate = 0.3 * i + 0.2;
    rows[i].ci_low = rows[i].summary.success_rate - 0.05;
    rows[i].ci_high = rows[i].summary.success_rate + 0.05;
  }
  const auto file = temp_file("inside.svg");
  save_advice_svg(rows, "inside", file);
  const std::string svg = slurp(file);
  // The plot spans x 70 .. 560 (760 wide, 200 on the right for the legend, its dots at 590).
  int points = 0;
  for (std::size_t at = svg.find("<circle cx=\""); at != std::string::npos;
       at = svg.find("<circle cx=\"", at + 1)) {
    const double cx = std::stod(svg.substr(at + 12));
    if (cx == 590.0) continue;  // the legend
    ++points;
    EXPECT_LE(cx, 560.0 + 1e-9) << svg.substr(at, 60);
  }
  EXPECT_EQ(points, 3);
}

TEST(Advise, SurveyWithFewerThanThreePositionsIsRefused) {
  const auto f = temp_file("two.csv");
  std::ofstream(f) << "x_mm,y_mm,rssi_dbm\n0,0,-50\n100,100,-40\n100,100,-41\n";
  const auto r = run("--advise " + f.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("two.csv"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 distinct positions (got 2)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Advise, UnknownVariantAcquisitionAndBadNoiseAreRefused) {
  const char* bad[][2] = {
      {R"({"variant": "kriging"})", "variant"},
      {R"({"variant": "surrogate", "acquisition": "thompson"})", "acquisition"},
      {R"({"variant": "surrogate", "noise_min": 50})", "noise_min"},
      {R"({"variant": "surrogate", "length_scale_max": 1e9})", "length_scale_max"},
  };
  for (const auto& b : bad) {
    const auto f = temp_file("bad.json");
    std::ofstream(f) << R"({"field": {"type": "default"}, "runs": 2, "sets": [)" << b[0] << "]}";
    const auto r = run(f.string());
    EXPECT_EQ(r.code, 2) << b[0];
    EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(b[1]), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Advise, SurrogateFileRunsInProcess) {
  const auto r = run(kFiles + "surrogate.json --runs 10");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("surrogate ucb"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace swarm::experiment

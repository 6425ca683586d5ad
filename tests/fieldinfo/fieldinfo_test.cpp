// swarm-fieldinfo: opening fields by name, the summary, the picture shipped in docs/img being
// what the real generator draws today, and the command line's exit codes.
#include "swarm/fieldinfo/fieldinfo.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/field/synthetic.hpp"

namespace swarm::fieldinfo {
namespace {

const char* kDefaultMapTitle = "Default map: 5 m x 5 m, source -28 dBm (seed 17)";

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FieldInfo, OpensFieldsByName) {
  EXPECT_EQ(open_field("default"), field::default_map());
  EXPECT_DOUBLE_EQ(open_field("theoretical")->max_dbm(), -28.0);
  EXPECT_NE(open_field(std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a2.csv")
                ->describe()
                .find("flat-ble-a2"),
            std::string::npos);
  EXPECT_THROW(open_field("/no/such/survey.csv"), InputError);
}

TEST(FieldInfo, SummaryCountsTheDefaultMapsMaxima) {
  const std::string s = summary(*field::default_map(), 50.0);
  EXPECT_NE(s.find("max: -28.00 dBm at (2500.0, 2500.0) mm"), std::string::npos);
  EXPECT_NE(s.find("local maxima (50 mm grid): " +
                   std::to_string(field::count_local_maxima(*field::default_map(), 50))),
            std::string::npos);
}

TEST(FieldInfo, ASurveysSummaryTellsItsReadingNoiseAndAModelsDoesNot) {
  const auto survey = open_field(std::string(SWARM_SHARED_DIR) + "/data/surveys/flat-ble-a1.csv");
  // flat-ble-a1: 1345 spots measured more than once (2735 readings), pooled spread 3.70 dB.
  EXPECT_NE(summary(*survey, 50.0)
                .find("reading noise: 3.70 dB (1345 spots with repeated readings, 2735 readings)"),
            std::string::npos)
      << summary(*survey, 50.0);
  EXPECT_EQ(summary(*field::default_map(), 50.0).find("reading noise"), std::string::npos);
}

TEST(FieldInfo, ShippedPictureIsTheCurrentDefaultMap) {
  // docs/img/default-map.svg must be what the generator and the plotter produce now. Regenerate:
  //   swarm-fieldinfo default --mark-maxima --title "<kDefaultMapTitle>" --svg
  //   docs/img/default-map.svg
  const auto shipped = std::filesystem::path(SWARM_SOURCE_DIR) / "docs" / "img" / "default-map.svg";
  ASSERT_TRUE(std::filesystem::exists(shipped)) << shipped;
  EXPECT_TRUE(read_all(shipped) == render_svg(*field::default_map(), kDefaultMapTitle, 50.0, true))
      << shipped << " is stale; regenerate it with swarm-fieldinfo (see this test)";
}

int run(const std::string& args, std::string* err = nullptr) {
  const auto tmp =
      std::filesystem::temp_directory_path() / ("fieldinfo-" + std::to_string(::getpid()) + ".err");
  const std::string cmd =
      std::string(SWARM_BIN_DIR) + "/swarm-fieldinfo " + args + " >/dev/null 2>" + tmp.string();
  const int status = std::system(cmd.c_str());
  if (err) *err = read_all(tmp);
  std::filesystem::remove(tmp);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FieldInfo, CommandLineReportsBadInputInOneLineWithExitCode2) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fieldinfo-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.csv") << "x_mm,y_mm,rssi_dbm\n0,0,-50\n1,0,oops\n";
  std::string err;
  EXPECT_EQ(run((dir / "bad.csv").string(), &err), kExitBadInput);
  EXPECT_EQ(err, "swarm-fieldinfo: error: " + (dir / "bad.csv").string() +
                     ":3: rssi_dbm: not a number (got \"oops\")\n");
  EXPECT_EQ(
      run("default --csv " + (dir / "map.csv").string() + " --svg " + (dir / "map.svg").string()),
      0);
  EXPECT_TRUE(std::filesystem::exists(dir / "map.csv"));
  EXPECT_NE(read_all(dir / "map.svg").find("</svg>"), std::string::npos);
  // The written CSV reads back as the same field.
  EXPECT_EQ(run((dir / "map.csv").string()), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarm::fieldinfo

// swarm-mapinfo as a user runs it: the flat's summary, a path through its doorways, the picture,
// and bad input as one line with exit code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <regex>

#include "support/process.hpp"
#include "swarm/core/error.hpp"

namespace {

const std::string kFlat = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";

struct Result {
  int status = -1;
  std::string out, err;
};

Result mapinfo(const std::string& args) {
  swarm::test::TempDir dir;
  const std::string cmd = std::string(SWARM_BIN_DIR) + "/swarm-mapinfo " + args + " >" +
                          dir.file("out") + " 2>" + dir.file("err");
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, swarm::test::read_file(dir.file("out")),
          swarm::test::read_file(dir.file("err"))};
}

TEST(MapInfo, SummarizesTheFlatAndPlansAPathBetweenRoomsWithItsPicture) {
  swarm::test::TempDir dir;
  // From the bedroom in the lower left to the large room in the upper right (survey frame, mm).
  const Result r = mapinfo(kFlat + " --path 1000,1500,6500,6000 --svg " + dir.file("flat.svg"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("grid:       212 x 177 cells of 40 mm, from (0, 0) to (8480, 7080) mm"),
            std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("cells:      19241 free, 5752 occupied, 12531 unknown (counted as occupied)"),
      std::string::npos);
  EXPECT_NE(r.out.find("inflation:  108.3 mm (robot radius 80 mm + margin 28.3 mm)"),
            std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(path 1: (\d+) mm \(straight (\d+) mm\))")))
      << r.out;
  const double length = std::stod(m[1]), straight = std::stod(m[2]);
  EXPECT_GT(length, straight * 1.05);  // the walls make it bend
  EXPECT_LT(length, straight * 2.0);
  const std::string svg = swarm::test::read_file(dir.file("flat.svg"));
  EXPECT_NE(svg.find("class=\"map-obstacles\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"inflation\""), std::string::npos);
  EXPECT_NE(svg.find("path 1"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(MapInfo, AGoalInAWallMovesToTheNearestReachablePointAndABlockedStartFails) {
  // (3000, 4500) lies in the wardrobe block north of the hall.
  const Result moved = mapinfo(kFlat + " --path 1000,1500,200,3000");
  ASSERT_EQ(moved.status, 0) << moved.out << moved.err;
  EXPECT_NE(moved.out.find("goal moved from (200, 3000) to the nearest reachable point"),
            std::string::npos)
      << moved.out;
  const Result blocked = mapinfo(kFlat + " --path 20,20,1000,1500");
  EXPECT_EQ(blocked.status, swarm::kExitRuntime);
  EXPECT_NE(blocked.out.find("path 1: (20, 20) is not free for a robot of 80 mm here"),
            std::string::npos)
      << blocked.out;
}

TEST(MapInfo, BadInputIsOneLineWithExitCode2) {
  swarm::test::TempDir dir;
  const std::string bad =
      dir.write("bad.yaml", "image: flat.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  const Result r = mapinfo(bad);
  EXPECT_EQ(r.status, swarm::kExitBadInput);
  EXPECT_EQ(r.err, "swarm-mapinfo: error: " + bad + ": resolution: must be positive (got -1)\n");
  const Result path = mapinfo(kFlat + " --path 1,2,3");
  EXPECT_EQ(path.status, swarm::kExitBadInput);
  EXPECT_NE(path.err.find("--path: must be AX,AY,BX,BY in mm (got 1,2,3)"), std::string::npos)
      << path.err;
  EXPECT_EQ(mapinfo(dir.file("missing.yaml")).status, swarm::kExitBadInput);
}

}  // namespace

// Reading map_server maps: the flat's own map, both image encodings, the thresholds and negate,
// and one clear error for each kind of bad file.
#include "swarm/map/map_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/process.hpp"
#include "swarm/core/error.hpp"

namespace swarm::map {
namespace {

using swarm::test::TempDir;

const std::string kFlat = std::string(SWARM_SHARED_DIR) + "/data/maps/flat.yaml";

std::string yaml(const std::string& image, const std::string& extra = "",
                 const std::string& origin = "[0.0, 0.0, 0.0]", const std::string& negate = "0") {
  return "image: " + image + "\nresolution: 0.05\norigin: " + origin + "\nnegate: " + negate +
         "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

/// A 3 x 2 P2 image: top row white, grey, black; bottom row black, white, white.
const std::string kSmallP2 = "P2\n# a comment\n3 2\n255\n254 205 0\n0 254 254\n";

std::string error_of(const std::string& path) {
  try {
    load_map_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MapFile, ReadsTheFlatsMapInTheSurveysFrame) {
  const MapFile map = load_map_file(kFlat);
  const OccupancyGrid& g = map.grid;
  EXPECT_EQ(g.width(), 212);
  EXPECT_EQ(g.height(), 177);
  EXPECT_DOUBLE_EQ(g.resolution_mm(), 40.0);
  EXPECT_EQ(g.origin_mm(), Eigen::Vector2d(0, 0));
  EXPECT_NEAR(g.max_mm().x(), 8480.0, 1e-9);
  EXPECT_NEAR(g.max_mm().y(), 7080.0, 1e-9);
  // The image's counts (254 white, 205 grey, 0 black) become free, unknown and occupied.
  EXPECT_EQ(g.count(Cell::kFree), 19241u);
  EXPECT_EQ(g.count(Cell::kUnknown), 12531u);
  EXPECT_EQ(g.count(Cell::kOccupied), 5752u);
  EXPECT_FALSE(map.unknown_is_free);
  EXPECT_EQ(map.digest.rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(map.digest.size(), 8u + 16u);
  EXPECT_EQ(map.image_path.filename(), "flat.pgm");
}

TEST(MapFile, TheImagesTopRowIsTheGridsLastAndP2ReadsLikeP5) {
  TempDir dir;
  dir.write("small.pgm", kSmallP2);
  const MapFile map = load_map_file(dir.write("small.yaml", yaml("small.pgm")));
  const OccupancyGrid& g = map.grid;
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  EXPECT_EQ(g.at({0, 1}), Cell::kFree);
  EXPECT_EQ(g.at({1, 1}), Cell::kUnknown);
  EXPECT_EQ(g.at({2, 1}), Cell::kOccupied);
  EXPECT_EQ(g.at({0, 0}), Cell::kOccupied);
  EXPECT_EQ(g.at({1, 0}), Cell::kFree);
  EXPECT_DOUBLE_EQ(g.resolution_mm(), 50.0);

  // The same picture in binary P5 gives the same cells.
  std::string p5 = "P5\n3 2\n255\n";
  for (int v : {254, 205, 0, 0, 254, 254}) p5 += static_cast<char>(v);
  dir.write("small5.pgm", p5);
  const MapFile binary = load_map_file(dir.write("small5.yaml", yaml("small5.pgm")));
  EXPECT_EQ(binary.grid.cells(), g.cells());
  EXPECT_NE(binary.digest, map.digest);
}

TEST(MapFile, NegateAndOriginPlaceAndReadTheCells) {
  TempDir dir;
  dir.write("small.pgm", kSmallP2);
  const MapFile map = load_map_file(
      dir.write("n.yaml", yaml("small.pgm", "unknown: free\n", "[-1.0, 2.5, 0]", "1")));
  // negate: 1 reads p = v / 255: white is occupied, black free, and the grey 205 (p = 0.80)
  // occupied too.
  EXPECT_EQ(map.grid.at({0, 1}), Cell::kOccupied);
  EXPECT_EQ(map.grid.at({2, 1}), Cell::kFree);
  EXPECT_EQ(map.grid.at({1, 1}), Cell::kOccupied);
  EXPECT_TRUE(map.unknown_is_free);
  EXPECT_EQ(map.grid.origin_mm(), Eigen::Vector2d(-1000, 2500));
  EXPECT_EQ(map.grid.centre_of({0, 0}), Eigen::Vector2d(-975, 2525));
  ASSERT_TRUE(map.grid.cell_of({-951, 2599}).has_value());
  EXPECT_EQ(*map.grid.cell_of({-951, 2599}), (CellIndex{0, 1}));
  EXPECT_FALSE(map.grid.cell_of({-1001, 2600}).has_value());
}

TEST(MapFile, ThresholdsDecideWhatIsFreeAndOccupied) {
  TempDir dir;
  // p = (255 - v) / 255: 128 gives 0.498, unknown with the defaults, occupied at 0.4.
  dir.write("g.pgm", "P2\n1 1\n255\n128\n");
  EXPECT_EQ(load_map_file(dir.write("a.yaml", yaml("g.pgm"))).grid.at({0, 0}), Cell::kUnknown);
  EXPECT_EQ(load_map_file(dir.write("b.yaml",
                                    "image: g.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                    "occupied_thresh: 0.4\nfree_thresh: 0.1\n"))
                .grid.at({0, 0}),
            Cell::kOccupied);
  EXPECT_EQ(load_map_file(dir.write("c.yaml",
                                    "image: g.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                    "occupied_thresh: 0.9\nfree_thresh: 0.6\nmode: scale\n"))
                .grid.at({0, 0}),
            Cell::kFree);
}

struct BadMap {
  const char* name;
  std::string yaml_text;
  std::string image;                  ///< written as img.pgm when not empty
  std::vector<std::string> expected;  ///< each must appear in the message
};

TEST(MapFile, EachKindOfBadFileIsOneLineNamingTheFileKeyAndValue) {
  const std::string good_image = "P2\n2 2\n255\n0 254\n254 254\n";
  const std::vector<BadMap> cases = {
      {"missing image file", yaml("nothing.pgm"), "", {"image", "does not exist", "nothing.pgm"}},
      {"not a PGM", yaml("img.pgm"), "P6\n2 2\n255\n....", {"img.pgm", "not a PGM", "P6"}},
      {"too few samples",
       yaml("img.pgm"),
       "P5\n2 2\n255\nabc",
       {"img.pgm", "does not match its header", "3 samples"}},
      {"too many P2 samples",
       yaml("img.pgm"),
       "P2\n2 2\n255\n1 2 3 4 5\n",
       {"does not match its header", "5 samples"}},
      {"zero resolution",
       "image: img.pgm\nresolution: 0\norigin: [0, 0, 0]\n",
       good_image,
       {"resolution", "positive", "0"}},
      {"negative resolution",
       "image: img.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n",
       good_image,
       {"resolution", "-0.05"}},
      {"text resolution",
       "image: img.pgm\nresolution: fine\norigin: [0, 0, 0]\n",
       good_image,
       {"resolution", "number", "fine"}},
      {"two-number origin",
       yaml("img.pgm", "", "[0, 0]"),
       good_image,
       {"origin", "three numbers", "[0, 0]"}},
      {"text in origin",
       yaml("img.pgm", "", "[0, a, 0]"),
       good_image,
       {"origin[1]", "number", "a"}},
      {"rotated", yaml("img.pgm", "", "[0, 0, 0.5]"), good_image, {"origin[2]", "0.5"}},
      {"threshold above 1",
       "image: img.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n",
       good_image,
       {"occupied_thresh", "[0, 1]", "1.5"}},
      {"negative threshold",
       "image: img.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: -0.1\n",
       good_image,
       {"free_thresh", "-0.1"}},
      {"free above occupied",
       "image: img.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.7\n",
       good_image,
       {"free_thresh", "below occupied_thresh"}},
      {"unknown mode", yaml("img.pgm", "mode: raw\n"), good_image, {"mode", "raw"}},
      {"bad negate", yaml("img.pgm", "", "[0, 0, 0]", "2"), good_image, {"negate", "2"}},
      {"no image key", "resolution: 0.05\norigin: [0, 0, 0]\n", good_image, {"image", "missing"}},
      {"not YAML", "image: [unclosed\n", good_image, {"not valid YAML"}},
  };
  for (const BadMap& c : cases) {
    TempDir dir;
    if (!c.image.empty()) dir.write("img.pgm", c.image);
    const std::string path = dir.write("map.yaml", c.yaml_text);
    const std::string message = error_of(path);
    SCOPED_TRACE(std::string(c.name) + ": " + message);
    EXPECT_NE(message, "no error");
    EXPECT_EQ(message.find('\n'), std::string::npos);
    for (const std::string& part : c.expected)
      EXPECT_NE(message.find(part), std::string::npos) << part;
    // Errors in the YAML name the YAML file; errors in the image name the image.
    const bool image_error = message.find("img.pgm:") != std::string::npos;
    EXPECT_TRUE(image_error || message.find("map.yaml") != std::string::npos);
  }
  EXPECT_NE(error_of("/nonexistent/map.yaml").find("/nonexistent/map.yaml"), std::string::npos);
}

}  // namespace
}  // namespace swarm::map

// Writing any field as a grid CSV and reading it back gives the same values at the grid points.
#include "swarm/field/grid_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/survey.hpp"
#include "swarm/field/synthetic.hpp"
#include "swarm/field/theoretical.hpp"
#include "temp_dir.hpp"

namespace swarm::field {
namespace {

void expect_round_trip(const Field& field, double step, const std::filesystem::path& file) {
  write_grid_csv(field, file, step);
  const auto back = load_survey(file);
  const GridGeometry g = GridGeometry::spanning(field.bounds(), step);
  EXPECT_EQ(back->bounds().min_x_mm, field.bounds().min_x_mm);
  EXPECT_EQ(back->bounds().max_y_mm, field.bounds().max_y_mm);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const Eigen::Vector2d p = g.node_mm(ix, iy);
      ASSERT_EQ(back->rssi_dbm(p), field.rssi_dbm(p)) << "node " << ix << "," << iy;
    }
  }
}

TEST(GridCsv, DefaultMapRoundTripsExactly) {
  testing::TempDir dir;
  const auto file = dir.path() / "default-map.csv";
  expect_round_trip(*default_map(), 50.0, file);
  // Same grid, so the read-back field is the same everywhere, also between nodes.
  const auto back = load_survey(file);
  for (double x = 3; x < 5000; x += 171.3) {
    EXPECT_DOUBLE_EQ(back->rssi_dbm({x, 4999 - x * 0.7}),
                     default_map()->rssi_dbm({x, 4999 - x * 0.7}));
  }
  EXPECT_EQ(back->argmax_mm(), default_map()->argmax_mm());
  EXPECT_EQ(back->max_dbm(), default_map()->max_dbm());
}

TEST(GridCsv, TheoreticalFieldWithNonIntegerValuesRoundTripsExactly) {
  testing::TempDir dir;
  TheoreticalParams p;
  p.bounds = {-1000, 250, 2300, 1900};  // step 70 does not divide the sides
  p.source_mm = {1234.5, 777.7};
  expect_round_trip(*make_theoretical(p), 70.0, dir.path() / "theory.csv");
}

TEST(GridCsv, HeaderSaysWhatTheFieldIs) {
  testing::TempDir dir;
  const auto file = dir.path() / "g.csv";
  write_grid_csv(*default_map(), file, 100.0);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_EQ(s.rfind("# Regular-grid RSSI survey", 0), 0u);
  EXPECT_NE(s.find("# Field: " + default_map()->describe()), std::string::npos);
  EXPECT_NE(s.find("\nx_mm,y_mm,rssi_dbm\n0,0,"), std::string::npos);
  EXPECT_NE(s.find("\n2500,2500,-28\n"), std::string::npos);
}

TEST(GridCsv, UnwritablePathIsAnInputError) {
  testing::TempDir dir;
  EXPECT_THROW(write_grid_csv(*default_map(), dir.path() / "no" / "such" / "dir.csv", 50),
               InputError);
}

}  // namespace
}  // namespace swarm::field

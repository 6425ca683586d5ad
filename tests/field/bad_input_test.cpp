// Every kind of bad survey file is an InputError naming the file and, for a row, the line.
#include <gtest/gtest.h>

#include "swarm/core/error.hpp"
#include "swarm/field/survey.hpp"
#include "temp_dir.hpp"

namespace swarm::field {
namespace {

using testing::TempDir;

std::string error_of(const std::filesystem::path& file) {
  try {
    read_survey_csv(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

const std::string kHeader = "# test survey\nx_mm,y_mm,rssi_dbm\n";
const std::string kGood = "0,0,-50\n1000,0,-60\n0,1000,-70\n";

TEST(SurveyBadInput, UnparsableValueNamesFileLineColumnAndValue) {
  TempDir dir;
  // Line 1 comment, 2 header, 3..5 good, 6 bad.
  const auto file = dir.write("flat.csv", kHeader + kGood + "500,500,abc\n");
  EXPECT_EQ(error_of(file), file.string() + ":6: rssi_dbm: not a number (got \"abc\")");
}

TEST(SurveyBadInput, TrailingGarbageInANumberIsRejected) {
  TempDir dir;
  const auto file = dir.write("garbage.csv", kHeader + "12x,0,-50\n" + kGood);
  EXPECT_EQ(error_of(file), file.string() + ":3: x_mm: not a number (got \"12x\")");
}

TEST(SurveyBadInput, NanIsRejected) {
  TempDir dir;
  const auto file = dir.write("nan.csv", kHeader + kGood + "10,nan,-50\n");
  EXPECT_EQ(error_of(file), file.string() + ":6: y_mm: not a finite number (got \"nan\")");
  const auto inf = dir.write("inf.csv", kHeader + "10,10,-inf\n" + kGood);
  EXPECT_EQ(error_of(inf), inf.string() + ":3: rssi_dbm: not a finite number (got \"-inf\")");
}

TEST(SurveyBadInput, MissingColumnInARowIsRejected) {
  TempDir dir;
  const auto file = dir.write("short.csv", kHeader + kGood + "10,20\n");
  EXPECT_EQ(error_of(file), file.string() + ":6: expected 3 columns, found 2 (got \"10,20\")");
}

TEST(SurveyBadInput, EmptyCellIsRejected) {
  TempDir dir;
  const auto file = dir.write("empty.csv", kHeader + "10,,-50\n" + kGood);
  EXPECT_EQ(error_of(file), file.string() + ":3: y_mm: not a number (got \"\")");
}

TEST(SurveyBadInput, MissingHeaderColumnIsRejected) {
  TempDir dir;
  const auto file = dir.write("header.csv", "# no rssi column\nx_mm,y_mm,dbm\n" + kGood);
  EXPECT_EQ(error_of(file), file.string() +
                                ":2: header: missing column rssi_dbm (expected x_mm,y_mm,rssi_dbm) "
                                "(got \"x_mm,y_mm,dbm\")");
  const auto none = dir.write("none.csv", "# only comments\n\n");
  EXPECT_EQ(error_of(none), none.string() + ": no header line x_mm,y_mm,rssi_dbm");
}

TEST(SurveyBadInput, FewerThanThreeDistinctPointsIsRejected) {
  TempDir dir;
  const auto file = dir.write("two.csv", kHeader + "0,0,-50\n0,0,-51\n100,0,-60\n100,0,-61\n");
  EXPECT_EQ(error_of(file), file.string() + ": needs at least 3 distinct positions (got 2)");
}

TEST(SurveyBadInput, PointsOnOneLineCoverNoArea) {
  TempDir dir;
  const auto file = dir.write("line.csv", kHeader + "0,0,-50\n100,0,-60\n200,0,-61\n");
  EXPECT_NE(error_of(file).find("line.csv: all positions lie on one axis-parallel line"),
            std::string::npos);
}

TEST(SurveyBadInput, MissingFileIsRejected) {
  TempDir dir;
  EXPECT_EQ(error_of(dir.path() / "absent.csv"),
            (dir.path() / "absent.csv").string() + ": survey file does not exist");
  EXPECT_THROW(load_survey(dir.path() / "absent.csv"), InputError);
}

TEST(SurveyBadInput, ColumnsInAnyOrderWithExtrasAreAccepted) {
  TempDir dir;
  const auto file = dir.write(
      "order.csv", "rssi_dbm, note ,y_mm,x_mm\r\n-50,a,0,0\r\n-60,b,0,1000\r\n-70,c,1000,0\r\n");
  const auto s = read_survey_csv(file);
  ASSERT_EQ(s.rssi_dbm.size(), 3u);
  EXPECT_EQ(s.positions_mm[1], Eigen::Vector2d(1000, 0));
  EXPECT_DOUBLE_EQ(s.rssi_dbm[2], -70);
}

}  // namespace
}  // namespace swarm::field

// Fields chosen by JSON configuration.
#include "swarm/field/field_config.hpp"

#include <gtest/gtest.h>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/field/grid_field.hpp"
#include "swarm/field/synthetic.hpp"
#include "temp_dir.hpp"

namespace swarm::field {
namespace {

FieldPtr from(const std::string& json, const std::filesystem::path& base = ".") {
  return field_from_config(ConfigNode::parse(json, "test.json"), base);
}

std::string error_of(const std::string& json) {
  try {
    from(json);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(FieldConfig, DefaultIsTheDefaultMap) {
  EXPECT_EQ(from(R"({"type":"default"})"), default_map());
}

TEST(FieldConfig, SurveyFileIsRelativeToTheBaseDir) {
  const auto f =
      from(R"({"type":"survey","file":"flat-ble-a1.csv","grid_step_mm":100,"method":"idw"})",
           std::filesystem::path(SWARM_SHARED_DIR) / "data" / "surveys");
  EXPECT_NE(f->describe().find("flat-ble-a1.csv"), std::string::npos);
  EXPECT_NE(f->describe().find("idw"), std::string::npos);
}

TEST(FieldConfig, SyntheticWithOnlyASeedHasTheDefaultRoughness) {
  const auto f = from(R"({"type":"synthetic","seed":99})");
  SyntheticMapParams p = default_map_params();
  p.seed = 99;
  EXPECT_EQ(dynamic_cast<const GridField&>(*f).values(),
            dynamic_cast<const GridField&>(*make_synthetic(p)).values());
  const auto g = from(R"({"type":"synthetic","width_mm":3000,"height_mm":2000,"source_dbm":-35})");
  EXPECT_DOUBLE_EQ(g->bounds().max_x_mm, 3000);
  EXPECT_DOUBLE_EQ(g->max_dbm(), -35);
  EXPECT_EQ(g->argmax_mm(), Eigen::Vector2d(1500, 1000));
  const auto single = from(R"({"type":"synthetic","source_plateau_radius_mm":0,"quantize":false})");
  int at_max = 0;
  for (double v : dynamic_cast<const GridField&>(*single).values())
    at_max += v == single->max_dbm();
  EXPECT_EQ(at_max, 1);
}

TEST(FieldConfig, Theoretical) {
  const auto f = from(R"({"type":"theoretical","alpha":3,"source_dbm":-30})");
  EXPECT_DOUBLE_EQ(f->max_dbm(), -30);
  EXPECT_NEAR(f->rssi_dbm({3500, 2500}), -30 - 30 * std::log10(2.0), 1e-9);
}

TEST(FieldConfig, ErrorsNameTheKeyAndValue) {
  EXPECT_NE(error_of(R"({"type":"default","seed":1})").find("seed"), std::string::npos);
  EXPECT_NE(error_of(R"({"type":"synthetic","shadowing_sigma":1})").find("shadowing_sigma"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"flat"})").find("type"), std::string::npos);
  EXPECT_NE(error_of(R"({"type":"synthetic","fading_sigma_db":-2})").find("fading_sigma_db"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"survey"})").find("file"), std::string::npos);
  EXPECT_NE(error_of(R"({"type":"synthetic","source_plateau_radius_mm":4000})")
                .find("source_plateau_radius_mm"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"type":"survey","file":"missing.csv"})").find("missing.csv"),
            std::string::npos);
  EXPECT_NE(error_of(R"([1,2])").find("test.json"), std::string::npos);
}

}  // namespace
}  // namespace swarm::field

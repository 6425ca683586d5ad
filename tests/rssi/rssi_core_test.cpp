// The rssi service's core without DDS: configuration, the sim backend, which arrivals to sample.
#include <gtest/gtest.h>

#include <cmath>

#include "swarm/core/error.hpp"
#include "swarm/pso/random.hpp"
#include "swarm/rssi/arrival_tracker.hpp"
#include "swarm/rssi/rssi_source.hpp"

namespace swarm::rssi {
namespace {

RssiServiceConfig config_from(const std::string& json) {
  return parse_config(ConfigNode::parse(json, std::string(SWARM_SOURCE_DIR) + "/test-config.json"));
}

/// The InputError's message for a configuration, "no error" when it parses.
std::string error_of(const std::string& json) {
  try {
    config_from(json);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

swarm::msg::RobotStatus arrived(std::uint32_t robot, std::uint32_t iteration, double x, double y,
                                swarm::msg::RobotState state = swarm::msg::ROBOT_ARRIVED) {
  swarm::msg::RobotStatus s;
  s.robot_id(robot);
  s.iteration(iteration);
  s.state(state);
  s.position().x_mm(x);
  s.position().y_mm(y);
  return s;
}

TEST(RssiConfig, DefaultsAndLauncherKeys) {
  const auto d = config_from("{}");
  EXPECT_EQ(d.backend, "sim");
  EXPECT_EQ(d.sensor.noise_db, 0.0);
  EXPECT_EQ(d.sensor.readings, 1);
  EXPECT_FALSE(d.sensor.quantize_dbm);
  const auto c =
      config_from(R"({"backend": "sim", "noise_db": 2, "samples": 5, "quantize_dbm": true,
      "seed": 4, "run_id": "r", "domain": 3, "world": {"seed": 9, "robots": {"count": 2}}})");
  EXPECT_EQ(c.sensor.noise_db, 2.0);
  EXPECT_EQ(c.sensor.readings, 5);
  EXPECT_TRUE(c.sensor.quantize_dbm);
  EXPECT_EQ(c.world.seed, 9u);
  EXPECT_EQ(c.world.robots.size(), 2u);
}

TEST(RssiConfig, BadFieldsAreInputErrors) {
  try {
    config_from(R"({"backend": "xbe"})");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("xbe"), std::string::npos) << e.what();
  }
  EXPECT_THROW(config_from(R"({"samples": 0})"), InputError);
  EXPECT_THROW(config_from(R"({"noise_db": -1})"), InputError);
  EXPECT_THROW(config_from(R"({"nosie_db": 1})"), InputError);
}

TEST(SimRssi, WithoutNoiseTheSampleIsTheFieldValueExactly) {
  const auto c = config_from("{}");
  const MeasureRequest at_source{1, 0, {2500.0, 2500.0}};
  const auto m = simulate_measurement(c, at_source);
  ASSERT_TRUE(m.ok);
  EXPECT_NEAR(m.rssi_dbm, -28.0, 1e-9);  // the default map's source
  EXPECT_EQ(m.sample_count, 1);
  EXPECT_EQ(m.spread_db, 0.0);
  const MeasureRequest elsewhere{2, 3, {700.0, 4100.0}};
  EXPECT_EQ(simulate_measurement(c, elsewhere).rssi_dbm,
            c.world.field->rssi_dbm(elsewhere.position_mm));
  EXPECT_LT(simulate_measurement(c, elsewhere).rssi_dbm, -28.0);
}

TEST(SimRssi, NoiseIsDeterministicPerRobotAndIteration) {
  const auto c = config_from(R"({"noise_db": 3, "samples": 20})");
  const MeasureRequest r{2, 7, {1200.0, 3300.0}};
  const auto a = simulate_measurement(c, r);
  const auto b = simulate_measurement(config_from(R"({"noise_db": 3, "samples": 20})"), r);
  EXPECT_EQ(a.rssi_dbm, b.rssi_dbm);  // a restarted service reproduces the sample
  EXPECT_EQ(a.spread_db, b.spread_db);
  EXPECT_GT(a.spread_db, 1.5);
  EXPECT_LT(a.spread_db, 5.0);
  EXPECT_EQ(a.sample_count, 20);
  const double truth = c.world.field->rssi_dbm(r.position_mm);
  EXPECT_NE(a.rssi_dbm, truth);
  EXPECT_NEAR(a.rssi_dbm, truth, 4 * 3.0 / std::sqrt(20.0));
  EXPECT_NE(simulate_measurement(c, {2, 8, r.position_mm}).rssi_dbm, a.rssi_dbm);
  EXPECT_NE(simulate_measurement(c, {3, 7, r.position_mm}).rssi_dbm, a.rssi_dbm);
  EXPECT_NE(
      simulate_measurement(config_from(R"({"noise_db": 3, "samples": 20, "seed": 1})"), r).rssi_dbm,
      a.rssi_dbm);
}

TEST(RssiConfig, TheSensorObjectOrItsAliasesButNotBoth) {
  const auto c = config_from(
      R"({"sensor": {"noise_db": 2.5, "readings": 3, "reading_interval_ms": 40}, "seed": 2})");
  EXPECT_EQ(c.sensor.noise_db, 2.5);
  EXPECT_EQ(c.sensor.readings, 3);
  EXPECT_EQ(c.sensor_model->stop_seconds(), 0.12);
  const auto alias = error_of(R"({"sensor": {"noise_db": 1}, "samples": 4})");
  EXPECT_NE(alias.find("test-config.json: samples: is an alias"), std::string::npos) << alias;
  // "auto" needs a survey: the default map is a model.
  const auto on_model = error_of(R"({"sensor": {"noise_db": "auto"}})");
  EXPECT_NE(on_model.find("sensor.noise_db: \"auto\" needs a survey field"), std::string::npos)
      << on_model;
  const auto survey =
      config_from(R"({"sensor": {"noise_db": "auto"}, "world": {"field":
      {"type": "survey", "file": ")" +
                  std::string(SWARM_SHARED_DIR) + R"(/data/surveys/flat-ble-a1.csv"}}})");
  EXPECT_NEAR(survey.sensor_model->noise_db(), 3.70, 0.01);
}

TEST(SimRssi, ReadsThroughTheSensorModelWithSwarmExperimentsKeys) {
  // World seed S and rssi seed r are swarm-experiment's run r of seed S: the same readings.
  const auto c = config_from(R"({"noise_db": 3, "seed": 4, "world": {"seed": 9}})");
  const MeasureRequest r{2, 7, {1200.0, 3300.0}};
  const swarm::sensor::ReadingKey key{swarm::pso::run_seed(9, 4), 2, 7, 0};
  EXPECT_EQ(simulate_measurement(c, r).rssi_dbm,
            c.sensor_model->measure(c.world.field->rssi_dbm(r.position_mm), key).rssi_dbm);
}

TEST(SimRssi, QuantizedReadingsAreWholeDbm) {
  const auto c = config_from(R"({"noise_db": 2, "quantize_dbm": true})");
  for (std::uint32_t it = 0; it < 20; ++it) {
    const auto m = simulate_measurement(c, {1, it, {1800.0, 2100.0}});
    EXPECT_EQ(m.rssi_dbm, std::round(m.rssi_dbm)) << it;
  }
  const auto exact = config_from(R"({"quantize_dbm": true})");
  const Eigen::Vector2d p{1800.0, 2100.0};
  EXPECT_EQ(simulate_measurement(exact, {1, 0, p}).rssi_dbm,
            std::round(exact.world.field->rssi_dbm(p)));
}

TEST(SimRssi, FactoryKnowsSimAndMeasuresSynchronously) {
  const auto c = config_from("{}");
  auto source = make_rssi_source(c);
  EXPECT_EQ(source->name(), "sim");
  bool called = false;
  source->measure({1, 0, {2500.0, 2500.0}}, [&](const Measurement& m) {
    called = true;
    EXPECT_NEAR(m.rssi_dbm, -28.0, 1e-9);
  });
  EXPECT_TRUE(called);
  auto bad = c;
  bad.backend = "xbee";
  EXPECT_THROW(make_rssi_source(bad), InputError);
}

TEST(ArrivalTracker, SamplesEachArrivalOnce) {
  const auto world = world::default_world();
  ArrivalTracker t(world);
  using V = ArrivalTracker::Verdict;
  EXPECT_EQ(t.on_status(arrived(1, 0, 100, 200, swarm::msg::ROBOT_MOVING)).verdict, V::kNotArrival);
  const auto r = t.on_status(arrived(1, 0, 100, 200));
  ASSERT_EQ(r.verdict, V::kSample);
  EXPECT_EQ(r.request.robot_id, 1u);
  EXPECT_EQ(r.request.iteration, 0u);
  EXPECT_EQ(r.request.position_mm, Eigen::Vector2d(100, 200));
  EXPECT_EQ(t.on_status(arrived(1, 0, 100, 200)).verdict, V::kDone);  // repeated status
  EXPECT_EQ(t.on_status(arrived(2, 0, 300, 200)).verdict, V::kSample);
  EXPECT_EQ(t.on_status(arrived(1, 1, 150, 250)).verdict, V::kSample);
  EXPECT_EQ(t.on_status(arrived(1, 0, 100, 200)).verdict, V::kDone);  // older than the latest
}

TEST(ArrivalTracker, SkipsWhatWasPublishedBeforeARestartAndRetriesFailures) {
  const auto world = world::default_world();
  ArrivalTracker t(world);
  using V = ArrivalTracker::Verdict;
  t.mark_published(3, 4);
  EXPECT_EQ(t.on_status(arrived(3, 4, 1, 1)).verdict, V::kDone);
  EXPECT_EQ(t.on_status(arrived(3, 5, 1, 1)).verdict, V::kSample);
  t.release({3, 5, {0.0, 0.0}});  // the measurement failed
  EXPECT_EQ(t.on_status(arrived(3, 5, 1, 1)).verdict, V::kSample);
  t.mark_published(3, 2);  // an older sample does not reopen anything
  EXPECT_EQ(t.on_status(arrived(3, 5, 1, 1)).verdict, V::kDone);
}

TEST(ArrivalTracker, UnknownRobotsAndNonFinitePositionsAreRejected) {
  const auto world = world::default_world();
  ArrivalTracker t(world);
  using V = ArrivalTracker::Verdict;
  const auto unknown = t.on_status(arrived(42, 0, 100, 100));
  EXPECT_EQ(unknown.verdict, V::kRejected);
  EXPECT_NE(unknown.problem.find("42"), std::string::npos);
  EXPECT_EQ(t.on_status(arrived(1, 0, NAN, 100)).verdict, V::kRejected);
  EXPECT_EQ(t.on_status(arrived(1, 0, 100, INFINITY)).verdict, V::kRejected);
  EXPECT_EQ(t.on_status(arrived(1, 0, 100, 100)).verdict, V::kSample);  // the bad one took nothing
}

swarm::msg::RobotStatus sampling(std::uint32_t id, std::uint32_t it, std::uint16_t point) {
  auto s = arrived(id, it, 1000.0 + point, 500.0, swarm::msg::ROBOT_SAMPLING);
  s.walk_point(point);
  return s;
}

TEST(ArrivalTracker, SamplesEveryStopOfAWalkOnceAndThenTheArrival) {
  const auto world = world::default_world();
  ArrivalTracker t(world);
  using V = ArrivalTracker::Verdict;
  const auto first = t.on_status(sampling(2, 3, 1));
  ASSERT_EQ(first.verdict, V::kSample);
  EXPECT_EQ(first.request.walk_point, 1);
  EXPECT_EQ(first.request.iteration, 3u);
  EXPECT_EQ(t.on_status(sampling(2, 3, 1)).verdict, V::kDone);  // the status repeated
  EXPECT_EQ(t.on_status(sampling(2, 3, 2)).verdict, V::kSample);
  const auto arrival = t.on_status(arrived(2, 3, 1, 1));
  ASSERT_EQ(arrival.verdict, V::kSample);
  EXPECT_EQ(arrival.request.walk_point, 0);
  EXPECT_EQ(t.on_status(sampling(2, 3, 5)).verdict, V::kDone);  // the walk is over
  EXPECT_EQ(t.on_status(sampling(2, 4, 1)).verdict, V::kSample);
  // A failed walk reading is retried, and only that one.
  t.release({2, 4, {0.0, 0.0}, 1});
  EXPECT_EQ(t.on_status(sampling(2, 4, 1)).verdict, V::kSample);
  EXPECT_EQ(t.on_status(sampling(2, 4, 1)).verdict, V::kDone);
  // A restart's history (the arrival of iteration 4 already published) ends the walk too.
  t.mark_published(2, 4);
  EXPECT_EQ(t.on_status(sampling(2, 4, 2)).verdict, V::kDone);
  EXPECT_EQ(t.on_status(sampling(2, 0, 0)).verdict, V::kRejected);  // sampling without a point
}

TEST(SimRssi, EachStopOfAWalkHasItsOwnNoiseAndTheArrivalKeepsItsOwn) {
  const auto c = config_from(R"({"noise_db": 2.0})");
  const Eigen::Vector2d p{1800.0, 2100.0};
  const double arrival = simulate_measurement(c, {1, 4, p}).rssi_dbm;
  const double stop1 = simulate_measurement(c, {1, 4, p, 1}).rssi_dbm;
  const double stop2 = simulate_measurement(c, {1, 4, p, 2}).rssi_dbm;
  EXPECT_NE(arrival, stop1);
  EXPECT_NE(stop1, stop2);
  EXPECT_EQ(stop1, simulate_measurement(c, {1, 4, p, 1}).rssi_dbm);  // seeded, not drawn
}

}  // namespace
}  // namespace swarm::rssi

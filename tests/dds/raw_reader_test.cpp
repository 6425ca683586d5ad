// RawReader and CdrDecoder: the listener copies bytes, the decoder gives the JSON DynamicReader
// gives, for samples of every topic (generated writers' bytes, the wire format of the system).
#include "swarm/dds/raw_reader.hpp"

#include <fastrtps/types/DynamicDataFactory.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <mutex>
#include <random>
#include <set>

#include "../support/test_domain.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using swarm::test::test_domain;

using namespace std::chrono_literals;
namespace msg = swarm::msg;
namespace topics = swarm::dds::topics;
using swarm::dds::Participant;

swarm::dds::ParticipantOptions options(const char* name) {
  swarm::dds::ParticipantOptions o;
  o.domain_id = test_domain();
  o.name = name;
  return o;
}

/// Values that differ from the defaults, so a member read from the wrong offset shows.
struct Filler {
  std::mt19937_64 rng{7};
  double real() { return std::uniform_real_distribution<double>(-5000.0, 5000.0)(rng); }
  std::uint32_t count(std::uint32_t hi) { return static_cast<std::uint32_t>(rng() % hi) + 1; }
  std::string text(std::size_t max) {
    std::string s;
    for (std::size_t i = 0, n = rng() % (max + 1); i < n; ++i)
      s += static_cast<char>('a' + rng() % 26);
    return s;
  }
  msg::Point2 point() {
    msg::Point2 p;
    p.x_mm(real());
    p.y_mm(real());
    return p;
  }
  msg::RunHeader header() {
    msg::RunHeader h;
    h.stamp_ns(static_cast<std::int64_t>(rng() >> 1) * -1);
    h.run_id(text(64));
    return h;
  }
};

template <typename Msg>
std::vector<std::uint8_t> serialized(Msg& m) {
  typename swarm::dds::PubSubTypeOf<Msg>::type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&m)());
  EXPECT_TRUE(support.serialize(&m, &payload));
  return {payload.data, payload.data + payload.length};
}

/// One sample of every topic, serialized by the generated type support.
std::vector<std::pair<const swarm::dds::TopicSpec*, std::vector<std::uint8_t>>> samples(Filler& f) {
  std::vector<std::pair<const swarm::dds::TopicSpec*, std::vector<std::uint8_t>>> out;
  msg::RobotPose pose;
  pose.header(f.header());
  pose.robot_id(f.count(100));
  pose.source_stamp_ns(-17);
  pose.frame_number(f.count(1000000));
  pose.x_mm(f.real());
  pose.y_mm(f.real());
  pose.heading_rad(f.real());
  pose.quality(msg::POSE_LOST);
  pose.source(f.text(16));
  out.emplace_back(&topics::kPoses, serialized(pose));
  out.emplace_back(&topics::kGroundTruth, serialized(pose));
  msg::RssiSample rssi;
  rssi.header(f.header());
  rssi.robot_id(f.count(100));
  rssi.iteration(f.count(99));
  rssi.position(f.point());
  rssi.rssi_dbm(f.real());
  rssi.sample_count(static_cast<std::uint16_t>(f.count(60000)));
  rssi.rejected_count(3);
  rssi.spread_db(f.real());
  rssi.source(f.text(16));
  out.emplace_back(&topics::kRssi, serialized(rssi));
  rssi.walk_point(static_cast<std::uint16_t>(f.count(60000)));  // a Strategy 2 stop's reading
  out.emplace_back(&topics::kBoundaryRssi, serialized(rssi));
  msg::IterationTargets targets;
  targets.header(f.header());
  targets.iteration(f.count(50));
  for (std::uint32_t i = 0, n = f.count(12); i < n; ++i) {
    msg::RobotTarget t;
    t.robot_id(i + 1);
    t.target(f.point());
    targets.targets().push_back(t);
  }
  out.emplace_back(&topics::kTargets, serialized(targets));
  msg::IterationPlan plan;
  plan.header(f.header());
  plan.iteration(4);
  plan.sequential(true);
  for (std::uint32_t i = 0, n = f.count(12); i < n; ++i) {
    msg::RobotPlan p;
    p.robot_id(i + 1);
    p.requested(f.point());
    p.goal(f.point());
    for (std::uint32_t k = 0, w = f.count(5) - 1; k < w; ++k) p.waypoints().push_back(f.point());
    for (std::uint32_t k = 0, w = f.count(3) - 1; k < w; ++k) {
      p.sample_points().push_back(f.point());
      p.sample_arcs_mm().push_back(f.real());
    }
    p.loop_start(f.count(4));
    p.loop_length_mm(f.real());
    p.move_slot(i % 3);
    p.decision(static_cast<msg::PlanDecision>(i % 6));
    p.reason(f.text(200));
    p.path_length_mm(f.real());
    plan.plans().push_back(p);
  }
  out.emplace_back(&topics::kPlans, serialized(plan));
  msg::RobotStatus status;
  status.header(f.header());
  status.robot_id(12);
  status.iteration(9);
  status.state(msg::ROBOT_SAMPLING);
  status.walk_point(static_cast<std::uint16_t>(f.count(200)));
  status.position(f.point());
  status.heading_rad(f.real());
  status.distance_mm(f.real());
  status.total_distance_mm(f.real());
  status.backend(f.text(16));
  status.detail(f.text(256));
  out.emplace_back(&topics::kRobotStatus, serialized(status));
  msg::SwarmState state;
  state.header(f.header());
  state.iteration(31);
  state.variant(f.text(32));
  state.topology("ring");
  state.parameters_json(R"({"w":0.7})");
  state.gbest(f.point());
  state.gbest_dbm(f.real());
  state.stall_count(2);
  for (std::uint32_t i = 0, n = f.count(12); i < n; ++i) {
    msg::ParticleState p;
    p.robot_id(i + 1);
    p.alive(i % 2 == 0);
    p.lost_at_iteration(i);
    p.position(f.point());
    p.velocity(f.point());
    p.pbest(f.point());
    p.pbest_dbm(f.real());
    state.particles().push_back(p);
  }
  state.termination(msg::TERMINATION_STALLED);
  state.termination_detail(f.text(100));
  state.engine_state_json(f.text(3000));
  out.emplace_back(&topics::kSwarmState, serialized(state));
  msg::Belief belief;
  belief.header(f.header());
  belief.iteration(f.count(300));
  belief.variant(f.text(32));
  belief.estimate(f.point());
  belief.estimate_dbm(f.real());
  belief.gbest(f.point());
  belief.gbest_dbm(f.real());
  belief.samples(f.count(5000));
  for (std::uint32_t i = 0, n = f.count(12) - 1; i < n; ++i) {
    msg::ParticleBelief p;
    p.robot_id(i + 1);
    p.alive(i % 3 != 0);
    p.pbest(f.point());
    p.pbest_dbm(f.real());
    belief.particles().push_back(p);
  }
  belief.grid().origin(f.point());
  belief.grid().cell_x_mm(f.real());
  belief.grid().cell_y_mm(f.real());
  belief.grid().columns(f.count(9));
  belief.grid().rows(f.count(7));
  for (std::uint32_t i = 0, n = belief.grid().columns() * belief.grid().rows(); i < n; ++i) {
    belief.grid().mean_dbm().push_back(static_cast<float>(f.real()));
    belief.grid().sd_db().push_back(static_cast<float>(f.real()));
    belief.grid().weighed().push_back(static_cast<std::uint8_t>(f.count(2) - 1));
  }
  for (std::uint32_t i = 0, n = f.count(5) - 1; i < n; ++i) {
    msg::BeliefChoice c;
    c.robot_id(i + 1);
    c.goal(f.point());
    c.mean_dbm(f.real());
    c.sd_db(f.real());
    c.refining(i % 2 == 0);
    belief.choices().push_back(c);
  }
  out.emplace_back(&topics::kBelief, serialized(belief));
  ::foxglove::Grid grid;
  grid.timestamp().sec(f.count(2000000000));
  grid.timestamp().nsec(f.count(999999999));
  grid.frame_id(f.text(10));
  grid.pose().position().x(f.real());
  grid.pose().orientation().w(1.0);
  grid.column_count(f.count(9));
  grid.cell_size().x(f.real());
  grid.cell_size().y(f.real());
  grid.cell_stride(8);
  grid.row_stride(8 * grid.column_count());
  for (const char* name : {"mean_dbm", "sd_db"}) {
    ::foxglove::PackedElementField field;
    field.name(name);
    field.offset(f.count(8) - 1);
    field.type(::foxglove::FLOAT32);
    grid.fields().push_back(field);
  }
  for (std::uint32_t i = 0, n = f.count(200) - 1; i < n; ++i) {
    grid.data().push_back(static_cast<std::uint8_t>(f.count(256) - 1));
  }
  out.emplace_back(&topics::kBeliefGrid, serialized(grid));
  grid.fields().resize(1);
  grid.fields()[0].name("occupancy");
  grid.fields()[0].type(::foxglove::UINT8);
  grid.cell_stride(1);
  grid.row_stride(grid.column_count());
  out.emplace_back(&topics::kMap, serialized(grid));  // the floor map: one byte a cell
  msg::RunConfig config;
  config.header(f.header());
  config.seed(0xfedcba9876543210ULL);
  config.software_version("0.1.0");
  config.git_commit(f.text(40));
  config.host(f.text(20));
  config.config_json(f.text(5000));
  out.emplace_back(&topics::kRunConfig, serialized(config));
  msg::ServiceHealth health;
  health.header(f.header());
  health.service(f.text(30));
  health.backend("sim");
  health.pid(4242);
  health.host(f.text(10));
  health.level(msg::HEALTH_STOPPING);
  health.message(f.text(100));
  health.messages_in(1ULL << 40);
  health.messages_out(7);
  health.rejected(1);
  health.rate_hz(f.real());
  out.emplace_back(&topics::kHealth, serialized(health));
  msg::ClockTick tick;
  tick.header(f.header());
  tick.sim_time_ns(123456789012345LL);
  tick.time_scale(0.0);
  out.emplace_back(&topics::kClock, serialized(tick));
  msg::ReplayCommand command;
  command.header(f.header());
  command.command(msg::REPLAY_STEP_ITERATION);
  command.value(f.real());
  command.from(f.text(64));
  out.emplace_back(&topics::kReplayCommand, serialized(command));
  msg::ReplayStatus replay_status;
  replay_status.header(f.header());
  replay_status.recording(f.text(256));
  replay_status.paused(true);
  replay_status.finished(false);
  replay_status.rate(f.real());
  replay_status.time_base(f.text(16));
  replay_status.iteration(f.count(100));
  replay_status.iterations(f.count(100));
  replay_status.position(1ULL << 35);
  replay_status.messages(f.count(100000));
  replay_status.media_s(f.real());
  replay_status.length_s(f.real());
  out.emplace_back(&topics::kReplayStatus, serialized(replay_status));
  return out;
}

nlohmann::json dynamic_json(const swarm::dds::TopicSpec& spec,
                            const std::vector<std::uint8_t>& cdr) {
  namespace t = eprosima::fastrtps::types;
  auto type = swarm::dds::dynamic_type_for(spec.type_name);
  t::DynamicPubSubType support(type);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(cdr.size());
  t::DynamicData_ptr data(t::DynamicDataFactory::get_instance()->create_data(type));
  EXPECT_TRUE(support.deserialize(&payload, data.get())) << spec.name;
  return swarm::dds::to_json(data.get(), type);
}

TEST(CdrDecoder, GivesTheJsonOfDynamicReaderForEveryTopic) {
  Filler f;
  std::set<std::string> covered;
  for (int round = 0; round < 20; ++round) {
    for (const auto& [spec, cdr] : samples(f)) {
      swarm::dds::CdrDecoder decoder(*spec);
      EXPECT_EQ(decoder.to_json(cdr), dynamic_json(*spec, cdr)) << spec->name << " round " << round;
      covered.insert(spec->name);
    }
  }
  EXPECT_EQ(covered.size(), swarm::dds::all_topics().size());
}

TEST(CdrDecoder, BytesThatDoNotDecodeThrowNamingTheTopic) {
  Filler f;
  for (const auto& [spec, cdr] : samples(f)) {
    swarm::dds::CdrDecoder decoder(*spec);
    for (std::size_t cut : {std::size_t{0}, std::size_t{3}, std::size_t{5}, cdr.size() / 2}) {
      const std::vector<std::uint8_t> truncated(cdr.begin(), cdr.begin() + cut);
      try {
        decoder.to_json(truncated);
        ADD_FAILURE() << spec->name << " cut at " << cut << " decoded";
      } catch (const swarm::dds::DdsError& e) {
        EXPECT_NE(std::string(e.what()).find(spec->name), std::string::npos) << e.what();
      }
    }
  }
  swarm::dds::CdrDecoder plans(topics::kPlans);
  // A sequence claiming four billion elements is refused before anything is allocated.
  // Header stamp (8), empty run id (4 + 1, padded), iteration (4), sequential (1, padded), count.
  EXPECT_THROW(plans.to_json({0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1,    0,    0,    0,
                              0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0xff}),
               swarm::dds::DdsError);
}

TEST(RawReader, KeyedTopicWithAHundredInstancesMatchesAndDelivers) {
  Participant pub(options("raw-pub"));
  Participant sub(options("raw-sub"));
  std::mutex m;
  std::set<std::uint32_t> robots;
  std::vector<swarm::dds::RawSample> got;
  swarm::dds::CdrDecoder decoder(topics::kRssi);
  swarm::dds::RawReader reader(sub, topics::kRssi, [&](swarm::dds::RawSample&& s) {
    std::lock_guard<std::mutex> lock(m);
    got.push_back(std::move(s));
  });
  swarm::dds::Writer<msg::RssiSample> writer(pub, topics::kRssi);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(swarm::dds::wait_until([&] { return reader.matched() >= 1; }, 5s));
  for (std::uint32_t id = 1; id <= 100; ++id) {
    msg::RssiSample s;
    s.robot_id(id);
    s.rssi_dbm(-40.0 - id);
    s.header().run_id("raw");
    ASSERT_TRUE(writer.write(s));
  }
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got.size() >= 100;
      },
      10s));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(reader.received(), 100u);
  for (const auto& s : got) {
    EXPECT_EQ(s.topic, &topics::kRssi);
    EXPECT_GT(s.receive_stamp_ns, 0);
    EXPECT_GT(s.source_stamp_ns, 0);
    EXPECT_FALSE(s.writer_guid.empty());
    const auto j = decoder.to_json(s.cdr);
    const auto id = j["robot_id"].get<std::uint32_t>();
    robots.insert(id);
    EXPECT_DOUBLE_EQ(j["rssi_dbm"].get<double>(), -40.0 - id);
    EXPECT_EQ(j["header"]["run_id"], "raw");
  }
  EXPECT_EQ(robots.size(), 100u);
}

TEST(RawReader, SeesOverTheWireWhatDynamicReaderSees) {
  Participant pub(options("both-pub"));
  Participant raw_side(options("both-raw"));
  Participant dyn_side(options("both-dyn"));
  std::mutex m;
  std::vector<std::vector<std::uint8_t>> raw;
  std::vector<nlohmann::json> dynamic;
  swarm::dds::RawReader raw_reader(raw_side, topics::kPlans, [&](swarm::dds::RawSample&& s) {
    std::lock_guard<std::mutex> lock(m);
    raw.push_back(std::move(s.cdr));
  });
  swarm::dds::DynamicReader dyn_reader(dyn_side, topics::kPlans,
                                       [&](const swarm::dds::DynamicSample& s) {
                                         std::lock_guard<std::mutex> lock(m);
                                         dynamic.push_back(s.json);
                                       });
  swarm::dds::Writer<msg::IterationPlan> writer(pub, topics::kPlans);
  ASSERT_TRUE(writer.wait_for_readers(2, 5s));
  Filler f;
  constexpr int kSamples = 30;
  for (int i = 0; i < kSamples; ++i) {
    msg::IterationPlan plan;
    plan.iteration(static_cast<std::uint32_t>(i));
    plan.header(f.header());
    msg::RobotPlan p;
    p.robot_id(3);
    p.goal(f.point());
    p.waypoints().push_back(f.point());
    p.decision(msg::DECISION_DETOUR);
    p.reason(f.text(50));
    plan.plans().push_back(p);
    ASSERT_TRUE(writer.write(plan));
    // One at a time: DynamicReader converts in the listener and, slower than a burst, would lose
    // samples the writer's keep-last history overwrote (what the recorder used to do).
    ASSERT_TRUE(swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(m);
          return raw.size() > static_cast<std::size_t>(i) &&
                 dynamic.size() > static_cast<std::size_t>(i);
        },
        5s))
        << "sample " << i << ": raw " << raw.size() << ", dynamic " << dynamic.size();
  }
  std::lock_guard<std::mutex> lock(m);
  swarm::dds::CdrDecoder decoder(topics::kPlans);
  ASSERT_EQ(raw.size(), static_cast<std::size_t>(kSamples));
  ASSERT_EQ(dynamic.size(), static_cast<std::size_t>(kSamples));
  for (std::size_t i = 0; i < raw.size(); ++i) EXPECT_EQ(decoder.to_json(raw[i]), dynamic[i]) << i;
}

}  // namespace

// In-process DDS tests, isolated by a domain id derived from the process id (Fast DDS blackbox
// style), on the loopback profile.
#include <fastrtps/types/DynamicDataFactory.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>

#include "../support/test_domain.hpp"
#include "swarm/core/error.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/endpoints.hpp"

namespace {

using swarm::test::test_domain;

using namespace std::chrono_literals;
using swarm::dds::Participant;
using swarm::dds::ParticipantOptions;

ParticipantOptions options(const char* name) {
  ParticipantOptions o;
  o.domain_id = test_domain();
  o.name = name;
  return o;
}

swarm::msg::RobotPose make_pose(uint32_t id, double x, const char* source = "sim") {
  swarm::msg::RobotPose p;
  p.header().stamp_ns(123456789);
  p.header().run_id("test-run");
  p.robot_id(id);
  p.source_stamp_ns(42);
  p.frame_number(7);
  p.x_mm(x);
  p.y_mm(2000.0);
  p.heading_rad(0.5);
  p.quality(swarm::msg::POSE_STALE);
  p.source(source);
  return p;
}

TEST(TopicTable, FindsTopicsByFullAndShortName) {
  ASSERT_NE(swarm::dds::find_topic("poses"), nullptr);
  EXPECT_STREQ(swarm::dds::find_topic("poses")->name, "rt/swarm/poses");
  EXPECT_EQ(swarm::dds::find_topic("rt/swarm/plans"),
            &swarm::dds::topics::kPlans == nullptr ? nullptr : swarm::dds::find_topic("plans"));
  EXPECT_EQ(swarm::dds::find_topic("no-such-topic"), nullptr);
}

TEST(TypeNames, Ros2NamesMapToIdlNames) {
  EXPECT_EQ(swarm::dds::idl_type_name("swarm::msg::dds_::RobotPose_"), "swarm::msg::RobotPose");
  EXPECT_EQ(swarm::dds::idl_type_name("plain::Name"), "plain::Name");
}

TEST(TypeObjects, EveryTopicTypeHasADynamicType) {
  for (const auto& spec : swarm::dds::all_topics()) {
    auto type = swarm::dds::dynamic_type_for(spec.type_name);
    ASSERT_TRUE(type) << spec.type_name;
    EXPECT_EQ(type->get_name(), swarm::dds::idl_type_name(spec.type_name));
  }
}

TEST(Participant, MissingProfilesFileIsAnInputError) {
  ParticipantOptions o = options("bad");
  o.profiles_file = "/nonexistent/profiles.xml";
  EXPECT_THROW(Participant p(o), swarm::InputError);
}

TEST(Participant, UnknownProfileIsAnInputError) {
  ParticipantOptions o = options("bad-profile");
  o.profile = "no_such_profile";
  EXPECT_THROW(Participant p(o), swarm::InputError);
}

TEST(TypedEndpoints, ReaderReceivesWhatWriterWrites) {
  Participant pub(options("pub"));
  Participant sub(options("sub"));
  std::mutex m;
  std::vector<swarm::msg::RobotPose> got;
  swarm::dds::Reader<swarm::msg::RobotPose> reader(
      sub, swarm::dds::topics::kPoses,
      [&](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        got.push_back(p);
      });
  swarm::dds::Writer<swarm::msg::RobotPose> writer(pub, swarm::dds::topics::kPoses);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  for (uint32_t i = 1; i <= 5; ++i) ASSERT_TRUE(writer.write(make_pose(i, 100.0 * i)));
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got.size() >= 5;
      },
      5s));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(got[2].robot_id(), 3u);
  EXPECT_DOUBLE_EQ(got[2].x_mm(), 300.0);
  EXPECT_EQ(got[2].header().run_id(), "test-run");
}

// Fast DDS keeps 10 instances per endpoint by default: every keyed topic of a swarm of 100 robots
// must deliver the sample of every robot (the profile raises the limit), reliable and best effort.
TEST(TypedEndpoints, EveryRobotOfALargeSwarmIsDelivered) {
  Participant pub(options("pub-many"));
  Participant sub(options("sub-many"));
  {
    std::mutex m;
    std::set<uint32_t> robots;
    swarm::dds::Reader<swarm::msg::RssiSample> reader(
        sub, swarm::dds::topics::kRssi,
        [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
          std::lock_guard<std::mutex> lock(m);
          robots.insert(s.robot_id());
        });
    swarm::dds::Writer<swarm::msg::RssiSample> writer(pub, swarm::dds::topics::kRssi);
    ASSERT_TRUE(writer.wait_for_readers(1, 5s));
    ASSERT_TRUE(reader.wait_for_writers(1, 5s));
    for (uint32_t id = 1; id <= 100; ++id) {
      swarm::msg::RssiSample s;
      s.robot_id(id);
      s.rssi_dbm(-40.0);
      ASSERT_TRUE(writer.write(s)) << "robot " << id;
    }
    swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(m);
          return robots.size() == 100;
        },
        10s);
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(robots.size(), 100u) << "reliable keyed topic " << swarm::dds::topics::kRssi.name;
  }
  std::mutex m;
  std::set<uint32_t> robots;
  swarm::dds::Reader<swarm::msg::RobotPose> reader(
      sub, swarm::dds::topics::kPoses,
      [&](const swarm::msg::RobotPose& p, const eprosima::fastdds::dds::SampleInfo&) {
        std::lock_guard<std::mutex> lock(m);
        robots.insert(p.robot_id());
      });
  swarm::dds::Writer<swarm::msg::RobotPose> writer(pub, swarm::dds::topics::kPoses);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  ASSERT_TRUE(reader.wait_for_writers(1, 5s));
  // Best effort may drop a sample; robots are sent again until each was seen once (bounded).
  for (int round = 0; round < 50; ++round) {
    for (uint32_t id = 1; id <= 100; ++id) ASSERT_TRUE(writer.write(make_pose(id, 100.0)));
    if (swarm::dds::wait_until(
            [&] {
              std::lock_guard<std::mutex> lock(m);
              return robots.size() == 100;
            },
            200ms)) {
      break;
    }
  }
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(robots.size(), 100u) << "best-effort keyed topic " << swarm::dds::topics::kPoses.name;
}

TEST(Discovery, RemoteWriterIsListedWithTopicAndType) {
  Participant pub(options("pub"));
  Participant watcher(options("watcher"));
  swarm::dds::Writer<swarm::msg::SwarmState> writer(pub, swarm::dds::topics::kSwarmState);
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        for (const auto& e : watcher.discovered()) {
          if (e.is_writer && e.topic == "rt/swarm/swarm_state") return true;
        }
        return false;
      },
      5s));
  for (const auto& e : watcher.discovered()) {
    if (e.is_writer && e.topic == "rt/swarm/swarm_state") {
      EXPECT_EQ(e.type_name, "swarm::msg::dds_::SwarmState_");
    }
  }
}

TEST(DynamicEndpoints, DynamicReaderTurnsSamplesIntoJsonAndCdr) {
  Participant pub(options("pub"));
  Participant sub(options("sub"));
  std::mutex m;
  std::vector<swarm::dds::DynamicSample> got;
  swarm::dds::DynamicReader reader(sub, swarm::dds::topics::kPoses,
                                   [&](const swarm::dds::DynamicSample& s) {
                                     std::lock_guard<std::mutex> lock(m);
                                     got.push_back(s);
                                   });
  swarm::dds::Writer<swarm::msg::RobotPose> writer(pub, swarm::dds::topics::kPoses);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  // Best effort: both sides must have matched before a sample is sure to arrive.
  ASSERT_TRUE(swarm::dds::wait_until([&] { return reader.matched() >= 1; }, 5s));
  ASSERT_TRUE(writer.write(make_pose(4, 1234.5, "")));
  ASSERT_TRUE(writer.write(make_pose(5, 1234.5, "sim")));
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got.size() >= 2;
      },
      5s));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(got[0].json["source"], "");
  const auto& j = got[1].json;
  EXPECT_EQ(j["robot_id"], 5);
  EXPECT_DOUBLE_EQ(j["x_mm"].get<double>(), 1234.5);
  EXPECT_EQ(j["quality"], "POSE_STALE");
  EXPECT_EQ(j["header"]["run_id"], "test-run");
  EXPECT_EQ(j["header"]["stamp_ns"], 123456789);
  EXPECT_EQ(j["source"], "sim");
  EXPECT_FALSE(got[0].cdr.empty());
  EXPECT_GT(got[0].receive_stamp_ns, 0);
}

TEST(DynamicEndpoints, RecordedCdrWrittenBackArrivesAsTheSameTypedSample) {
  // Round trip: typed write -> dynamic read (CDR) -> dynamic write of those bytes -> typed read.
  Participant a(options("a"));
  Participant b(options("b"));
  std::vector<std::uint8_t> cdr;
  std::mutex m;
  {
    swarm::dds::DynamicReader reader(b, swarm::dds::topics::kRssi,
                                     [&](const swarm::dds::DynamicSample& s) {
                                       std::lock_guard<std::mutex> lock(m);
                                       cdr = s.cdr;
                                     });
    swarm::dds::Writer<swarm::msg::RssiSample> writer(a, swarm::dds::topics::kRssi);
    ASSERT_TRUE(writer.wait_for_readers(1, 5s));
    swarm::msg::RssiSample s;
    s.robot_id(9);
    s.iteration(3);
    s.rssi_dbm(-41.5);
    s.position().x_mm(10.0);
    writer.write(s);
    ASSERT_TRUE(swarm::dds::wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(m);
          return !cdr.empty();
        },
        5s));
  }
  Participant c(options("c"));
  Participant d(options("d"));
  std::atomic<int> seen{0};
  swarm::msg::RssiSample back;
  swarm::dds::Reader<swarm::msg::RssiSample> typed(
      d, swarm::dds::topics::kRssi,
      [&](const swarm::msg::RssiSample& s, const eprosima::fastdds::dds::SampleInfo&) {
        back = s;
        ++seen;
      });
  swarm::dds::DynamicWriter replay(c, swarm::dds::topics::kRssi);
  ASSERT_TRUE(swarm::dds::wait_until([&] { return replay.matched() >= 1; }, 5s));
  EXPECT_FALSE(replay.write_cdr({1, 2, 3}));  // garbage is refused, not sent
  ASSERT_TRUE(replay.write_cdr(cdr));
  ASSERT_TRUE(swarm::dds::wait_until([&] { return seen.load() >= 1; }, 5s));
  EXPECT_EQ(back.robot_id(), 9u);
  EXPECT_EQ(back.iteration(), 3u);
  EXPECT_DOUBLE_EQ(back.rssi_dbm(), -41.5);
  EXPECT_DOUBLE_EQ(back.position().x_mm(), 10.0);
}

}  // namespace

namespace {

TEST(DynamicJson, SequencesOfStructsAreArraysOfObjects) {
  swarm::msg::IterationTargets t;
  t.iteration(4);
  for (uint32_t id : {1u, 2u}) {
    swarm::msg::RobotTarget rt;
    rt.robot_id(id);
    rt.target().x_mm(100.0 * id);
    rt.target().y_mm(7.5);
    t.targets().push_back(rt);
  }
  // Serialize with the generated type, read back through the dynamic type: what the recorder does.
  swarm::msg::IterationTargetsPubSubType generated;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(generated.getSerializedSizeProvider(&t)());
  ASSERT_TRUE(generated.serialize(&t, &payload));
  auto type = swarm::dds::dynamic_type_for(swarm::dds::topics::kTargets.type_name);
  ASSERT_TRUE(type);
  eprosima::fastrtps::types::DynamicPubSubType dynamic(type);
  eprosima::fastrtps::types::DynamicData_ptr data(
      eprosima::fastrtps::types::DynamicDataFactory::get_instance()->create_data(type));
  ASSERT_TRUE(dynamic.deserialize(&payload, data.get()));
  const auto j = swarm::dds::to_json(data.get(), type);
  ASSERT_EQ(j["targets"].size(), 2u);
  EXPECT_EQ(j["targets"][1]["robot_id"], 2);
  EXPECT_DOUBLE_EQ(j["targets"][1]["target"]["x_mm"].get<double>(), 200.0);
  EXPECT_EQ(j["iteration"], 4);
}

}  // namespace

namespace {

swarm::msg::IterationPlan plan_with_waypoints(std::size_t n) {
  swarm::msg::IterationPlan plan;
  plan.iteration(static_cast<uint32_t>(n));
  swarm::msg::RobotPlan rp;
  rp.robot_id(1);
  for (std::size_t i = 0; i < n; ++i) {
    swarm::msg::Point2 p;
    p.x_mm(100.0 * static_cast<double>(i + 1));
    rp.waypoints().push_back(p);
  }
  plan.plans().push_back(rp);
  return plan;
}

eprosima::fastrtps::rtps::SerializedPayload_t serialized(swarm::msg::IterationPlan plan) {
  swarm::msg::IterationPlanPubSubType generated;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      generated.getSerializedSizeProvider(&plan)());
  EXPECT_TRUE(generated.serialize(&plan, &payload));
  return payload;
}

// A finding about Fast DDS 2.9, kept as a test so an upgrade that changes it is noticed: a
// sequence deserialized into a reused DynamicData keeps the elements beyond its new length (here 3
// waypoints after a plan with 2). DynamicReader therefore takes every sample into a fresh one.
TEST(DynamicJson, FastDdsKeepsStaleSequenceElementsInAReusedDynamicData) {
  auto type = swarm::dds::dynamic_type_for(swarm::dds::topics::kPlans.type_name);
  eprosima::fastrtps::types::DynamicPubSubType dynamic(type);
  eprosima::fastrtps::types::DynamicData_ptr data(
      eprosima::fastrtps::types::DynamicDataFactory::get_instance()->create_data(type));
  auto a = serialized(plan_with_waypoints(3));
  auto b = serialized(plan_with_waypoints(2));
  ASSERT_TRUE(dynamic.deserialize(&a, data.get()));
  ASSERT_TRUE(dynamic.deserialize(&b, data.get()));
  const auto j = swarm::dds::to_json(data.get(), type);
  EXPECT_EQ(j["plans"][0]["waypoints"].size(), 3u) << j.dump();
  // A fresh DynamicData reads the same bytes right.
  eprosima::fastrtps::types::DynamicData_ptr fresh(
      eprosima::fastrtps::types::DynamicDataFactory::get_instance()->create_data(type));
  ASSERT_TRUE(dynamic.deserialize(&b, fresh.get()));
  EXPECT_EQ(swarm::dds::to_json(fresh.get(), type)["plans"][0]["waypoints"].size(), 2u);
}

// Found by the Foxglove end-to-end test: DynamicReader reused one DynamicData for every sample of a
// batch (see the test above), so the second of two plans read in one batch gained the first's
// waypoints, in its JSON and in its CDR.
TEST(DynamicEndpoints, AShorterSequenceAfterALongerOneKeepsItsLength) {
  Participant pub(options("pub"));
  swarm::dds::Writer<swarm::msg::IterationPlan> writer(pub, swarm::dds::topics::kPlans);
  // Transient local: a reader created after both writes takes them from the history in one batch.
  ASSERT_TRUE(writer.write(plan_with_waypoints(3)));
  ASSERT_TRUE(writer.write(plan_with_waypoints(2)));
  Participant sub(options("sub"));
  std::mutex m;
  std::vector<swarm::dds::DynamicSample> got;
  swarm::dds::DynamicReader reader(sub, swarm::dds::topics::kPlans,
                                   [&](const swarm::dds::DynamicSample& s) {
                                     std::lock_guard<std::mutex> lock(m);
                                     got.push_back(s);
                                   });
  ASSERT_TRUE(swarm::dds::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got.size() >= 2;
      },
      5s));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(got[0].json["plans"][0]["waypoints"].size(), 3u);
  EXPECT_EQ(got[1].json["plans"][0]["waypoints"].size(), 2u);
  // The CDR handed out is the sample as written, byte for byte.
  auto second = plan_with_waypoints(2);
  swarm::msg::IterationPlanPubSubType generated;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      generated.getSerializedSizeProvider(&second)());
  ASSERT_TRUE(generated.serialize(&second, &payload));
  EXPECT_EQ(got[1].cdr, std::vector<std::uint8_t>(payload.data, payload.data + payload.length));
}

}  // namespace

// ArrivalBook: the planner's record of where the gateway said each robot stopped.
#include "swarm/planner/arrivals.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace swarm::planner {
namespace {

TEST(ArrivalBook, IterationIIsPlannedFromTheArrivalsOfIMinusOne) {
  ArrivalBook book;
  book.on_arrival("run", 1, 3, {100.0, 200.0});
  book.on_arrival("run", 2, 2, {300.0, 400.0});
  EXPECT_EQ(book.missing("run", 4, {1, 2, 3}), (std::vector<std::uint32_t>{2, 3}));
  EXPECT_TRUE(book.missing("run", 3, {1, 2}).empty());
  Positions p{{1, {0.0, 0.0}}, {5, {7.0, 7.0}}};
  EXPECT_EQ(book.apply("run", 4, p), 1);
  EXPECT_EQ(p.at(1), Eigen::Vector2d(100.0, 200.0));
  EXPECT_EQ(p.count(2),
            0u);  // its arrival is of iteration 2: it has moved since, the pose is newer
  EXPECT_EQ(p.at(5), Eigen::Vector2d(7.0, 7.0));  // no arrival: its pose stays
  EXPECT_EQ(book.apply("run", 3, p), 2);
  EXPECT_EQ(p.at(2), Eigen::Vector2d(300.0, 400.0));
}

TEST(ArrivalBook, ThePlacementNeedsNoArrival) {
  ArrivalBook book;
  EXPECT_TRUE(book.missing("run", 0, {1, 2}).empty());
  EXPECT_EQ(book.missing("run", 1, {1, 2}).size(), 2u);
}

TEST(ArrivalBook, AnOlderArrivalComingLateDoesNotReplaceANewerOne) {
  ArrivalBook book;
  book.on_arrival("run", 1, 5, {1.0, 1.0});
  book.on_arrival("run", 1, 4, {2.0, 2.0});
  Positions p;
  book.apply("run", 4, p);
  EXPECT_EQ(p.at(1), Eigen::Vector2d(1.0, 1.0));
  book.on_arrival("run", 1, 5, {3.0, 3.0});  // the same iteration again (a re-sent status)
  book.apply("run", 4, p);
  EXPECT_EQ(p.at(1), Eigen::Vector2d(3.0, 3.0));
}

TEST(ArrivalBook, ArrivalsOfAnotherRunAreNotUsed) {
  ArrivalBook book;
  book.on_arrival("old", 1, 5, {1.0, 1.0});
  Positions p;
  EXPECT_EQ(book.apply("new", 6, p), 0);
  EXPECT_EQ(book.missing("new", 6, {1}).size(), 1u);
  book.on_arrival("new", 1, 0, {2.0, 2.0});  // a new run starts afresh
  EXPECT_TRUE(book.missing("new", 1, {1}).empty());
  EXPECT_EQ(book.apply("old", 6, p), 0);
}

TEST(ArrivalBook, NonFinitePositionsAreDropped) {
  ArrivalBook book;
  book.on_arrival("run", 1, 2, {std::nan(""), 1.0});
  EXPECT_EQ(book.missing("run", 3, {1}).size(), 1u);
}

}  // namespace
}  // namespace swarm::planner

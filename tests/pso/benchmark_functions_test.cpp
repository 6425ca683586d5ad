// SPSO 2011 reaches known quality on two standard 2-D test functions (no v_max in effect: it is
// set to the width of the box, and the topology is adaptive random with K = 3, so this is Clerc's
// algorithm as published).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drive.hpp"

namespace swarm::pso {
namespace {

double sphere(const Eigen::Vector2d& p) { return p.squaredNorm(); }
double rastrigin(const Eigen::Vector2d& p) {
  const double two_pi = 2.0 * M_PI;
  return 20.0 + p.x() * p.x() - 10.0 * std::cos(two_pi * p.x()) + p.y() * p.y() -
         10.0 * std::cos(two_pi * p.y());
}

std::vector<double> finals(const testing::Cost& f, double half_width, Confinement conf, int runs,
                           Topology topology = Topology::kAdaptiveRandom) {
  Params p = Params::spso(Variant::kSpso2011, topology);
  p.v_max_mm = 2.0 * half_width;
  p.confinement = conf;
  p.stall_iterations = 200;
  p.max_iterations = 3000;
  std::vector<double> out;
  Engine e(p, Box{{-half_width, -half_width}, {half_width, half_width}}, 0);
  for (int r = 0; r < runs; ++r) {
    e.restart(run_seed(77, static_cast<std::uint64_t>(r)));
    testing::run_to_end(e, f);
    out.push_back(e.gbest_cost());
  }
  return out;
}

TEST(Spso2011, SphereConvergesToTheOptimum) {
  for (Confinement conf : {Confinement::kSpso, Confinement::kPaper}) {
    const auto best = finals(sphere, 100.0, conf, 30);
    EXPECT_LT(*std::max_element(best.begin(), best.end()), 1e-20);
  }
}

TEST(Spso2011, RastriginFindsTheGlobalBasinMostOfTheTime) {
  const auto best = finals(rastrigin, 5.12, Confinement::kSpso, 100);
  const auto solved = std::count_if(best.begin(), best.end(), [](double b) { return b < 1e-6; });
  // 2-D Rastrigin has 120 local minima in the box; SPSO 2011 as Clerc publishes it (12
  // particles, adaptive random topology with K = 3) solves nearly every run.
  EXPECT_GE(solved, 95) << "solved " << solved << " of 100";
  EXPECT_LT(*std::max_element(best.begin(), best.end()), 2.0);  // at worst a next-door minimum
}

}  // namespace
}  // namespace swarm::pso

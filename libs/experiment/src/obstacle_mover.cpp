#include "swarm/experiment/obstacle_mover.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "swarm/core/error.hpp"
#include "swarm/pso/floor_of.hpp"

namespace swarm::experiment {
namespace {

Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

}  // namespace

Eigen::Vector2d nearest_free_point(const planning::PlanningProblem& problem,
                                   const Eigen::Vector2d& p) {
  if (problem.point_is_free(p)) return p;
  // The expanded obstacles are buffered 0.5 mm beyond the clearance, so points on their
  // boundary (and the arena shrunk by the same margin) pass the exact test unless another
  // obstacle or the wall is in the way; those candidates are filtered out.
  const double margin = problem.clearance_mm() + 0.5;
  std::vector<Eigen::Vector2d> seeds{p};
  const auto& arena = problem.map().arena().vertices_mm;
  if (problem.map().arena_is_rectangle()) {
    Eigen::Vector2d lo = arena.front(), hi = arena.front();
    for (const auto& v : arena) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Eigen::Vector2d inside(std::clamp(p.x(), lo.x() + margin, hi.x() - margin),
                                 std::clamp(p.y(), lo.y() + margin, hi.y() - margin));
    if (problem.point_is_free(inside)) return inside;
    seeds.push_back(inside);
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_point = p;
  for (const auto& ring : problem.expanded_obstacle_rings()) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d& a = ring[i];
      const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
      for (const auto& s : seeds) {
        const Eigen::Vector2d c = closest_on_segment(s, a, b);
        const double d = (c - p).norm();
        if (d < best && problem.point_is_free(c)) {
          best = d;
          best_point = c;
        }
      }
    }
  }
  if (std::isfinite(best)) return best_point;
  // Squeezed between obstacles and walls: search rings of growing radius around p.
  constexpr int kDirections = 64;
  constexpr double kStepMm = 10.0;
  Eigen::Vector2d lo = arena.front(), hi = arena.front();
  for (const auto& v : arena) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double reach = (hi - lo).norm() + (p - lo).norm();
  for (double r = kStepMm; r <= reach; r += kStepMm) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2.0 * M_PI * k / kDirections;
      const Eigen::Vector2d c = p + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (problem.point_is_free(c)) return c;
    }
  }
  return p;  // no free space at all: PlanningProblem's construction rules this out
}

ObstacleMover::ObstacleMover(std::shared_ptr<const planning::PlanningProblem> problem,
                             double rssi_resolution_db)
    : problem_(std::move(problem)), resolution_db_(rssi_resolution_db) {
  if (!problem_) throw std::invalid_argument("ObstacleMover: no planning problem");
  if (problem_->options().collision_avoidance) {
    throw_input_error(problem_->map().source(), "collision_avoidance",
                      "the experiment runner simulates point robots as the paper does: must be "
                      "false",
                      "true");
  }
  sampler_ = [this](const Eigen::Vector2d& p) {
    const double v = field_->rssi_dbm(p);
    const double q = resolution_db_;
    return q > 0.0 ? std::round(v / q) * q : v;
  };
}

void ObstacleMover::place(std::vector<Eigen::Vector2d>& initial) {
  for (auto& p : initial) {
    if (problem_->point_is_free(p)) continue;
    p = nearest_free_point(*problem_, p);
    ++relocated_;
  }
}

void ObstacleMover::begin_run(std::uint64_t seed, const std::vector<Eigen::Vector2d>& initial) {
  rng_.seed(seed);
  from_.resize(initial.size());
  targets_.resize(initial.size());
}

void ObstacleMover::move(const MoveRequest& request, const field::Field& field, MoveOutcome& out) {
  const auto& from = *request.from;
  const auto& targets = *request.targets;
  const std::size_t n = from.size();
  from_.assign(from.begin(), from.end());
  targets_.resize(n);
  // The whole swarm is planned at once (the paper's iteration); robots that do not move now
  // (lost ones) are asked to stay where they are.
  for (std::size_t k = 0; k < n; ++k) {
    targets_[k] = request.active.test(static_cast<int>(k)) ? targets[k] : from[k];
  }
  field_ = &field;
  try {
    plan_ = planning::plan_iteration(*problem_, from_, targets_, sampler_, rng_);
  } catch (const std::exception&) {
    // Loops never throw: hold everyone for this iteration and count it (tests assert zero).
    ++failures_;
    plan_ = planning::SwarmMoves{};
    request.active.for_each([&](int k) {
      out.executed[k] = from[k];
      out.distance_mm[k] = 0.0;
    });
    return;
  }
  request.active.for_each([&](int k) {
    const planning::RobotMove& rp = plan_.robots[static_cast<std::size_t>(k)];
    out.executed[k] = rp.final_target_mm;
    out.distance_mm[k] = rp.driven_mm;
    // The robot's reading at its end point is the runner's one sample of this iteration; every
    // other boundary reading is extra.
    const int boundary = static_cast<int>(rp.boundary_samples.size());
    out.extra_samples += rp.final_value_dbm ? boundary - 1 : boundary;
    if (out.record_waypoints) out.waypoints[k] = rp.waypoints_mm;
  });
}

MoverFactory obstacle_movers(std::shared_ptr<const planning::PlanningProblem> problem,
                             double rssi_resolution_db) {
  return [problem, rssi_resolution_db] {
    return std::make_unique<ObstacleMover>(problem, rssi_resolution_db);
  };
}

Mover::Floor ObstacleMover::floor() const {
  if (!problem_->map().floor()) return {};
  return pso::floor_of(problem_);
}

}  // namespace swarm::experiment

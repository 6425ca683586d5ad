#include "swarm/optimizer/belief.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "point.hpp"

namespace swarm::optimizer {
namespace {

using detail::point;

/// The model's grid is x-major (node g = i * ny + j, i along x); the belief's is y-major, every
/// stride-th node, so a large arena stays a coarse grid.
void fill_grid(const pso::Engine& engine, swarm::msg::BeliefGrid& grid) {
  const pso::GpModel& model = engine.surrogate_model();
  const pso::SurrogatePlanner& planner = engine.surrogate();
  const int nodes = model.grid_size();
  if (nodes < 4) return;
  // Nodes with the same x come first: count them to find ny.
  int ny = 1;
  while (ny < nodes && model.grid_point(ny).x() == model.grid_point(0).x()) ++ny;
  const int nx = nodes / ny;
  if (nx < 2 || ny < 2 || nx * ny != nodes) return;
  const int stride = std::max(1, (std::max(nx, ny) + kBeliefGridMaxSide - 1) / kBeliefGridMaxSide);
  const int columns = (nx - 1) / stride + 1;
  const int rows = (ny - 1) / stride + 1;
  grid.origin(point(model.grid_point(0)));
  grid.cell_x_mm((model.grid_point(ny).x() - model.grid_point(0).x()) * stride);
  grid.cell_y_mm((model.grid_point(1).y() - model.grid_point(0).y()) * stride);
  grid.columns(static_cast<std::uint32_t>(columns));
  grid.rows(static_cast<std::uint32_t>(rows));
  const auto cells = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  grid.mean_dbm().reserve(cells);
  grid.sd_db().reserve(cells);
  grid.weighed().reserve(cells);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const int g = c * stride * ny + r * stride;
      grid.mean_dbm().push_back(static_cast<float>(model.grid_mean(g)));
      grid.sd_db().push_back(static_cast<float>(std::sqrt(std::max(model.grid_var(g), 0.0))));
      grid.weighed().push_back(planner.weighed(g) ? 1 : 0);
    }
  }
}

/// The model's variance at p: exact (O(n^2) in the samples) while that is cheap, else the nearest
/// grid node's (kept current by the model), so a large swarm's belief stays cheap to build.
double variance_at(const pso::GpModel& model, const Eigen::Vector2d& p) {
  constexpr int kExactUpTo = 512;
  if (model.size() <= kExactUpTo) return model.var_at(p);
  int nearest = 0;
  for (int g = 1; g < model.grid_size(); ++g) {
    if ((model.grid_point(g) - p).squaredNorm() < (model.grid_point(nearest) - p).squaredNorm()) {
      nearest = g;
    }
  }
  return model.grid_var(nearest);
}

void fill_choices(const pso::Engine& engine, const std::vector<std::uint32_t>& robot_ids,
                  swarm::msg::Belief& b) {
  const auto& choices = engine.surrogate().choices();
  const pso::GpModel& model = engine.surrogate_model();
  for (std::size_t k = 0; k < choices.size() && k < robot_ids.size(); ++k) {
    if (!choices[k].chosen || !engine.live(static_cast<int>(k))) continue;
    swarm::msg::BeliefChoice c;
    c.robot_id(robot_ids[k]);
    c.goal(point(choices[k].goal));
    c.mean_dbm(model.mean_at(choices[k].goal));
    c.sd_db(std::sqrt(std::max(variance_at(model, choices[k].goal), 0.0)));
    c.refining(choices[k].refining);
    b.choices().push_back(c);
  }
}

/// Little-endian bytes of a float, whatever the host's order.
void append_le(std::vector<std::uint8_t>& out, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}

::foxglove::PackedElementField float_field(const char* name, std::uint32_t offset) {
  ::foxglove::PackedElementField f;
  f.name(name);
  f.offset(offset);
  f.type(::foxglove::FLOAT32);
  return f;
}

}  // namespace

swarm::msg::Belief make_belief(const pso::Engine& engine,
                               const std::vector<std::uint32_t>& robot_ids,
                               const std::string& run_id, std::int64_t stamp_ns) {
  swarm::msg::Belief b;
  b.header().stamp_ns(stamp_ns);
  b.header().run_id(run_id);
  b.iteration(static_cast<std::uint32_t>(std::max(engine.completed_iterations(), 0)));
  b.variant(std::string(pso::to_string(engine.params().variant)));
  b.gbest(point(engine.gbest_position()));
  b.gbest_dbm(-engine.gbest_cost());
  for (int k = 0; k < engine.size() && k < static_cast<int>(robot_ids.size()); ++k) {
    swarm::msg::ParticleBelief p;
    p.robot_id(robot_ids[static_cast<std::size_t>(k)]);
    p.alive(engine.live(k));
    p.pbest(point(engine.pbest_position(k)));
    p.pbest_dbm(-engine.pbest_cost(k));
    b.particles().push_back(p);
  }
  const bool surrogate = engine.params().variant == pso::Variant::kSurrogate;
  if (!surrogate || engine.surrogate_model().size() == 0) {
    b.estimate(point(engine.gbest_position()));
    b.estimate_dbm(-engine.gbest_cost());
    b.samples(0);
    if (!surrogate) return b;
  } else {
    const Eigen::Vector2d estimate = engine.source_estimate();
    b.estimate(point(estimate));
    b.estimate_dbm(engine.surrogate_model().mean_at(estimate));
    b.samples(static_cast<std::uint32_t>(engine.surrogate_model().size()));
  }
  fill_grid(engine, b.grid());
  fill_choices(engine, robot_ids, b);
  return b;
}

std::optional<::foxglove::Grid> belief_grid(const swarm::msg::Belief& belief) {
  const auto& g = belief.grid();
  const std::size_t cells = static_cast<std::size_t>(g.columns()) * g.rows();
  if (cells == 0 || g.mean_dbm().size() != cells || g.sd_db().size() != cells) return std::nullopt;
  ::foxglove::Grid grid;
  const std::int64_t stamp = std::max<std::int64_t>(belief.header().stamp_ns(), 0);
  grid.timestamp().sec(static_cast<std::uint32_t>(stamp / 1'000'000'000));
  grid.timestamp().nsec(static_cast<std::uint32_t>(stamp % 1'000'000'000));
  grid.frame_id("arena");
  // Cells are centred on the model's nodes: the grid's corner is half a cell below the first.
  grid.pose().position().x((g.origin().x_mm() - g.cell_x_mm() / 2) / 1000.0);
  grid.pose().position().y((g.origin().y_mm() - g.cell_y_mm() / 2) / 1000.0);
  grid.pose().orientation().w(1.0);
  grid.column_count(g.columns());
  grid.cell_size().x(g.cell_x_mm() / 1000.0);
  grid.cell_size().y(g.cell_y_mm() / 1000.0);
  grid.cell_stride(8);
  grid.row_stride(8 * g.columns());
  grid.fields().push_back(float_field("mean_dbm", 0));
  grid.fields().push_back(float_field("sd_db", 4));
  grid.data().reserve(cells * 8);
  for (std::size_t i = 0; i < cells; ++i) {
    append_le(grid.data(), g.mean_dbm()[i]);
    append_le(grid.data(), g.sd_db()[i]);
  }
  return grid;
}

}  // namespace swarm::optimizer

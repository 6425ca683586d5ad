#include "swarm/pso/surrogate.hpp"

#include <cmath>
#include <limits>

#include "swarm/pso/update.hpp"

namespace swarm::pso {

void SurrogatePlanner::reset(const Params& params, const Box& box) {
  params_ = params;
  box_ = box;
  GpSettings s;
  s.length_min_mm = params.length_scale_min;
  s.length_max_mm = params.length_scale_max;
  s.noise_min_db = params.noise_min;
  s.grid_step_mm = params.grid_step;
  model_.reset(box, s);
}

double SurrogatePlanner::score(const Candidate& c, const Eigen::Vector2d& from, double best) const {
  double upside;
  if (params_.acquisition == Acquisition::ucb) {
    upside = c.mean + params_.kappa * c.sd - best;
  } else {
    const double sd = std::max(c.sd, 1e-9);
    const double z = (c.mean - best) / sd;
    const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
    upside = sd * (z * cdf + pdf);
  }
  if (upside > 0.0 && params_.spread > 0.0) {
    const double r = params_.spread * model_.hyper().length_mm;
    const double inv = 1.0 / (2.0 * r * r);
    for (const auto& t : chosen_) upside *= 1.0 - std::exp(-(c.p - t).squaredNorm() * inv);
  }
  const double metres = (c.p - from).norm() / 1000.0;
  if (params_.acquisition == Acquisition::ucb) return upside - params_.distance_cost * metres;
  return upside / (1.0 + metres);
}

void SurrogatePlanner::plan(const std::vector<Eigen::Vector2d>& x, Mask lost, double best_cost,
                            std::vector<Eigen::Vector2d>& targets) {
  const double best = -best_cost;
  candidates_.clear();
  for (int g = 0; g < model_.grid_size(); ++g) {
    candidates_.push_back(
        {model_.grid_point(g), model_.grid_mean(g), std::sqrt(model_.grid_var(g))});
  }
  const Eigen::Vector2d top = model_.mean_argmax();
  candidates_.push_back({top, model_.mean_at(top), std::sqrt(model_.var_at(top))});
  chosen_.clear();
  const int n = static_cast<int>(x.size());
  for (int k = 0; k < n; ++k) {
    if (lost >> k & 1u) continue;
    // Staying put is a candidate too: a robot with nothing worth driving to waits.
    // (Its sd is taken as the noise's: the robot has sampled there, and var_at() costs O(n^2).)
    const Candidate here{x[k], model_.mean_at(x[k]), std::sqrt(model_.hyper().noise_var)};
    const Candidate* pick = &here;
    double pick_score = score(here, x[k], best);
    for (const auto& c : candidates_) {
      const double s = score(c, x[k], best);
      if (s > pick_score) {
        pick_score = s;
        pick = &c;
      }
    }
    chosen_.push_back(pick->p);
    const Eigen::Vector2d step = limit_speed(Eigen::Vector2d(pick->p - x[k]), params_.v_max_mm);
    targets[k] = (x[k] + step).cwiseMax(box_.lo).cwiseMin(box_.hi);
  }
}

}  // namespace swarm::pso

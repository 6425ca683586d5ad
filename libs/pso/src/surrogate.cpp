#include "swarm/pso/surrogate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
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
  patches_.assign(4, FinePatch{});
  use_clock_ = 0;
  nearest_sample_sq_.clear();
  nearest_known_ = 0;
  grid_reachable_.clear();
}

void SurrogatePlanner::set_floor(Floor floor) {
  floor_ = std::move(floor);
  grid_reachable_.clear();
  for (auto& patch : patches_) patch.generation = -1;  // their points' reachability is stale
}

void SurrogatePlanner::update_nearest_samples() {
  const auto& xs = model_.sample_positions();
  nearest_sample_sq_.resize(static_cast<std::size_t>(model_.grid_size()),
                            std::numeric_limits<double>::infinity());
  for (; nearest_known_ < model_.size(); ++nearest_known_) {
    const Eigen::Vector2d& s = xs[static_cast<std::size_t>(nearest_known_)];
    for (int g = 0; g < model_.grid_size(); ++g) {
      double& d = nearest_sample_sq_[static_cast<std::size_t>(g)];
      d = std::min(d, (model_.grid_point(g) - s).squaredNorm());
    }
  }
}

void SurrogatePlanner::add(const std::vector<Eigen::Vector2d>& x, const std::vector<double>& cost,
                           const Mask& reported) {
  batch_x_.clear();
  batch_rssi_.clear();
  reported.for_each([&](int k) {
    batch_x_.push_back(x[static_cast<std::size_t>(k)]);
    batch_rssi_.push_back(-cost[static_cast<std::size_t>(k)]);
  });
  model_.add(batch_x_.data(), batch_rssi_.data(), static_cast<int>(batch_x_.size()));
}

bool SurrogatePlanner::covered(std::size_t g) const {
  if (floor_.distances) return sample_way_mm_[g] <= params_.cover_radius;
  return nearest_sample_sq_[g] <= params_.cover_radius * params_.cover_radius;
}

double SurrogatePlanner::score(const Candidate& c, double metres, double best) const {
  double upside;
  if (params_.acquisition == Acquisition::kUcb) {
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
  if (params_.acquisition == Acquisition::kUcb) return upside - params_.distance_cost * metres;
  return upside / (1.0 + metres);
}

namespace {
// The fine grid: 7 x 7 points, 100 mm apart, around the refined reading.
constexpr int kFineHalf = 3;
constexpr double kFineStep = 100.0;
// The compass search: its two step lengths; a point counts as sampled with a sample (or a target
// of this iteration) within kPatternVisited steps of it; UCB's pick counts as a sampled spot
// within kVisitedMm.
constexpr double kPatternStep[2] = {100.0, 50.0};
constexpr double kPatternVisited = 0.34;
constexpr double kVisitedMm = 30.0;
}  // namespace

const SurrogatePlanner::FinePatch& SurrogatePlanner::fine_patch(const Eigen::Vector2d& seed) {
  FinePatch* patch = nullptr;
  for (auto& p : patches_) {
    if (p.generation == model_.generation() && p.seed == seed) patch = &p;
  }
  if (patch == nullptr) {
    patch = &*std::min_element(
        patches_.begin(), patches_.end(),
        [](const FinePatch& a, const FinePatch& b) { return a.last_used < b.last_used; });
    patch->seed = seed;
    patch->generation = model_.generation();
    patch->samples = 0;
    patch->points.clear();
    for (int i = -kFineHalf; i <= kFineHalf; ++i) {
      for (int j = -kFineHalf; j <= kFineHalf; ++j) {
        patch->points.push_back((seed + Eigen::Vector2d(i * kFineStep, j * kFineStep))
                                    .cwiseMax(box_.lo)
                                    .cwiseMin(box_.hi));
      }
    }
    static const Eigen::Vector2d kDirections[8] = {{1, 0},
                                                   {-1, 0},
                                                   {0, 1},
                                                   {0, -1},
                                                   {M_SQRT1_2, M_SQRT1_2},
                                                   {-M_SQRT1_2, M_SQRT1_2},
                                                   {M_SQRT1_2, -M_SQRT1_2},
                                                   {-M_SQRT1_2, -M_SQRT1_2}};
    for (double step : kPatternStep) {  // the compass search's points, the last 16
      for (const auto& d : kDirections) {
        patch->points.push_back((seed + step * d).cwiseMax(box_.lo).cwiseMin(box_.hi));
      }
    }
    // Emptied, not freed: each point's row keeps its room (kReservedSamples), so a new patch, or
    // the samples passing a power of two, costs no reallocation (at 1024 samples the 324 rows'
    // regrowth made one iteration 4 times as long).
    patch->reachable.resize(patch->points.size());
    for (std::size_t c = 0; c < patch->points.size(); ++c) {
      patch->reachable[c] = can_reach(patch->points[c]) ? 1 : 0;
    }
    patch->kernels.resize(patch->points.size());
    for (auto& row : patch->kernels) {
      row.clear();
      row.reserve(GpModel::kReservedSamples);
    }
  }
  patch->last_used = ++use_clock_;
  const auto& xs = model_.sample_positions();
  for (std::size_t c = 0; c < patch->points.size(); ++c) {
    for (int j = patch->samples; j < model_.size(); ++j) {
      patch->kernels[c].push_back(model_.kernel(patch->points[c], xs[j]));
    }
  }
  patch->samples = model_.size();
  return *patch;
}

bool SurrogatePlanner::local_step(const Eigen::Vector2d& best_pos, Eigen::Vector2d& out) {
  // UCB on the fine grid around the best reading: the candidate grid is too coarse for the
  // strongest spot of a measured floor (it can be a 0.02 m^2 patch). The mean is the model's;
  // the sd comes from the kLocal samples nearest the best reading only (an upper bound of the
  // full posterior's, at O(kLocal^2) per point instead of O(n^2)).
  constexpr int kLocal = 24;
  const auto& xs = model_.sample_positions();
  const int n = model_.size();
  if (n == 0) return false;
  std::vector<int> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[i] = i;
  const int m = std::min(n, kLocal);
  std::partial_sort(idx.begin(), idx.begin() + m, idx.end(), [&](int a, int b) {
    const double da = (xs[a] - best_pos).squaredNorm(), db = (xs[b] - best_pos).squaredNorm();
    return da < db || (da == db && a < b);
  });
  Eigen::MatrixXd k(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < a; ++b) k(a, b) = k(b, a) = model_.kernel(xs[idx[a]], xs[idx[b]]);
    k(a, a) = model_.kernel(xs[idx[a]], xs[idx[a]]) + model_.hyper().noise_var;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  const Eigen::MatrixXd l = llt.matrixL();
  const FinePatch& patch = fine_patch(best_pos);
  Eigen::VectorXd ks(m);
  kernel_rows_.clear();
  for (const auto& kernels : patch.kernels) kernel_rows_.push_back(kernels.data());
  means_.resize(kernel_rows_.size());
  model_.means_from_kernels(kernel_rows_.data(), static_cast<int>(kernel_rows_.size()),
                            means_.data());
  double best_score = -std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < patch.points.size(); ++p) {
    if (!patch.reachable[p]) continue;
    const Eigen::Vector2d& c = patch.points[p];
    const std::vector<double>& kernels = patch.kernels[p];  // kernel(c, sample j), cached
    for (int a = 0; a < m; ++a) ks[a] = kernels[static_cast<std::size_t>(idx[a])];
    const Eigen::VectorXd v = l.triangularView<Eigen::Lower>().solve(ks);
    const double var = std::max(model_.hyper().signal_var - v.squaredNorm(), 0.0);
    const double score = means_[p] + params_.kappa * std::sqrt(var);
    if (score > best_score) {
      best_score = score;
      out = c;
    }
  }
  return best_score > -std::numeric_limits<double>::infinity();  // false: no point reachable
}

SurrogatePlanner::ModelBest SurrogatePlanner::model_best() const {
  const int i = model_.best_sample();
  if (i < 0) return {};
  return {model_.sample_positions()[static_cast<std::size_t>(i)], model_.sample_mean(i)};
}

std::vector<Eigen::Vector2d> SurrogatePlanner::refine_seeds(const Eigen::Vector2d& best_pos,
                                                            int count) const {
  // The best reading, then, while fewer than `count`, the best reading over kRegionMm from every
  // seed so far.
  constexpr double kRegionMm = 500.0;
  std::vector<Eigen::Vector2d> seeds{best_pos};
  const auto& xs = model_.sample_positions();
  const auto& ys = model_.sample_values();
  while (static_cast<int>(seeds.size()) < count) {
    int next = -1;
    for (int i = 0; i < model_.size(); ++i) {
      bool far = true;
      for (const auto& s : seeds) far = far && (xs[i] - s).squaredNorm() > kRegionMm * kRegionMm;
      if (far && (next < 0 || ys[i] > ys[next])) next = i;
    }
    if (next < 0) break;
    seeds.push_back(xs[next]);
  }
  return seeds;
}

bool SurrogatePlanner::sampled_near(const Eigen::Vector2d& p, double radius,
                                    bool or_targeted) const {
  const double r2 = radius * radius;
  for (const auto& x : model_.sample_positions()) {
    if ((x - p).squaredNorm() < r2) return true;
  }
  if (!or_targeted) return false;
  for (const auto& t : chosen_) {
    if ((t - p).squaredNorm() < r2) return true;
  }
  return false;
}

bool SurrogatePlanner::refine(const Eigen::Vector2d& seed, Eigen::Vector2d& out) {
  if (!local_step(seed, out)) return false;
  // The model is smoother than the strongest spot of a measured floor (a stripe 100 mm wide on
  // flat-ble-a1): once UCB only offers a spot already sampled, a compass search on the readings
  // takes over: the unsampled one of the 8 neighbours kPatternStep[0] away with the best model
  // mean, else kPatternStep[1] away. A new best reading moves the seed and starts it again.
  // Once all 16 are sampled the spot is done: the robot explores instead (false) rather than
  // drive back to a spot it has measured.
  if (!sampled_near(out, kVisitedMm, false)) return true;
  const FinePatch& patch = fine_patch(seed);
  for (int s = 0; s < 2; ++s) {
    double best = -std::numeric_limits<double>::infinity();
    for (int d = 0; d < 8; ++d) {
      const std::size_t p = patch.points.size() - 16 + static_cast<std::size_t>(8 * s + d);
      const Eigen::Vector2d& c = patch.points[p];
      if (!patch.reachable[p] || sampled_near(c, kPatternVisited * kPatternStep[s], true)) continue;
      const double m = model_.mean_from_kernels(patch.kernels[p].data());
      if (m > best) {
        best = m;
        out = c;
      }
    }
    if (best > -std::numeric_limits<double>::infinity()) return true;
  }
  return false;
}

void SurrogatePlanner::plan(const std::vector<Eigen::Vector2d>& x, const Mask& lost,
                            double best_cost, const Eigen::Vector2d& best_pos,
                            std::vector<Eigen::Vector2d>& targets) {
  const double best = -best_cost;
  candidates_.clear();
  for (int g = 0; g < model_.grid_size(); ++g) {
    candidates_.push_back(
        {model_.grid_point(g), model_.grid_mean(g), std::sqrt(model_.grid_var(g))});
  }
  if (static_cast<int>(grid_reachable_.size()) != model_.grid_size()) {
    grid_reachable_.resize(static_cast<std::size_t>(model_.grid_size()));
    grid_points_.clear();
    for (int g = 0; g < model_.grid_size(); ++g) {
      grid_reachable_[static_cast<std::size_t>(g)] = can_reach(model_.grid_point(g)) ? 1 : 0;
      grid_points_.push_back(model_.grid_point(g));
    }
  }
  if (floor_.distances) sample_way_mm_ = floor_.distances(model_.sample_positions(), grid_points_);
  chosen_.clear();
  choices_.assign(x.size(), Choice{});
  planned_best_ = best;
  update_nearest_samples();
  const int n = static_cast<int>(x.size());
  // The best reading and the best of other regions (more than 0.5 m away; two with 5 robots or
  // more, else one) are each refined by the live robot nearest them (refine()); the others
  // explore. Several regions of a measured floor come within a few tenths of a dB of each other.
  Mask busy = lost;
  for (const Eigen::Vector2d& seed : refine_seeds(best_pos, n >= 5 ? 3 : 2)) {
    Eigen::Vector2d local;
    int nearest = -1;
    for (int k = 0; k < n; ++k) {
      if (!busy.test(k) &&
          (nearest < 0 || (x[k] - seed).squaredNorm() < (x[nearest] - seed).squaredNorm())) {
        nearest = k;
      }
    }
    if (nearest < 0) break;
    if (!refine(seed, local)) continue;  // nothing left to refine there: the robot explores
    busy.set(nearest);
    chosen_.push_back(local);
    choices_[static_cast<std::size_t>(nearest)] = {true, true, local};
    targets[nearest] = head_for(x[nearest], local);
  }
  for (int k = 0; k < n; ++k) {
    if (busy.test(k)) continue;
    // Staying put is a candidate too: a robot with nothing worth driving to waits.
    // (Its sd is taken as the noise's: the robot has sampled there, and var_at() costs O(n^2).)
    const Candidate here{x[k], model_.mean_at(x[k]), std::sqrt(model_.hyper().noise_var)};
    const Candidate* pick = &here;
    double pick_score = score(here, 0.0, best);
    // How far each candidate is: along the floor when it has distances (a robot whose spot the
    // floor does not know, reachable from nothing, falls back to straight lines).
    bool along_floor = false;
    if (floor_.distances) {
      way_mm_ = floor_.distances({x[k]}, grid_points_);
      along_floor = std::any_of(way_mm_.begin(), way_mm_.end(), [](double d) {
        return d < std::numeric_limits<double>::infinity();
      });
    }
    for (std::size_t g = 0; g < candidates_.size(); ++g) {
      if (!grid_reachable_[g]) continue;
      const Candidate& c = candidates_[g];
      // Only where the model's mean is within explore_within of the best reading, or where no
      // sample lies within cover_radius. With a constant prior mean, every unsampled corner has
      // a large sd, and UCB sent the explorers there rather than to the gaps between the strong
      // readings, where a measured floor hides its strongest spot; but a swarm that found only
      // a weak local maximum must still go and look where nobody has measured
      // (docs/experiments.md).
      if (c.mean < best - params_.explore_within && covered(g)) continue;
      const double metres = (along_floor ? way_mm_[g] : (c.p - x[k]).norm()) / 1000.0;
      if (!(metres < std::numeric_limits<double>::infinity())) continue;  // walled off
      const double s = score(c, metres, best);
      if (s > pick_score) {
        pick_score = s;
        pick = &c;
      }
    }
    chosen_.push_back(pick->p);
    choices_[static_cast<std::size_t>(k)] = {true, false, pick->p};
    targets[k] = head_for(x[k], pick->p);
  }
}

bool SurrogatePlanner::weighed(int g) const {
  // The rule of plan()'s candidate loop, on the means and sample distances that plan() used.
  if (g < 0 || static_cast<std::size_t>(g) >= candidates_.size() ||
      static_cast<std::size_t>(g) >= nearest_sample_sq_.size()) {
    return false;
  }
  const auto i = static_cast<std::size_t>(g);
  return !(candidates_[i].mean < planned_best_ - params_.explore_within && covered(i));
}

Eigen::Vector2d SurrogatePlanner::head_for(const Eigen::Vector2d& from,
                                           const Eigen::Vector2d& goal) const {
  // Constraint 2 (at most v_max per iteration); the goal is in the box, so is every step to it
  // (Constraint 1), the clamp only guards against a robot that ended outside.
  if (floor_.stepper)
    return floor_.stepper(from, goal, params_.v_max_mm).cwiseMax(box_.lo).cwiseMin(box_.hi);
  const Eigen::Vector2d step = limit_speed(Eigen::Vector2d(goal - from), params_.v_max_mm);
  return (from + step).cwiseMax(box_.lo).cwiseMin(box_.hi);
}

}  // namespace swarm::pso

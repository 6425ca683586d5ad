#include "swarm/pso/engine.hpp"

#include <limits>

#include "swarm/pso/update.hpp"

namespace swarm::pso {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::kRunning:
      return "running";
    case StopReason::kStalled:
      return "stalled";
    case StopReason::kIterationCap:
      return "iteration_cap";
    case StopReason::kNoParticles:
      return "no_particles";
  }
  return "?";
}

std::string_view to_string(TellStatus s) {
  switch (s) {
    case TellStatus::kAccepted:
      return "accepted";
    case TellStatus::kUnknownParticle:
      return "unknown particle";
    case TellStatus::kParticleLost:
      return "particle lost";
    case TellStatus::kAlreadyReported:
      return "already reported in this iteration";
    case TellStatus::kNotFinite:
      return "position or cost not finite";
    case TellStatus::kRunFinished:
      return "run finished";
  }
  return "?";
}

Engine::Engine(const Params& params, const Box& box, std::uint64_t seed)
    : params_(params), box_(box) {
  validate(params_, box_);
  n_ = params_.swarm_size;
  if (params_.variant == Variant::kConstriction)
    k_factor_ = constriction_k(params_.c1 + params_.c2);
  x_.resize(n_);
  v_.resize(n_);
  p_.resize(n_);
  target_.resize(n_);
  pcost_.resize(n_);
  cost_.resize(n_);
  pbest_sum_.resize(n_);
  pbest_count_.resize(n_);
  candidate_pos_.resize(n_);
  candidate_cost_.resize(n_);
  all_mask_ = Mask::first(n_);
  restart(seed);
}

void Engine::restart(std::uint64_t seed) {
  rng_.seed(seed);
  initialise();
}

void Engine::initialise() {
  // Draw order (part of the definition of a seeded run): per particle, x then y of the
  // position, then x and y of the velocity; then the adaptive random links.
  const double v_max = params_.v_max_mm;
  for (int k = 0; k < n_; ++k) {
    Eigen::Vector2d x;
    for (int d = 0; d < 2; ++d) x[d] = rng_.uniform(box_.lo[d], box_.hi[d]);
    Eigen::Vector2d v;
    switch (params_.variant) {
      case Variant::kSpso2011:  // v_d ~ U(min_d - x_d, max_d - x_d)
        for (int d = 0; d < 2; ++d) v[d] = rng_.uniform(box_.lo[d] - x[d], box_.hi[d] - x[d]);
        break;
      case Variant::kSpso2006:  // v = (U(min, max) - x) / 2
        for (int d = 0; d < 2; ++d) v[d] = (rng_.uniform(box_.lo[d], box_.hi[d]) - x[d]) / 2.0;
        break;
      default:  // the paper: "within given bound"; we use v_d ~ U(-v_max, v_max)
        for (int d = 0; d < 2; ++d) v[d] = rng_.uniform(-v_max, v_max);
        break;
    }
    x_[k] = x;
    v_[k] = limit_speed(v, v_max);
    p_[k] = x;
    pcost_[k] = kInf;
    target_[k] = x;
    pbest_sum_[k] = 0.0;
    pbest_count_[k] = 0;
    candidate_pos_[k] = x;
    candidate_cost_[k] = kInf;
  }
  confirming_ = Mask{};
  if (params_.topology == Topology::kAdaptiveRandom) {
    draw_random_links(n_, params_.informants, rng_, links_);
  } else {
    links_ = make_links(params_.topology, n_, params_.informants, rng_);
  }
  if (params_.variant == Variant::kSurrogate) surrogate_.reset(params_, box_);
  lost_mask_ = Mask{};
  awaiting_mask_ = all_mask_;
  started_mask_ = all_mask_;
  gbest_pos_ = box_.lo;
  gbest_cost_ = kInf;
  gbest_index_ = -1;
  w_ = params_.variant == Variant::kOriginal || params_.variant == Variant::kConstriction
           ? 1.0
           : params_.w;
  stall_ = 0;
  iteration_ = 0;
  completed_ = -1;
  stop_ = StopReason::kRunning;
}

TellStatus Engine::refuse_tell(int k) const {
  if (stop_ != StopReason::kRunning) return TellStatus::kRunFinished;
  if (k < 0 || k >= n_) return TellStatus::kUnknownParticle;
  if (!live(k)) return TellStatus::kParticleLost;
  return TellStatus::kAlreadyReported;
}

int Engine::awaiting_count() const { return awaiting_mask_.count(); }

void Engine::mark_lost(int k) {
  if (k < 0 || k >= n_ || !live(k)) return;
  lost_mask_.set(k);
  const bool was_awaited = awaiting(k);
  awaiting_mask_.reset(k);
  if (was_awaited) started_mask_.reset(k);
  if (stop_ != StopReason::kRunning) return;
  if (lost_mask_ == all_mask_) {
    stop_ = StopReason::kNoParticles;
    if (completed_ < iteration_ - 1) completed_ = iteration_ - 1;
    return;
  }
  if (was_awaited && awaiting_mask_.none()) complete_iteration();
}

bool Engine::update_gbest() {
  int best = -1;
  double best_cost = gbest_cost_;
  for (int k = 0; k < n_; ++k) {
    if (pcost_[k] < best_cost) {
      best_cost = pcost_[k];
      best = k;
    }
  }
  if (best < 0) return false;
  gbest_cost_ = best_cost;
  gbest_pos_ = p_[best];
  gbest_index_ = best;
  return true;
}

bool Engine::update_gbest_from_all() {
  int best = -1;
  for (int k = 0; k < n_; ++k) {
    if (pcost_[k] < kInf && (best < 0 || pcost_[k] < pcost_[best])) best = k;
  }
  if (best < 0) return false;
  const bool improved = pcost_[best] < gbest_cost_;
  gbest_cost_ = pcost_[best];
  gbest_pos_ = p_[best];
  gbest_index_ = best;
  return improved;
}

void Engine::remeasure_pbest(int k, const Eigen::Vector2d& at, double cost) {
  const auto take = [&](const Eigen::Vector2d& spot, double sum, int count) {
    p_[k] = spot;
    pbest_sum_[k] = sum;
    pbest_count_[k] = count;
    pcost_[k] = sum / count;
  };
  if (confirming_.test(k)) {
    // The second reading of a candidate: the mean of the two must still beat the Pbest (the
    // placement's first reading is its own candidate: averaged in whatever it says).
    confirming_.reset(k);
    const double sum = candidate_cost_[k] + cost;
    if (pbest_count_[k] == 0 || sum / 2.0 < pcost_[k]) take(candidate_pos_[k], sum, 2);
    return;
  }
  if (pbest_count_[k] > 0 && at == p_[k]) {  // back on its Pbest's spot: one more reading of it
    take(at, pbest_sum_[k] + cost, pbest_count_[k] + 1);
    return;
  }
  if (cost < pcost_[k] || pbest_count_[k] == 0) {
    // Better than the Pbest, or the first reading: read it again before believing it. The
    // placement's reading stands as the Pbest meanwhile, so Gbest is defined from the start.
    if (pbest_count_[k] == 0) {
      p_[k] = at;
      pcost_[k] = cost;
    }
    candidate_pos_[k] = at;
    candidate_cost_[k] = cost;
    confirming_.set(k);
  }
}

void Engine::complete_iteration() {
  if (params_.variant == Variant::kSurrogate) surrogate_.add(x_, cost_, started_mask_);
  const bool improved = params_.remeasure ? update_gbest_from_all() : update_gbest();
  completed_ = iteration_;
  if (iteration_ > 0) stall_ = improved ? 0 : stall_ + 1;
  if (stall_ >= params_.stall_iterations) {
    stop_ = StopReason::kStalled;
    return;
  }
  if (iteration_ >= params_.max_iterations) {
    stop_ = StopReason::kIterationCap;
    return;
  }
  if (!improved && params_.topology == Topology::kAdaptiveRandom) {
    draw_random_links(n_, params_.informants, rng_, links_);
  }
  ++iteration_;
  compute_targets();
  awaiting_mask_ = all_mask_.without(lost_mask_);
  started_mask_ = awaiting_mask_;
}

Eigen::Vector2d Engine::source_estimate() const {
  if (params_.variant == Variant::kSurrogate && surrogate_.model().size() > 0) {
    return surrogate_.estimate();
  }
  return gbest_pos_;
}

int Engine::lbest_index(int k) const {
  if (params_.topology == Topology::kFull) return gbest_index_;
  int best = k;
  double best_cost = pcost_[k];
  links_.informants_of[static_cast<std::size_t>(k)].for_each([&](int i) {
    if (pcost_[i] < best_cost) {
      best_cost = pcost_[i];
      best = i;
    }
  });
  return best;
}

void Engine::compute_targets() {
  // Re-measurement: a confirming particle stays where it read (its candidate) and keeps the
  // velocity it came with for the iteration after.
  thread_local std::vector<Eigen::Vector2d> held_v;
  if (params_.remeasure) {
    held_v.resize(static_cast<std::size_t>(n_));
    confirming_.for_each([&](int k) { held_v[static_cast<std::size_t>(k)] = v_[k]; });
  }
  compute_swarm_targets();
  if (params_.remeasure) {
    confirming_.without(lost_mask_).for_each([&](int k) {
      v_[k] = held_v[static_cast<std::size_t>(k)];
      target_[k] = candidate_pos_[k];
    });
  }
}

void Engine::compute_swarm_targets() {
  // One loop per (variant, confinement), so the per-particle code has no branches on either.
  const bool clamp = params_.confinement == Confinement::kSpso;
  switch (params_.variant) {
    case Variant::kOriginal:
    case Variant::kInertia:
      update_swarm<Variant::kInertia, Confinement::kPaper>();
      break;
    case Variant::kConstriction:
      update_swarm<Variant::kConstriction, Confinement::kPaper>();
      break;
    case Variant::kSpso2006:
      clamp ? update_swarm<Variant::kSpso2006, Confinement::kSpso>()
            : update_swarm<Variant::kSpso2006, Confinement::kPaper>();
      break;
    case Variant::kSpso2011:
      clamp ? update_swarm<Variant::kSpso2011, Confinement::kSpso>()
            : update_swarm<Variant::kSpso2011, Confinement::kPaper>();
      break;
    case Variant::kSurrogate:
      surrogate_.plan(x_, lost_mask_, gbest_cost_, gbest_pos_, target_);
      break;
  }
  // Eq. (6): the damping is applied once per iteration, after the velocity update.
  if (params_.variant == Variant::kInertia) w_ *= params_.w_damping;
}

template <Variant V, Confinement C>
void Engine::update_swarm() {
  // Draw order: particles in index order (lost ones skipped); per particle r1.x, r1.y, r2.x,
  // r2.y for the classic variants and SPSO 2006, the unit-disc point for SPSO 2011.
  // (original runs as inertia with w = 1, which initialise() set.)
  // Speed (this loop is most of a Monte-Carlo run): the generator is copied to a local so its
  // state stays in a register, the draws are plain scalars taken one statement at a time (packed
  // into vectors, GCC kept four 128-bit products alive at once and spilled them to the stack),
  // and the coefficients are read once, before the loop.
  Rng rng = rng_;
  const double v_max = params_.v_max_mm;
  const bool full = params_.topology == Topology::kFull;
  const double w = w_, k_factor = k_factor_, c1 = params_.c1, c2 = params_.c2, c = params_.c;
  const Box box = box_;
  const Mask lost = lost_mask_;
  Eigen::Vector2d* const xs = x_.data();
  Eigen::Vector2d* const vs = v_.data();
  const Eigen::Vector2d* const ps = p_.data();
  Eigen::Vector2d* const targets = target_.data();
  for (int k = 0; k < n_; ++k) {
    if (lost.test(k)) continue;
    const int l = full ? gbest_index_ : lbest_index(k);
    const Eigen::Vector2d x = xs[k];
    const Eigen::Vector2d& p = ps[k];
    const Eigen::Vector2d& lb = ps[l];
    Eigen::Vector2d v;
    if constexpr (V == Variant::kSpso2011) {
      const Eigen::Vector2d g = spso2011_centre(x, p, lb, c, l == k);
      v = velocity_spso2011(vs[k], x, g, w, rng.unit_disc());
    } else {
      Draws r;
      r.r1.x() = rng.u01();
      r.r1.y() = rng.u01();
      r.r2.x() = rng.u01();
      r.r2.y() = rng.u01();
      if constexpr (V == Variant::kConstriction) {
        v = velocity_constriction(vs[k], x, p, lb, k_factor, c1, c2, r);
      } else if constexpr (V == Variant::kSpso2006) {
        v = velocity_spso2006(vs[k], x, p, lb, w, c, r);
      } else {
        v = velocity_inertia(vs[k], x, p, lb, w, c1, c2, r);
      }
    }
    v = limit_speed(v, v_max);
    if constexpr (C == Confinement::kPaper) {
      targets[k] = confine_along_ray(x, v, box);
    } else {
      targets[k] = confine_clamp(x, v, box, V == Variant::kSpso2006 ? 0.0 : -0.5);
    }
    vs[k] = v;
  }
  rng_ = rng;
}

}  // namespace swarm::pso

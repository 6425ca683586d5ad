#pragma once
// The PSO engine with an ask/tell interface, for robots: each iteration it hands out one target
// per live particle, and takes back, per particle, the position the robot actually reached and
// the cost measured there (the paper minimizes cost = -RSSI). The in-process experiment runner
// and the optimizer service drive the same engine, so all per-iteration math lives here.
//
// Order of one iteration (synchronous, because robots move together and an iteration's samples
// arrive together):
//   1. targets() of iteration i are fixed (iteration 0: the random initial positions);
//   2. tell() per particle: x <- executed position, Pbest updated from that sample;
//   3. when every live particle has reported (or the rest were marked lost), Gbest is updated
//      from all Pbests at once, the stall counter and termination are checked, the adaptive
//      random topology is redrawn after an iteration without Gbest improvement, and the targets
//      of iteration i + 1 are computed (velocity update, Constraint 2, confinement, w damping).
// Same parameters and seed, same calls: same results, bit for bit.
//
// The surrogate variant runs through the same calls: the placement, Pbests, Gbest, termination
// and snapshots are shared; at step 3 every sample of the iteration goes, in particle order (so
// the order of the reports does not matter), into its Gaussian-process model, which then picks
// the next targets (swarm/pso/surrogate.hpp) instead of the velocity update.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "swarm/pso/params.hpp"
#include "swarm/pso/random.hpp"
#include "swarm/pso/surrogate.hpp"
#include "swarm/pso/topology.hpp"

namespace swarm::pso {

enum class StopReason {
  kRunning,
  kStalled,       ///< Gbest unchanged for stall_iterations iterations
  kIterationCap,  ///< max_iterations iterations done
  kNoParticles,   ///< every particle was marked lost
};

enum class TellStatus {
  kAccepted,
  kUnknownParticle,  ///< index out of range
  kParticleLost,     ///< the particle was marked lost
  kAlreadyReported,  ///< a second report for this iteration
  kNotFinite,        ///< NaN or infinite position or cost
  kRunFinished,      ///< the run has terminated
};

std::string_view to_string(StopReason r);
std::string_view to_string(TellStatus s);

class Engine {
 public:
  /// Validates params (InputError naming the parameter) and draws the initial swarm from seed.
  Engine(const Params& params, const Box& box, std::uint64_t seed);

  /// A new run with the same parameters and another seed, reusing the memory (for Monte Carlo).
  void restart(std::uint64_t seed);

  // --- ask -------------------------------------------------------------------------------
  /// The iteration whose targets are out: 0 is the initial placement, then one per move.
  int iteration() const { return iteration_; }
  bool finished() const { return stop_ != StopReason::kRunning; }
  StopReason stop_reason() const { return stop_; }
  int size() const { return n_; }
  /// Target of particle k in this iteration (meaningful while awaiting(k)).
  const Eigen::Vector2d& target(int k) const { return target_[k]; }
  /// All targets and all current positions, indexed by particle (for movers, without copies).
  const std::vector<Eigen::Vector2d>& targets() const { return target_; }
  const std::vector<Eigen::Vector2d>& positions() const { return x_; }
  /// Bit k set: particle k is awaited in this iteration.
  Mask awaiting_mask() const { return awaiting_mask_; }
  bool live(int k) const { return !lost_mask_.test(k); }
  /// True while particle k is live and has not reported in this iteration.
  bool awaiting(int k) const { return awaiting_mask_.test(k); }
  int awaiting_count() const;

  // --- tell ------------------------------------------------------------------------------
  /// Particle k reached `executed` (maybe short of its target) and measured `cost` there.
  /// The iteration completes when the last live particle reports. Never throws: a report that
  /// cannot be used is refused with the reason.
  TellStatus tell(int k, const Eigen::Vector2d& executed, double cost) {
    // The common case first, in two tests: the run goes on and k is awaited (which implies a
    // valid, live index); refuse_tell() sorts out which rule a refused report broke.
    if (stop_ != StopReason::kRunning || k < 0 || k >= n_ || !awaiting(k)) return refuse_tell(k);
    // x - x is 0 for every finite x and NaN for infinities and NaN: one test for all three.
    if (!((executed.x() - executed.x()) + (executed.y() - executed.y()) + (cost - cost) == 0.0)) {
      return TellStatus::kNotFinite;
    }
    // A robot that stopped short (or was diverted) took a different step: that step becomes its
    // velocity, as Constraint 1 does for a step cut at the boundary. Not on the placement.
    if (iteration_ > 0 && (executed.x() != target_[k].x() || executed.y() != target_[k].y())) {
      v_[k] = executed - x_[k];
    }
    x_[k] = executed;
    cost_[k] = cost;
    // Pbest depends on the particle's own samples only, so updating it now is the same as at
    // the end of the iteration; Gbest waits for the whole iteration.
    if (params_.remeasure) {
      remeasure_pbest(k, executed, cost);
    } else if (cost < pcost_[k]) {
      pcost_[k] = cost;
      p_[k] = executed;
    }
    awaiting_mask_.reset(k);
    if (awaiting_mask_.none()) complete_iteration();
    return TellStatus::kAccepted;
  }
  /// The in-process fast path for ideal robots (each reaches its target and samples there):
  /// the same state, bit for bit, as calling, until finished(), for each awaited k in index
  /// order, `tell(k, target(k), cost_at(target(k)))`, without the checks and calls that cannot
  /// fail on that path. Adds each move's |target - position| (not the placement's) to
  /// `distance_mm` and each sample to `samples`, in that order, as the experiment runner does.
  /// A non-finite reading is refused as tell() refuses it: the particle stays awaited, the
  /// others of the iteration are still told, and false is returned (the caller goes on with
  /// tell()); true once finished().
  template <class CostAt>
  bool run_ideal(CostAt&& cost_at, double& distance_mm, int& samples);

  /// The robot of particle k is gone: it is no longer asked and no longer blocks an iteration;
  /// its Pbest stays in the swarm's memory. Completes the iteration if k was the last awaited.
  void mark_lost(int k);

  /// With Params::remeasure: whether particle k stays this iteration to read its candidate
  /// Pbest's spot again, and how many readings its Pbest's cost averages.
  bool confirming(int k) const { return confirming_.test(k); }
  int pbest_readings(int k) const { return pbest_count_[k]; }

  // --- state -----------------------------------------------------------------------------
  /// Number of move iterations whose samples are all in (the paper's I once finished); -1
  /// before the initial samples are in.
  int completed_iterations() const { return completed_; }
  double gbest_cost() const { return gbest_cost_; }
  const Eigen::Vector2d& gbest_position() const { return gbest_pos_; }
  /// Particle whose Pbest is the Gbest (-1 before the initial samples).
  int gbest_particle() const { return gbest_index_; }
  /// Where the search believes the source is: the surrogate's best-mean sample (see
  /// SurrogatePlanner::model_best()); Gbest's position for the PSO variants.
  Eigen::Vector2d source_estimate() const;
  /// The surrogate variant's model (meaningful for that variant only).
  const GpModel& surrogate_model() const { return surrogate_.model(); }
  /// The surrogate variant's planner: its choices of the last iteration (that variant only).
  const SurrogatePlanner& surrogate() const { return surrogate_; }
  /// A floor with walls (SurrogatePlanner::set_floor): the surrogate variant's targets stay
  /// where robots can stand and step along the paths. PSO's velocity update has no candidates to
  /// choose from: the mover repairs its targets.
  void set_floor(SurrogatePlanner::Floor floor) { surrogate_.set_floor(std::move(floor)); }
  int stall_count() const { return stall_; }
  /// The inertia weight the next velocity update uses (inertia; the fixed w of SPSO).
  double inertia() const { return w_; }
  const Eigen::Vector2d& position(int k) const { return x_[k]; }
  const Eigen::Vector2d& velocity(int k) const { return v_[k]; }
  const Eigen::Vector2d& pbest_position(int k) const { return p_[k]; }
  double pbest_cost(int k) const { return pcost_[k]; }
  /// Particles that inform k (bit i set: i informs k).
  const Mask& informants_of(int k) const {
    return links_.informants_of[static_cast<std::size_t>(k)];
  }
  const Params& params() const { return params_; }
  const Box& box() const { return box_; }
  /// The generator as it stands: the next draw the engine makes comes from it.
  const Rng& rng() const { return rng_; }

  /// The complete state as JSON (parameters, box, particles, Gbest, w, stall counter, links,
  /// iteration, RNG state); restore() continues from it bit-identically.
  nlohmann::json snapshot() const;
  /// Throws InputError naming the field when `state` is not a valid snapshot.
  static Engine restore(const nlohmann::json& state);

 private:
  Engine() = default;
  void initialise();
  void complete_iteration();
  /// Pbest with re-measurement (Params::remeasure): see tell().
  void remeasure_pbest(int k, const Eigen::Vector2d& at, double cost);
  /// Gbest from all Pbests at once (lost particles' memory included), ties to the lower index;
  /// true when it improved.
  bool update_gbest();
  /// Gbest (and whether it improved) from every Pbest afresh: an averaged Pbest can get worse.
  bool update_gbest_from_all();
  /// run_ideal() with re-measurement: tell() for each awaited particle.
  template <class CostAt>
  bool run_ideal_by_tell(CostAt&& cost_at, double& distance_mm, int& samples);
  TellStatus refuse_tell(int k) const;
  void compute_targets();
  void compute_swarm_targets();
  template <Variant V, Confinement C>
  void update_swarm();
  int lbest_index(int k) const;

  Params params_;
  Box box_;
  int n_ = 0;
  double k_factor_ = 1.0;  // constriction K
  Rng rng_;

  std::vector<Eigen::Vector2d> x_, v_, p_, target_;
  std::vector<double> pcost_;
  std::vector<double> cost_;  // each particle's latest reading (the surrogate takes them all)
  // Re-measurement: each Pbest's readings (sum and count) and a better reading waiting for its
  // second one.
  std::vector<double> pbest_sum_;
  std::vector<int> pbest_count_;
  std::vector<Eigen::Vector2d> candidate_pos_;
  std::vector<double> candidate_cost_;
  Mask confirming_;
  Links links_;
  SurrogatePlanner surrogate_;

  Mask lost_mask_;
  Mask awaiting_mask_;
  Mask all_mask_;
  Mask started_mask_;  // awaited when the iteration began, not lost before reporting
  Eigen::Vector2d gbest_pos_ = Eigen::Vector2d::Zero();
  double gbest_cost_ = 0.0;
  int gbest_index_ = -1;
  double w_ = 1.0;
  int stall_ = 0;
  int iteration_ = 0;
  int completed_ = -1;
  StopReason stop_ = StopReason::kRunning;

  friend struct SnapshotAccess;
};

template <class CostAt>
bool Engine::run_ideal_by_tell(CostAt&& cost_at, double& distance_mm, int& samples) {
  while (stop_ == StopReason::kRunning) {
    const bool move = iteration_ > 0;
    bool refused = false;
    const Mask awaited = awaiting_mask_;  // tell() of the last one starts the next iteration
    awaited.for_each([&](int k) {
      const Eigen::Vector2d at = target_[k];
      if (move) distance_mm += (at - x_[k]).norm();
      ++samples;
      if (tell(k, at, cost_at(at)) == TellStatus::kNotFinite) refused = true;
    });
    if (refused) return false;
  }
  return true;
}

template <class CostAt>
bool Engine::run_ideal(CostAt&& cost_at, double& distance_mm, int& samples) {
  if (params_.remeasure) return run_ideal_by_tell(cost_at, distance_mm, samples);
  // tell() with executed == target(k): the velocity is left alone (the robot took the step it
  // was given) and only Pbest and the awaited mask change; the iteration completes, as in
  // tell(), when the last awaited particle is in. The arrays are read through local pointers:
  // stores to x_ could alias the engine's members as far as the compiler knows.
  while (stop_ == StopReason::kRunning) {
    const bool move = iteration_ > 0;
    const Eigen::Vector2d* const targets = target_.data();
    Eigen::Vector2d* const xs = x_.data();
    Eigen::Vector2d* const ps = p_.data();
    double* const pcosts = pcost_.data();
    double* const costs = cost_.data();
    Mask refused;
    awaiting_mask_.for_each([&](int k) {
      const Eigen::Vector2d at = targets[k];
      if (move) distance_mm += (at - xs[k]).norm();
      ++samples;
      const double cost = cost_at(at);
      if (!((at.x() - at.x()) + (at.y() - at.y()) + (cost - cost) == 0.0)) {
        refused.set(k);
        return;
      }
      xs[k] = at;
      costs[k] = cost;
      if (cost < pcosts[k]) {
        pcosts[k] = cost;
        ps[k] = at;
      }
    });
    awaiting_mask_ = refused;
    if (refused.any()) return false;
    complete_iteration();
  }
  return true;
}

}  // namespace swarm::pso

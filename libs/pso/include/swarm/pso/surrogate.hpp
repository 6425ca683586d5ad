#pragma once
// The surrogate variant's choice of targets: a Gaussian-process model (gp_model.hpp) of every
// sample so far, and per iteration one target per live robot, in index order, each the candidate
// (a grid node or staying put) with the best acquisition score:
//   ucb: upside = mean + kappa * sd - best reading; score = upside - distance_cost * metres;
//   ei:  score = expected improvement over the best reading / (1 + metres);
// where metres is the distance from the robot to the candidate, among the candidates whose mean
// is at most explore_within dB below the best reading or that lie farther than cover_radius from
// every sample. The batch is spread by scaling
// each candidate's upside by 1 - exp(-d^2 / (2 r^2)) for every target already chosen in this
// iteration (d: distance to it, r = spread * length scale). The robot then heads for the chosen
// candidate, at most v_max per iteration (Constraint 2); candidates lie in the box (Constraint 1).
// Some robots instead refine (three with 5 robots or more, else two): the live one nearest the
// best reading, and the ones nearest the best readings of other regions (over 0.5 m from every
// seed before), each by UCB on a fine grid (100 mm) around it, and once UCB only offers a spot
// already sampled, by a compass search on the readings (8 neighbours 100 mm, then 50 mm away):
// the strongest spot of a measured floor can be a 0.02 m^2 patch, with other regions a few
// tenths of a dB below it. A region whose 16 compass points are all sampled is done, and its
// robot explores.
// Deterministic: no random draws.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "swarm/pso/gp_model.hpp"
#include "swarm/pso/params.hpp"
#include "swarm/pso/topology.hpp"

namespace swarm::pso {

class SurrogatePlanner {
 public:
  void reset(const Params& params, const Box& box);
  /// Where a robot can stand, on a floor with walls: grid candidates, refined points and compass
  /// points elsewhere are never chosen (a target in a wall would only send the robot to the wall's
  /// nearest free point, and its reading there would not be the spot the model weighed). Empty:
  /// everywhere in the box.
  using Reachable = std::function<bool(const Eigen::Vector2d&)>;
  /// How a robot steps toward its goal: the point at most a given length along its way (on a
  /// floor with walls, the path through the doorways). Empty: the straight line.
  using Stepper = std::function<Eigen::Vector2d(const Eigen::Vector2d& from,
                                                const Eigen::Vector2d& goal, double max_mm)>;
  /// For each target, how far a robot drives to it from the nearest source (mm; +inf where it
  /// cannot). Empty: straight lines.
  using Distances = std::function<std::vector<double>(const std::vector<Eigen::Vector2d>& sources,
                                                      const std::vector<Eigen::Vector2d>& targets)>;
  /// A floor with walls. With `distances`, the explorers' distance cost is the way's length, and
  /// "no sample within cover_radius" is measured along the floor too: a room behind a wall is not
  /// covered by the readings on the wall's other side (the model, which knows no walls, would
  /// extrapolate them into it). Kept across reset().
  struct Floor {
    Reachable reachable;
    Stepper stepper;
    Distances distances;
  };
  void set_floor(Floor floor);
  /// One sample: a reading of cost (-RSSI) at p.
  void add(const Eigen::Vector2d& p, double cost) { model_.add(p, -cost); }
  /// An iteration's samples: those of the particles in `reported`, in index order (the same
  /// model as adding them one by one).
  void add(const std::vector<Eigen::Vector2d>& x, const std::vector<double>& cost,
           const Mask& reported);
  /// Targets for every particle not in `lost`, from the positions `x`; `best_cost` is the best
  /// reading's cost (Gbest).
  void plan(const std::vector<Eigen::Vector2d>& x, const Mask& lost, double best_cost,
            const Eigen::Vector2d& best_pos, std::vector<Eigen::Vector2d>& targets);
  /// Where the model puts the strongest spot measured so far: the sample with the highest
  /// posterior mean, and that mean. With noisy readings this is not the best reading (a lucky
  /// one): the mean weighs every reading around it with the noise the model has fitted.
  struct ModelBest {
    Eigen::Vector2d position{0.0, 0.0};
    double mean_dbm = 0.0;
  };
  /// Meaningful once the model has a sample.
  ModelBest model_best() const;
  /// The search's estimate of the source: model_best()'s position.
  Eigen::Vector2d estimate() const { return model_best().position; }
  const GpModel& model() const { return model_; }

  /// What the last plan() chose for one particle (for the belief the optimizer publishes).
  struct Choice {
    bool chosen = false;             ///< false: the particle was lost, or no plan() yet
    bool refining = false;           ///< refining a strong reading (else exploring)
    Eigen::Vector2d goal{0.0, 0.0};  ///< the candidate it heads for (a v_max step at a time)
  };
  /// By particle, from the last plan().
  const std::vector<Choice>& choices() const { return choices_; }
  /// Whether grid node g of the model was a candidate in the last plan(): its mean within
  /// explore_within of the best reading, or no sample within cover_radius (false before any plan).
  bool weighed(int g) const;

 private:
  struct Candidate {
    Eigen::Vector2d p;
    double mean;
    double sd;
  };
  /// The fine grid around one refined reading, with the kernel values of its points against
  /// every sample so far: the seeds rarely move, so each iteration only the new samples' kernel
  /// values are computed (the model's mean at the points is then O(n) multiply-adds).
  struct FinePatch {
    Eigen::Vector2d seed{0.0, 0.0};
    int generation = -1;  ///< the model's generation the kernel values belong to (-1: unused)
    int samples = 0;      ///< kernel values held per point
    long last_used = 0;
    std::vector<Eigen::Vector2d> points;
    std::vector<char> reachable;               ///< per point: where a robot can stand
    std::vector<std::vector<double>> kernels;  ///< per point, per sample
  };
  /// The acquisition score of c for a robot `metres` away from it.
  double score(const Candidate& c, double metres, double best) const;
  /// Grid node g has a sample within cover_radius (along the floor when it has distances).
  bool covered(std::size_t g) const;
  std::vector<Eigen::Vector2d> refine_seeds(const Eigen::Vector2d& best_pos, int count) const;
  /// A sample (or, with or_targeted, a target chosen in this iteration) within radius of p.
  bool sampled_near(const Eigen::Vector2d& p, double radius, bool or_targeted) const;
  /// The next target refining the reading at `seed`; false: nothing left to refine there.
  bool refine(const Eigen::Vector2d& seed, Eigen::Vector2d& out);
  const FinePatch& fine_patch(const Eigen::Vector2d& seed);
  bool local_step(const Eigen::Vector2d& best_pos, Eigen::Vector2d& out);
  Eigen::Vector2d head_for(const Eigen::Vector2d& from, const Eigen::Vector2d& goal) const;
  /// Brings nearest_sample_sq_ up to the model's samples (each sample is looked at once).
  void update_nearest_samples();

  bool can_reach(const Eigen::Vector2d& p) const {
    return !floor_.reachable || floor_.reachable(p);
  }

  Params params_;
  Box box_;
  GpModel model_;
  Floor floor_;
  std::vector<char> grid_reachable_;  ///< per grid node (filled by the first plan() after reset)
  std::vector<Eigen::Vector2d> grid_points_;  ///< the model's grid nodes, for floor_.distances
  std::vector<double>
      sample_way_mm_;           ///< with floor distances: per grid node, to the nearest sample
  std::vector<double> way_mm_;  ///< with floor distances: per grid node, from the robot
  std::vector<Candidate> candidates_;
  std::vector<double>
      nearest_sample_sq_;  ///< per grid node: squared distance to the nearest sample
  int nearest_known_ = 0;  ///< samples already taken into nearest_sample_sq_
  std::vector<Eigen::Vector2d> chosen_;
  std::vector<Choice> choices_;
  double planned_best_ = 0.0;       ///< the best reading the last plan() weighed candidates against
  std::vector<FinePatch> patches_;  ///< a few, the least recently used one replaced
  long use_clock_ = 0;
  std::vector<const double*> kernel_rows_;  ///< local_step(): the patch's kernel values
  std::vector<double> means_;               ///< local_step(): the model's mean at its points
  std::vector<Eigen::Vector2d> batch_x_;
  std::vector<double> batch_rssi_;
};

}  // namespace swarm::pso

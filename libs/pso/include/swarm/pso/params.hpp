#pragma once
// Parameters of one PSO run: the variant and its coefficients, the topology, the paper's two
// robot constraints (search-space confinement and v_max) and termination. Plain data, checked by
// find_problem()/validate() so that every consumer (experiment files, the optimizer service's
// configuration, tests) rejects the same bad values with the same words.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarm::pso {

/// The update rule. Configuration files spell it in lower case ("inertia", "spso2011"):
/// see to_string and parse_variant.
enum class Variant {
  kOriginal,      ///< eq. (3): v <- v + U(0,c1)(P - x) + U(0,c2)(L - x)
  kInertia,       ///< eqs. (5)-(6): v <- w_i v + ...; w_{i+1} = lambda w_i
  kConstriction,  ///< eqs. (7)-(8): v <- K [v + ...], K from phi = c1 + c2 > 4
  kSpso2006,      ///< Clerc's SPSO 2006: per-dimension U(0,c) terms, fixed w
  kSpso2011,      ///< Clerc's SPSO 2011: random point in the disc around G, fixed w
  kSurrogate,     ///< not PSO: a Gaussian-process model of every sample picks the targets
};

/// How the surrogate variant scores a candidate target (see swarm/pso/surrogate.hpp).
enum class Acquisition {
  kUcb,  ///< mean + kappa * sd above the best reading, minus distance_cost per metre driven
  kEi,   ///< expected improvement over the best reading per metre driven (plus one metre)
};

/// Who informs whom: the "L" in the velocity update is the best Pbest among a particle's
/// informants. `full` makes it the swarm's Gbest (the paper's sets 1-12 and 14).
enum class Topology { kFull, kRing, kAdaptiveRandom };

/// What happens when x + v leaves the search space.
enum class Confinement {
  kPaper,  ///< Constraint 1: the boundary point in the direction of v; v becomes the step taken
  kSpso,   ///< Clerc: clamp each coordinate; 2011 sets v_d <- -0.5 v_d, 2006 sets v_d <- 0
};

/// Axis-aligned search space in mm.
struct Box {
  Eigen::Vector2d lo{0.0, 0.0};
  Eigen::Vector2d hi{0.0, 0.0};
};

/// SPSO's standard coefficients: w = 1 / (2 ln 2), c = 1/2 + ln 2.
inline const double kSpsoInertia = 1.0 / (2.0 * std::log(2.0));
inline const double kSpsoAcceleration = 0.5 + std::log(2.0);

/// Largest swarm (a lab's robot swarm is 5 to 12; simulated swarms go to 1024).
inline constexpr int kMaxSwarmSize = 1024;

struct Params {
  Variant variant = Variant::kInertia;
  int swarm_size = 5;

  /// Acceleration coefficients of original, inertia and constriction (the paper: 2 and 2;
  /// constriction: phi / 2 each, phi = c1 + c2 > 4).
  double c1 = 2.0;
  double c2 = 2.0;
  /// Inertia: the initial weight w_1 (the paper's omega_1) and the damping lambda.
  /// SPSO: the fixed weight (w_damping is not used).
  double w = 2.0;
  double w_damping = 0.95;
  /// SPSO's acceleration c (both terms).
  double c = kSpsoAcceleration;

  Topology topology = Topology::kFull;
  /// Adaptive random topology: each particle informs itself and `informants` random particles.
  int informants = 3;

  /// Constraint 2: |v| <= v_max (mm per iteration).
  double v_max_mm = 500.0;
  Confinement confinement = Confinement::kPaper;

  /// The surrogate variant: acquisition and its coefficients, and the ranges the Gaussian
  /// process's hyper-parameters are fitted in (see swarm/pso/surrogate.hpp).
  Acquisition acquisition = Acquisition::kUcb;
  double kappa = 2.5;          ///< UCB: standard deviations of optimism
  double distance_cost = 1.0;  ///< UCB: dB of upside one metre of driving must buy
  double spread = 1.0;         ///< batch spread: penalty radius in length scales
  /// dB: exploring robots only head for candidates whose mean is at most this far below the
  /// best reading (the model's prior mean makes every unsampled corner look promising)
  double explore_within = 4.5;
  /// mm: ... except candidates farther than this from every sample, which stay open to them (a
  /// swarm settled on a weak local maximum still goes to look where nobody has measured)
  double cover_radius = 3000.0;
  double length_scale_min = 200.0;   ///< mm
  double length_scale_max = 3000.0;  ///< mm
  double noise_min = 0.1;            ///< dB: the fitted noise standard deviation is at least this
  double grid_step = 300.0;          ///< mm: spacing of the candidate targets

  /// Noisy readings (the PSO variants): a particle whose reading beats its Pbest stays where it
  /// is for one iteration and reads again; the mean of the two replaces its Pbest only if it is
  /// still better, and a particle that comes back to its Pbest's spot averages that reading in.
  /// So one lucky reading cannot hold a Pbest or the Gbest, and the Gbest (the estimate) is the
  /// spot with the best averaged reading. Costs an iteration per improvement.
  bool remeasure = false;

  /// Termination: Gbest unchanged for `stall_iterations` iterations, or `max_iterations` done.
  int stall_iterations = 20;
  int max_iterations = 1000;

  /// What a configuration that names only the variant gets: the defaults of params_from_config.
  /// Original: the weight is 1 (eq. (3) has none); constriction: phi = 4.1; SPSO: 12 particles and
  /// SPSO's coefficients; the surrogate: its own stall count.
  static Params defaults(Variant v);
  /// Paper defaults of each variant (sets 1, 8 and 13-17).
  static Params inertia_weight(double w1 = 2.0, double v_max_mm = 500.0);
  static Params constriction_factor(double phi = 4.1, double v_max_mm = 500.0);
  static Params spso(Variant v = Variant::kSpso2011, Topology t = Topology::kFull);
  static Params surrogate_search(Acquisition a = Acquisition::kUcb);
};

/// K of eq. (8): 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, defined for phi > 4.
double constriction_k(double phi);

/// One bad parameter: the field (as named in configuration files), what is wrong, the value.
struct ParamProblem {
  std::string field;
  std::string problem;
  std::string value;
};

/// The first problem with `p` on `box`, or nothing when the parameters can run.
std::optional<ParamProblem> find_problem(const Params& p, const Box& box);
/// Throws InputError "pso parameters: <field>: <problem> (got <value>)" on the first problem.
void validate(const Params& p, const Box& box);

std::string_view to_string(Variant v);
std::string_view to_string(Topology t);
std::string_view to_string(Confinement c);
std::optional<Variant> parse_variant(std::string_view name);
std::optional<Topology> parse_topology(std::string_view name);
std::optional<Confinement> parse_confinement(std::string_view name);
std::string_view to_string(Acquisition a);
std::optional<Acquisition> parse_acquisition(std::string_view name);

/// Short human description for tables and logs, e.g. "inertia w1=2 lambda=0.95 vmax=500".
std::string describe(const Params& p);

}  // namespace swarm::pso

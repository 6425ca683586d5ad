#include "swarm/pso/params.hpp"

#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/pso/param_table.hpp"

namespace swarm::pso {
namespace {

std::string number_text(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}

std::string value_text(const ParamKey& key, double value) {
  return key.type == ParamType::kInteger ? std::to_string(static_cast<long long>(value))
                                         : number_text(value);
}

}  // namespace

Params Params::defaults(Variant v) {
  switch (v) {
    case Variant::kOriginal: {
      Params p;
      p.variant = v;
      p.w = 1.0;
      return p;
    }
    case Variant::kInertia:
      return inertia_weight();
    case Variant::kConstriction:
      return constriction_factor();
    case Variant::kSpso2006:
    case Variant::kSpso2011:
      return spso(v);
    case Variant::kSurrogate:
      return surrogate_search();
  }
  return Params{};
}

Params Params::inertia_weight(double w1, double v_max_mm) {
  Params p;
  p.variant = Variant::kInertia;
  p.w = w1;
  p.v_max_mm = v_max_mm;
  return p;
}

Params Params::constriction_factor(double phi, double v_max_mm) {
  Params p;
  p.variant = Variant::kConstriction;
  p.c1 = phi / 2.0;
  p.c2 = phi / 2.0;
  p.v_max_mm = v_max_mm;
  return p;
}

Params Params::spso(Variant v, Topology t) {
  Params p;
  p.variant = v;
  p.swarm_size = 12;
  p.w = kSpsoInertia;
  p.c = kSpsoAcceleration;
  p.topology = t;
  return p;
}

Params Params::surrogate_search(Acquisition a) {
  Params p;
  p.variant = Variant::kSurrogate;
  p.acquisition = a;
  // Sets 30-31 (docs/experiments.md): with the explorers kept near the strong readings
  // (explore_within, cover_radius) and done regions left to them, 22 iterations without a better
  // reading find the strongest spot of both measured surveys in over 95 % of the runs while
  // driving less than set 2; 15 stopped too early, 25 drove more than set 2 on flat-ble-a1.
  p.stall_iterations = 22;
  return p;
}

double constriction_k(double phi) {
  return 2.0 / std::fabs(2.0 - phi - std::sqrt(phi * phi - 4.0 * phi));
}

std::optional<ParamProblem> find_problem(const Params& p, const Box& box) {
  for (int d = 0; d < 2; ++d) {
    if (!std::isfinite(box.lo[d]) || !std::isfinite(box.hi[d]) || !(box.lo[d] < box.hi[d])) {
      return ParamProblem{d == 0 ? "box.x" : "box.y", "must be a finite range with min < max",
                          "[" + number_text(box.lo[d]) + ", " + number_text(box.hi[d]) + "]"};
    }
  }
  // Each number the parameters take, in its range (the table's, as parsing checks it).
  for (const ParamKey& key : param_table()) {
    if ((!key.number && !key.integer) || !takes(key, p)) continue;
    const double value = value_of(key, p);
    if (!in_range(key, p, value)) {
      return ParamProblem{std::string(key.key), range_text(key, p), value_text(key, value)};
    }
  }
  if (p.variant == Variant::kSurrogate && p.topology != Topology::kFull) {
    return ParamProblem{"topology", "the surrogate variant shares every sample; use \"full\"",
                        std::string(to_string(p.topology))};
  }
  if (p.confinement == Confinement::kSpso && p.variant != Variant::kSpso2006 &&
      p.variant != Variant::kSpso2011) {
    return ParamProblem{"confinement", "\"spso\" is the SPSO variants' own rule; use \"paper\"",
                        std::string(to_string(p.variant))};
  }
  if (p.variant == Variant::kConstriction && !(p.c1 + p.c2 > 4.0)) {
    return ParamProblem{"phi", "phi = c1 + c2 must be > 4 for the constriction factor",
                        number_text(p.c1 + p.c2)};
  }
  return std::nullopt;
}

void validate(const Params& p, const Box& box) {
  if (auto bad = find_problem(p, box)) {
    throw_input_error("pso parameters", bad->field, bad->problem, bad->value);
  }
}

std::string_view to_string(Variant v) {
  switch (v) {
    case Variant::kOriginal:
      return "original";
    case Variant::kInertia:
      return "inertia";
    case Variant::kConstriction:
      return "constriction";
    case Variant::kSpso2006:
      return "spso2006";
    case Variant::kSpso2011:
      return "spso2011";
    case Variant::kSurrogate:
      return "surrogate";
  }
  return "?";
}

std::string_view to_string(Topology t) {
  switch (t) {
    case Topology::kFull:
      return "full";
    case Topology::kRing:
      return "ring";
    case Topology::kAdaptiveRandom:
      return "adaptive_random";
  }
  return "?";
}

std::string_view to_string(Confinement c) {
  switch (c) {
    case Confinement::kPaper:
      return "paper";
    case Confinement::kSpso:
      return "spso";
  }
  return "?";
}

std::optional<Variant> parse_variant(std::string_view name) {
  for (Variant v : {Variant::kOriginal, Variant::kInertia, Variant::kConstriction,
                    Variant::kSpso2006, Variant::kSpso2011, Variant::kSurrogate}) {
    if (to_string(v) == name) return v;
  }
  return std::nullopt;
}

std::optional<Topology> parse_topology(std::string_view name) {
  for (Topology t : {Topology::kFull, Topology::kRing, Topology::kAdaptiveRandom}) {
    if (to_string(t) == name) return t;
  }
  return std::nullopt;
}

std::optional<Confinement> parse_confinement(std::string_view name) {
  for (Confinement c : {Confinement::kPaper, Confinement::kSpso}) {
    if (to_string(c) == name) return c;
  }
  return std::nullopt;
}

std::string_view to_string(Acquisition a) {
  switch (a) {
    case Acquisition::kUcb:
      return "ucb";
    case Acquisition::kEi:
      return "ei";
  }
  return "?";
}

std::optional<Acquisition> parse_acquisition(std::string_view name) {
  for (Acquisition a : {Acquisition::kUcb, Acquisition::kEi}) {
    if (to_string(a) == name) return a;
  }
  return std::nullopt;
}

std::string describe(const Params& p) {
  std::ostringstream out;
  out.precision(4);
  out << to_string(p.variant);
  switch (p.variant) {
    case Variant::kOriginal:
      out << " c1=" << p.c1 << " c2=" << p.c2;
      break;
    case Variant::kInertia:
      out << " w1=" << p.w << " lambda=" << p.w_damping;
      break;
    case Variant::kConstriction:
      out << " phi=" << p.c1 + p.c2 << " K=" << constriction_k(p.c1 + p.c2);
      break;
    case Variant::kSpso2006:
    case Variant::kSpso2011:
      out << " w=" << p.w << " c=" << p.c;
      break;
    case Variant::kSurrogate:
      out << " " << to_string(p.acquisition);
      if (p.acquisition == Acquisition::kUcb) {
        out << " kappa=" << p.kappa << " dcost=" << p.distance_cost;
      }
      break;
  }
  out << " n=" << p.swarm_size << " vmax=" << p.v_max_mm << " " << to_string(p.topology);
  if (p.remeasure) out << " remeasure";
  if (p.topology == Topology::kAdaptiveRandom) out << " K=" << p.informants;
  return out.str();
}

}  // namespace swarm::pso

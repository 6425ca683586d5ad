// Engine::snapshot() and Engine::restore(): the complete state as JSON, so that an optimizer
// that is killed and restarted continues bit-identically. Doubles survive the round trip exactly
// (nlohmann::json prints the shortest text that reads back to the same double); infinite costs
// (no sample yet) are written as null.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "swarm/core/error.hpp"
#include "swarm/pso/engine.hpp"
#include "swarm/pso/param_table.hpp"

namespace swarm::pso {
namespace {

constexpr const char* kFormat = "swarm-pso-engine/1";
constexpr const char* kWhere = "engine snapshot";

nlohmann::json vec(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }
nlohmann::json cost(double c) { return std::isfinite(c) ? nlohmann::json(c) : nlohmann::json(); }

[[noreturn]] void bad(const std::string& field, const std::string& problem) {
  throw_input_error(kWhere, field, problem);
}

const nlohmann::json& member(const nlohmann::json& obj, const std::string& key,
                             const std::string& path) {
  if (!obj.is_object() || !obj.contains(key)) bad(path + key, "is required");
  return obj.at(key);
}

double read_double(const nlohmann::json& obj, const std::string& key, const std::string& path) {
  const auto& j = member(obj, key, path);
  if (!j.is_number()) bad(path + key, "must be a number");
  return j.get<double>();
}

double read_cost(const nlohmann::json& obj, const std::string& key, const std::string& path) {
  const auto& j = member(obj, key, path);
  if (j.is_null()) return std::numeric_limits<double>::infinity();
  if (!j.is_number()) bad(path + key, "must be a number or null");
  return j.get<double>();
}

long long read_int(const nlohmann::json& obj, const std::string& key, const std::string& path) {
  const auto& j = member(obj, key, path);
  if (!j.is_number_integer()) bad(path + key, "must be a whole number");
  return j.get<long long>();
}

Eigen::Vector2d read_vec(const nlohmann::json& obj, const std::string& key,
                         const std::string& path) {
  const auto& j = member(obj, key, path);
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    bad(path + key, "must be [x, y]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

std::string read_string(const nlohmann::json& obj, const std::string& key,
                        const std::string& path) {
  const auto& j = member(obj, key, path);
  if (!j.is_string()) bad(path + key, "must be a string");
  return j.get<std::string>();
}

/// Whether a snapshot of `p` holds the key (the table's InSnapshot).
bool kept(const ParamKey& key, const Params& p) {
  switch (key.snapshot) {
    case InSnapshot::kAlways:
      return true;
    case InSnapshot::kIfVariantTakesIt:
      return key.variants.has(p.variant);
    case InSnapshot::kIfSet:
      return key.flag && p.*key.flag;
    case InSnapshot::kNever:
      return false;
  }
  return false;
}

nlohmann::json params_json(const Params& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const ParamKey& key : param_table()) {
    if (!kept(key, p)) continue;
    const std::string name(key.key);
    switch (key.type) {
      case ParamType::kChoice:
        j[name] = key.choice_of(p);
        break;
      case ParamType::kNumber:
        j[name] = p.*key.number;
        break;
      case ParamType::kInteger:
        j[name] = p.*key.integer;
        break;
      case ParamType::kFlag:
        j[name] = p.*key.flag;
        break;
    }
  }
  return j;
}

/// The parameters as params_json wrote them, the variant first (it decides which keys are there).
/// A key a snapshot of an older version lacks takes the value that version behaved like.
Params params_from(const nlohmann::json& j) {
  const std::string path = "params.";
  Params p;
  for (const ParamKey& key : param_table()) {
    const std::string name(key.key);
    if (key.snapshot == InSnapshot::kNever) continue;
    if (key.snapshot == InSnapshot::kIfVariantTakesIt && !key.variants.has(p.variant)) continue;
    if (!j.contains(name) && (key.snapshot == InSnapshot::kIfSet || key.before_key)) {
      if (key.before_key) p.*key.number = *key.before_key;
      continue;  // absent flags are off
    }
    switch (key.type) {
      case ParamType::kChoice:
        if (!key.set_choice(p, read_string(j, name, path))) bad(path + name, "unknown " + name);
        break;
      case ParamType::kNumber:
        p.*key.number = read_double(j, name, path);
        break;
      case ParamType::kInteger:
        p.*key.integer = static_cast<int>(read_int(j, name, path));
        break;
      case ParamType::kFlag:
        if (!member(j, name, path).is_boolean()) bad(path + name, "must be true or false");
        p.*key.flag = j.at(name).get<bool>();
        break;
    }
  }
  return p;
}

std::optional<StopReason> parse_stop(const std::string& s) {
  for (StopReason r : {StopReason::kRunning, StopReason::kStalled, StopReason::kIterationCap,
                       StopReason::kNoParticles}) {
    if (to_string(r) == s) return r;
  }
  return std::nullopt;
}

/// A particle mask as JSON: one unsigned number for swarms of up to 64 particles (the format of
/// before larger swarms), else an array of 64-bit words, particles 0-63 first.
nlohmann::json mask_json(const Mask& m, int n) {
  if (n <= 64) return m.word(0);
  nlohmann::json words = nlohmann::json::array();
  for (int i = 0; i < (n + 63) / 64; ++i) words.push_back(m.word(i));
  return words;
}

Mask read_mask(const nlohmann::json& j, const Mask& all, const std::string& field) {
  Mask m;
  if (j.is_number_unsigned()) {
    m.set_word(0, j.get<std::uint64_t>());
  } else if (j.is_array() && j.size() <= static_cast<std::size_t>(Mask::kWords)) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (!j[i].is_number_unsigned())
        bad(field, "must be an unsigned bit mask or an array of them");
      m.set_word(static_cast<int>(i), j[i].get<std::uint64_t>());
    }
  } else {
    bad(field, "must be an unsigned bit mask or an array of them");
  }
  return m & all;
}

}  // namespace

struct SnapshotAccess {
  static Engine blank() { return Engine(); }
  // The surrogate's state: every sample the model took (replayed on restore, which rebuilds the
  // model bit for bit), the iteration's reports so far and who was asked.
  static nlohmann::json surrogate(const Engine& e) {
    nlohmann::json samples = nlohmann::json::array();
    const GpModel& m = e.surrogate_.model();
    for (int i = 0; i < m.size(); ++i) {
      const auto& p = m.sample_positions()[static_cast<std::size_t>(i)];
      samples.push_back({p.x(), p.y(), -m.sample_values()[static_cast<std::size_t>(i)]});
    }
    nlohmann::json costs = nlohmann::json::array();
    for (double c : e.cost_) costs.push_back(cost(c));
    return {{"samples", std::move(samples)},
            {"costs", std::move(costs)},
            {"started", mask_json(e.started_mask_, e.n_)}};
  }
  static void restore_surrogate(Engine& e, const nlohmann::json& state) {
    const std::string path = "surrogate.";
    const auto& j = member(state, "surrogate", "");
    e.surrogate_.reset(e.params_, e.box_);
    const auto& samples = member(j, "samples", path);
    if (!samples.is_array()) bad(path + "samples", "must be an array of [x, y, cost]");
    for (const auto& s : samples) {
      if (!s.is_array() || s.size() != 3 || !s[0].is_number() || !s[1].is_number() ||
          !s[2].is_number()) {
        bad(path + "samples", "must be an array of [x, y, cost]");
      }
      e.surrogate_.add({s[0].get<double>(), s[1].get<double>()}, s[2].get<double>());
    }
    const auto& costs = member(j, "costs", path);
    if (!costs.is_array() || costs.size() != static_cast<std::size_t>(e.n_)) {
      bad(path + "costs", "must hold one cost per particle");
    }
    for (int k = 0; k < e.n_; ++k) {
      const auto& c = costs[static_cast<std::size_t>(k)];
      if (!c.is_null() && !c.is_number()) bad(path + "costs", "must be numbers or null");
      e.cost_[k] = c.is_null() ? std::numeric_limits<double>::infinity() : c.get<double>();
    }
    const auto& started = member(j, "started", path);
    e.started_mask_ = read_mask(started, e.all_mask_, path + "started");
  }
};

nlohmann::json Engine::snapshot() const {
  nlohmann::json particles = nlohmann::json::array();
  for (int k = 0; k < n_; ++k) {
    particles.push_back(
        {{"x", vec(x_[k])},
         {"v", vec(v_[k])},
         {"pbest", vec(p_[k])},
         {"pbest_cost", cost(pcost_[k])},
         {"target", vec(target_[k])},
         {"lost", !live(k)},
         {"awaiting", awaiting(k)},
         {"informants", mask_json(links_.informants_of[static_cast<std::size_t>(k)], n_)}});
    if (params_.remeasure) {
      auto& pj = particles.back();
      pj["pbest_sum"] = pbest_sum_[k];
      pj["pbest_count"] = pbest_count_[k];
      pj["confirming"] = confirming_.test(k);
      pj["candidate"] = vec(candidate_pos_[k]);
      pj["candidate_cost"] = cost(candidate_cost_[k]);
    }
  }
  nlohmann::json out = {
      {"format", kFormat},
      {"params", params_json(params_)},
      {"box", {{"lo", vec(box_.lo)}, {"hi", vec(box_.hi)}}},
      {"iteration", iteration_},
      {"completed_iterations", completed_},
      {"stall", stall_},
      {"w", w_},
      {"stop", to_string(stop_)},
      {"gbest",
       {{"cost", cost(gbest_cost_)}, {"position", vec(gbest_pos_)}, {"particle", gbest_index_}}},
      {"particles", std::move(particles)},
      {"rng", rng_.state()}};
  if (params_.variant == Variant::kSurrogate) out["surrogate"] = SnapshotAccess::surrogate(*this);
  return out;
}

Engine Engine::restore(const nlohmann::json& state) {
  if (!state.is_object()) bad("(top level)", "must be an object");
  if (read_string(state, "format", "") != kFormat) {
    bad("format", std::string("must be \"") + kFormat + "\"");
  }
  Engine e = SnapshotAccess::blank();
  e.params_ = params_from(member(state, "params", ""));
  const auto& box = member(state, "box", "");
  e.box_.lo = read_vec(box, "lo", "box.");
  e.box_.hi = read_vec(box, "hi", "box.");
  validate(e.params_, e.box_);
  e.n_ = e.params_.swarm_size;
  if (e.params_.variant == Variant::kConstriction) {
    e.k_factor_ = constriction_k(e.params_.c1 + e.params_.c2);
  }
  e.all_mask_ = Mask::first(e.n_);
  e.links_.informants_of.resize(static_cast<std::size_t>(e.n_));

  const auto& particles = member(state, "particles", "");
  if (!particles.is_array() || particles.size() != static_cast<std::size_t>(e.n_)) {
    bad("particles", "must be an array of swarm_size particles");
  }
  e.x_.resize(e.n_);
  e.v_.resize(e.n_);
  e.p_.resize(e.n_);
  e.target_.resize(e.n_);
  e.pcost_.resize(e.n_);
  e.cost_.resize(e.n_);
  e.pbest_sum_.assign(e.n_, 0.0);
  e.pbest_count_.assign(e.n_, 0);
  e.candidate_pos_.assign(e.n_, Eigen::Vector2d::Zero());
  e.candidate_cost_.assign(e.n_, std::numeric_limits<double>::infinity());
  for (int k = 0; k < e.n_; ++k) {
    const std::string path = "particles[" + std::to_string(k) + "].";
    const auto& pj = particles[static_cast<std::size_t>(k)];
    e.x_[k] = read_vec(pj, "x", path);
    e.v_[k] = read_vec(pj, "v", path);
    e.p_[k] = read_vec(pj, "pbest", path);
    e.pcost_[k] = read_cost(pj, "pbest_cost", path);
    e.target_[k] = read_vec(pj, "target", path);
    const auto& lost = member(pj, "lost", path);
    const auto& awaiting = member(pj, "awaiting", path);
    if (!lost.is_boolean()) bad(path + "lost", "must be true or false");
    if (!awaiting.is_boolean()) bad(path + "awaiting", "must be true or false");
    if (lost.get<bool>()) e.lost_mask_.set(k);
    if (awaiting.get<bool>()) e.awaiting_mask_.set(k);
    e.links_.informants_of[static_cast<std::size_t>(k)] =
        read_mask(member(pj, "informants", path), e.all_mask_, path + "informants");
    if (e.params_.remeasure) {
      e.pbest_sum_[k] = read_double(pj, "pbest_sum", path);
      e.pbest_count_[k] = static_cast<int>(read_int(pj, "pbest_count", path));
      const auto& confirming = member(pj, "confirming", path);
      if (!confirming.is_boolean()) bad(path + "confirming", "must be true or false");
      if (confirming.get<bool>()) e.confirming_.set(k);
      e.candidate_pos_[k] = read_vec(pj, "candidate", path);
      e.candidate_cost_[k] = read_cost(pj, "candidate_cost", path);
    }
  }
  e.iteration_ = static_cast<int>(read_int(state, "iteration", ""));
  e.completed_ = static_cast<int>(read_int(state, "completed_iterations", ""));
  e.stall_ = static_cast<int>(read_int(state, "stall", ""));
  e.w_ = read_double(state, "w", "");
  const auto stop = parse_stop(read_string(state, "stop", ""));
  if (!stop) bad("stop", "unknown stop reason");
  e.stop_ = *stop;
  const auto& gbest = member(state, "gbest", "");
  e.gbest_cost_ = read_cost(gbest, "cost", "gbest.");
  e.gbest_pos_ = read_vec(gbest, "position", "gbest.");
  e.gbest_index_ = static_cast<int>(read_int(gbest, "particle", "gbest."));
  if (e.gbest_index_ < -1 || e.gbest_index_ >= e.n_) bad("gbest.particle", "out of range");
  if (e.iteration_ < 0 || e.completed_ < -1 || e.stall_ < 0) {
    bad("iteration", "iteration, completed_iterations and stall must not be negative");
  }
  if ((e.awaiting_mask_ & e.lost_mask_).any())
    bad("particles", "a lost particle cannot be awaited");
  if (!e.rng_.set_state(read_string(state, "rng", ""))) bad("rng", "is not a generator state");
  e.started_mask_ = e.awaiting_mask_;
  if (e.params_.variant == Variant::kSurrogate) SnapshotAccess::restore_surrogate(e, state);
  return e;
}

}  // namespace swarm::pso

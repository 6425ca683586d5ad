#include "swarm/optimizer/state_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace swarm::optimizer {

bool save_state_file(const std::string& path, const swarm::msg::SwarmState& state) {
  nlohmann::json particles = nlohmann::json::array();
  for (const auto& p : state.particles()) {
    particles.push_back({{"robot_id", p.robot_id()},
                         {"alive", p.alive()},
                         {"lost_at_iteration", p.lost_at_iteration()}});
  }
  const nlohmann::json doc = {{"format", "swarm-optimizer-state/1"},
                              {"run_id", state.header().run_id().to_string()},
                              {"stamp_ns", state.header().stamp_ns()},
                              {"iteration", state.iteration()},
                              {"termination", static_cast<int>(state.termination())},
                              {"termination_detail", state.termination_detail().to_string()},
                              {"gbest_dbm", state.gbest_dbm()},
                              {"particles", particles},
                              {"engine_state", nlohmann::json::parse(state.engine_state_json())}};
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) return false;
    out << doc.dump() << '\n';
    out.flush();
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

std::optional<swarm::msg::SwarmState> load_state_file(const std::string& path,
                                                      std::string* problem) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json doc = nlohmann::json::parse(text.str());
    if (doc.at("format") != "swarm-optimizer-state/1") throw std::runtime_error("unknown format");
    swarm::msg::SwarmState s;
    s.header().run_id(doc.at("run_id").get<std::string>());
    s.header().stamp_ns(doc.at("stamp_ns").get<std::int64_t>());
    s.iteration(doc.at("iteration").get<std::uint32_t>());
    const int termination = doc.at("termination").get<int>();
    if (termination < static_cast<int>(swarm::msg::TERMINATION_RUNNING) ||
        termination > static_cast<int>(swarm::msg::TERMINATION_ABORTED)) {
      throw std::runtime_error("termination out of range");
    }
    s.termination(static_cast<swarm::msg::TerminationReason>(termination));
    s.termination_detail(doc.at("termination_detail").get<std::string>());
    const auto& g = doc.at("gbest_dbm");
    s.gbest_dbm(g.is_number() ? g.get<double>() : -HUGE_VAL);
    for (const auto& pj : doc.at("particles")) {
      swarm::msg::ParticleState p;
      p.robot_id(pj.at("robot_id").get<std::uint32_t>());
      p.alive(pj.at("alive").get<bool>());
      p.lost_at_iteration(pj.at("lost_at_iteration").get<std::uint32_t>());
      s.particles().push_back(p);
    }
    s.engine_state_json(doc.at("engine_state").dump());
    return s;
  } catch (const std::exception& e) {
    if (problem) *problem = path + ": " + e.what();
    return std::nullopt;
  }
}

}  // namespace swarm::optimizer

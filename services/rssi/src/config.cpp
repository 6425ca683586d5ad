#include "swarm/rssi/config.hpp"

#include <filesystem>

namespace swarm::rssi {

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names{"sim"};
  return names;
}

RssiServiceConfig default_config() {
  RssiServiceConfig c;
  c.world = world::default_world();
  return c;
}

RssiServiceConfig parse_config(const ConfigNode& root) {
  root.reject_unknown_keys({"backend", "noise_db", "samples", "quantize_dbm", "seed", "world",
                            "run_id", "domain"});
  RssiServiceConfig c;
  c.world = world::world_of(root, std::filesystem::path(root.source()).parent_path());
  c.backend = root.string("backend", std::string("sim"));
  bool known = false;
  for (const auto& b : known_backends()) known = known || b == c.backend;
  if (!known) root.fail("backend", "unknown backend (known: sim)");
  c.noise_db = root.number("noise_db", 0.0, 0.0, 100.0);
  c.samples = static_cast<int>(root.integer("samples", 1, 1, 1000));
  c.quantize_dbm = root.boolean("quantize_dbm", false);
  c.seed = static_cast<std::uint64_t>(root.integer("seed", 0, 0, INT64_MAX));
  c.domain = static_cast<int>(root.integer("domain", 0, 0, 232));
  c.run_id = root.string("run_id", std::string());
  return c;
}

}  // namespace swarm::rssi

#include "swarm/core/service_keys.hpp"

#include <vector>

namespace swarm {

ServiceKeys parse_service_keys(const ConfigNode& root) {
  ServiceKeys keys;
  keys.domain = static_cast<int>(root.integer("domain", 0, 0, kMaxDomainId));
  keys.run_id = root.string("run_id", std::string());
  return keys;
}

void reject_unknown_service_keys(const ConfigNode& root,
                                 std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> known(own);
  for (const char* shared : {"domain", "run_id", "world"}) known.emplace_back(shared);
  root.reject_unknown_keys(known);
}

}  // namespace swarm

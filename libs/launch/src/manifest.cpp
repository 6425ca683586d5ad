#include "swarm/launch/manifest.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <set>

#include "comma_list.hpp"
#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"

namespace swarm::launch {
namespace {

std::vector<std::string> host_names(const Manifest& m) {
  std::vector<std::string> names;
  for (const auto& h : m.hosts) names.push_back(h.name);
  return names;
}

bool is_ipv4(const std::string& text) {
  in_addr addr{};
  return inet_pton(AF_INET, text.c_str(), &addr) == 1;
}

}  // namespace

const ManifestHost* Manifest::find_host(const std::string& host) const {
  for (const auto& h : hosts) {
    if (h.name == host) return &h;
  }
  return nullptr;
}

std::string Manifest::discovery_server_locator() const {
  if (!discovery_server_host) return {};
  const auto* h = find_host(*discovery_server_host);
  return h ? h->address + ":" + std::to_string(discovery_server_port) : std::string();
}

Manifest load_manifest(const std::filesystem::path& file, const LaunchOverrides& overrides) {
  const ConfigNode root = ConfigNode::load_file(file);
  root.reject_unknown_keys(
      {"name", "description", "launch", "dds_profiles", "discovery_server", "security", "hosts"});
  const auto base_dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  Manifest m;
  m.path = file;
  m.name = root.string("name", std::string("lab"));
  m.launch = load_launch_file(base_dir / root.string("launch", std::nullopt), overrides);
  if (root.has("dds_profiles")) {
    m.dds_profiles = base_dir / root.string("dds_profiles", std::nullopt);
    if (!std::filesystem::is_regular_file(m.dds_profiles)) {
      root.fail("dds_profiles", "no such file: " + m.dds_profiles.string());
    }
  }
  if (root.has("security")) {
    m.security_dir = base_dir / root.string("security", std::nullopt);
    if (!std::filesystem::is_directory(m.security_dir)) {
      root.fail("security",
                "no such folder (make it with swarm-security init): " + m.security_dir.string());
    }
  }

  const ConfigNode hosts = root.child("hosts");
  if (!hosts.is_object() || hosts.size() == 0)
    root.fail("hosts", "must be an object naming at least one host");
  std::map<std::string, std::string> host_of_role;
  for (const auto& [name, value] : hosts.json().items()) {
    const ConfigNode h = hosts.child(name);
    h.reject_unknown_keys({"address", "services"});
    ManifestHost host;
    host.name = name;
    host.address = h.string("address", std::nullopt);
    if (!is_ipv4(host.address))
      h.fail("address", "must be an IPv4 address (got \"" + host.address + "\")");
    const auto services = h.elements("services");
    for (std::size_t i = 0; i < services.size(); ++i) {
      const auto& s = services[i].json();
      const std::string where = "hosts." + name + ".services[" + std::to_string(i) + "]";
      if (!s.is_string())
        throw_input_error(file.string(), where, "must be a service role (a string)");
      const std::string role = s.get<std::string>();
      if (!m.launch.find(role)) {
        std::vector<std::string> roles;
        for (const auto& e : m.launch.services) roles.push_back(e.role);
        throw_input_error(file.string(), where,
                          "is not a service of " + m.launch.path.string() +
                              " (its services: " + detail::comma_list(roles) + ")",
                          role);
      }
      const auto [it, fresh] = host_of_role.emplace(role, name);
      if (!fresh) {
        throw_input_error(file.string(), where, "is already on host " + it->second, role);
      }
      host.services.push_back(role);
    }
    m.hosts.push_back(std::move(host));
  }
  for (const auto& s : m.launch.services) {
    if (!host_of_role.count(s.role)) {
      throw_input_error(file.string(), "hosts",
                        "no host runs " + s.role + " of " + m.launch.path.string());
    }
  }

  if (root.has("discovery_server")) {
    const ConfigNode ds = root.child("discovery_server");
    ds.reject_unknown_keys({"host", "port"});
    m.discovery_server_host = ds.string("host", std::nullopt);
    if (!m.find_host(*m.discovery_server_host)) {
      ds.fail("host",
              "is not a host of this manifest (hosts: " + detail::comma_list(host_names(m)) + ")");
    }
    m.discovery_server_port = static_cast<int>(ds.integer("port", 11811, 1024, 65535));
  }
  return m;
}

HostPart host_part(const Manifest& manifest, const std::string& host) {
  const auto* h = manifest.find_host(host);
  if (!h) {
    throw_input_error(
        manifest.path.string(), "hosts",
        "has no host of this name (hosts: " + detail::comma_list(host_names(manifest)) + ")", host);
  }
  HostPart part;
  part.launch = manifest.launch;
  part.launch.services.clear();
  for (const auto& s : manifest.launch.services) {
    if (std::find(h->services.begin(), h->services.end(), s.role) != h->services.end()) {
      part.launch.services.push_back(s);
    } else {
      part.remote_roles.push_back(s.role);
    }
  }
  part.runs_discovery_server =
      manifest.discovery_server_host && *manifest.discovery_server_host == host;
  return part;
}

}  // namespace swarm::launch

#include "swarm/launch/lab_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <utility>
#include <vector>

#include "swarm/core/error.hpp"
#include "swarm/dds/participant.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::launch {
namespace {

/// The first `name` on $PATH, or empty.
std::filesystem::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const auto end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / name;
    if (!dirs.substr(start, end - start).empty() && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return {};
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Everything a child process writes to `pipe` until it closes it.
std::string read_all(FILE* pipe) {
  std::string output;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  return output;
}

/// The last line of `output` (a checker's one-line refusal after whatever it logged before).
std::string last_line(std::string output) {
  while (!output.empty() && output.back() == '\n') output.pop_back();
  const auto last = output.rfind('\n');
  return last == std::string::npos ? output : output.substr(last + 1);
}

}  // namespace

LabSetup lab_setup(const Manifest& manifest, const std::string& host, RunOptions base,
                   bool secured) {
  const HostPart part = host_part(manifest, host);
  LabSetup setup;
  setup.launch = part.launch;
  setup.options = std::move(base);
  if (setup.options.run_id.empty()) {
    // One host alone makes its own, as a launch file's run does. Hosts of a lab start on their
    // own and must agree: a default of the manifest and the seed repeated from run to run (the
    // second run's recording was refused), and an id of the time would differ between hosts.
    if (manifest.hosts.size() > 1) {
      throw_input_error("command line", "--run-id",
                        "is required with a manifest of several hosts: give every host of " +
                            manifest.path.string() +
                            " the same id, a new one for each run (for example --run-id " +
                            manifest.name + "-" + swarm::service::make_run_id("").substr(0, 15) +
                            ")");
    }
    setup.options.run_id = swarm::service::make_run_id(manifest.name + "-s" +
                                                       std::to_string(manifest.launch.world.seed));
  }
  setup.options.remote_roles = part.remote_roles;
  setup.options.launchers = static_cast<int>(manifest.hosts.size());
  setup.options.host = host;
  if (secured) {
    // Fast DDS 2.9.1 with DDS Security leaves a pair of participants unauthenticated for good, now
    // and then, when they find each other by multicast announcements: measured on three test
    // hosts (network namespaces), 5 of 33 secured searches never started or lost every robot,
    // against 0 of 24 when every participant announced itself by unicast to the hosts' addresses
    // (and to 127.0.0.1, for the services of its own host). It still hears multicast, so a
    // monitor elsewhere on the network is still found.
    std::string peers = "127.0.0.1";
    for (const auto& h : manifest.hosts) peers += "," + h.address;
    setup.env.emplace_back(swarm::dds::kPeersEnv, peers);
  }
  if (!manifest.dds_profiles.empty() && !secured) {
    setup.env.emplace_back("FASTRTPS_DEFAULT_PROFILES_FILE",
                           std::filesystem::absolute(manifest.dds_profiles).string());
  }
  const bool ds_profile =
      manifest.dds_profiles.filename().string().find("discovery-server") != std::string::npos;
  if (ds_profile && !manifest.discovery_server_host) {
    throw_input_error(
        manifest.path.string(), "discovery_server",
        "is required with the Discovery Server profile (else discovery would silently "
        "fall back to multicast)",
        manifest.dds_profiles.string());
  }
  if (manifest.discovery_server_host) {
    setup.env.emplace_back("ROS_DISCOVERY_SERVER", manifest.discovery_server_locator());
  }
  if (part.runs_discovery_server) {
    // fast-discovery-server is what `fastdds discovery` runs; started directly so that SIGTERM
    // reaches the server itself and not a Python wrapper that would leave it behind.
    const auto program = find_on_path("fast-discovery-server");
    if (program.empty()) {
      throw_input_error(manifest.path.string(), "discovery_server",
                        "this host runs the Discovery Server but fast-discovery-server (package "
                        "fastdds-tools) is not installed");
    }
    ChildSpec ds;
    ds.role = "discovery-server";
    ds.program = program;
    const auto* h = manifest.find_host(host);
    ds.args = {"-i", "0", "-l", h->address, "-p", std::to_string(manifest.discovery_server_port)};
    ds.log_file = setup.launch.output_dir / setup.options.run_id / "logs" / "discovery-server.log";
    setup.options.helpers.push_back(ds);
  }
  return setup;
}

void check_secure_manifest(const Manifest& manifest, const std::filesystem::path& security_dir) {
  if (manifest.discovery_server_host) {
    throw_input_error(
        manifest.path.string(), "discovery_server",
        "a secured run with a Discovery Server is not supported (fast-discovery-server "
        "has no certificate); use lab-multicast.xml or drop the security");
  }
  // swarm-security writes "made by swarm-security from <base profile>" into every profile.
  const auto launch_profile = security_dir / "profiles" / "launch.xml";
  std::ifstream in(launch_profile);
  std::string line, base;
  while (std::getline(in, line) && base.empty()) {
    const auto at = line.find("made by swarm-security from ");
    if (at != std::string::npos) {
      base = line.substr(at + 28);
      base = base.substr(0, base.find(" -->"));
    }
  }
  const auto wanted = manifest.dds_profiles.empty() ? std::string("loopback.xml")
                                                    : manifest.dds_profiles.filename().string();
  if (std::filesystem::path(base).filename() != wanted) {
    throw_input_error(launch_profile.string(), "",
                      "secure profiles made over " +
                          (base.empty() ? std::string("an unknown profile") : base) + ", but " +
                          manifest.path.string() + " runs on " + wanted +
                          " (run: swarm-security profiles DIR --base <that profile>)");
  }
}

std::map<std::string, std::filesystem::path> secure_profiles(const std::filesystem::path& dir,
                                                             int domain) {
  // The checker is swarm-security beside this program; it prints one line naming the bad file.
  const auto checker = own_bin_dir() / "swarm-security";
  const std::string command = quoted(checker.string()) + " check " + quoted(dir.string()) +
                              " --domain " + std::to_string(domain) + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw_input_error(dir.string(), "", "cannot run " + checker.string());
  const std::string output = read_all(pipe);
  if (::pclose(pipe) != 0) throw swarm::InputError("secured run refused: " + last_line(output));
  std::map<std::string, std::filesystem::path> profiles;
  for (const auto& e : std::filesystem::directory_iterator(dir / "profiles")) {
    if (e.path().extension() == ".xml")
      profiles[e.path().stem().string()] = std::filesystem::absolute(e.path());
  }
  return profiles;
}

void verify_secure_profiles(const std::map<std::string, std::filesystem::path>& profiles,
                            int domain) {
  // One process per profile, all at once: the roles' profiles share their profile and transport
  // names, so one process could not load two of them (that clash is what this looks for).
  const auto self = own_bin_dir() / "swarm-launch";
  std::vector<std::pair<std::string, FILE*>> checks;
  for (const auto& [role, file] : profiles) {
    const std::string command = quoted(self.string()) + " " + kCheckProfileOption + " " +
                                quoted(file.string()) + " --domain " + std::to_string(domain) +
                                " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) throw_input_error(file.string(), "", "cannot run " + self.string());
    checks.emplace_back(role, pipe);
  }
  std::string refused;
  for (auto& [role, pipe] : checks) {
    const std::string output = read_all(pipe);
    if (::pclose(pipe) != 0 && refused.empty()) {
      refused = last_line(output);
      if (refused.empty()) refused = "the check of role " + role + "'s profile failed";
    }
  }
  if (!refused.empty()) throw swarm::InputError("secured run refused: " + refused);
}

void check_secure_profile(const std::filesystem::path& file, int domain) {
  swarm::dds::ParticipantOptions po;
  po.domain_id = domain;
  po.name = "swarm-launch-profile-check";
  po.profiles_file = file;
  po.require_security = true;
  // Unseen by the run: a participant that announced itself and vanished again just before the
  // services start would only give every other participant a handshake to abandon.
  po.discovery = false;
  swarm::dds::Participant participant(po);  // throws InputError naming the file, or is secured
}

}  // namespace swarm::launch

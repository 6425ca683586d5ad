#pragma once
// What swarm-launch needs to run one host's part of a lab manifest, and to secure a run: the run
// options (run id, the other hosts' roles, the discovery server as a helper process), the process
// environment every DDS participant of the host must see, and the per-role secure profiles.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "swarm/launch/manifest.hpp"
#include "swarm/launch/run.hpp"

namespace swarm::launch {

struct LabSetup {
  LaunchFile launch;  ///< this host's services only
  RunOptions options;
  std::vector<std::pair<std::string, std::string>> env;  ///< set before any participant exists
};

/// The setup for `host` of `manifest`; `base` carries domain, log level, run id. InputError (naming
/// the manifest) for an unknown host, a Discovery Server profile without a discovery_server, and
/// (naming --run-id) no run id for a manifest of several hosts; one host alone gets a fresh one.
/// `secured`: the run's participants take their transport from their roles' secure profiles, so
/// the manifest's profile is not made the default profiles file (Fast DDS would load both, and
/// the second's transport and participant profile would clash with the first's).
LabSetup lab_setup(const Manifest& manifest, const std::string& host, RunOptions base,
                   bool secured = false);

/// A manifest's run secured with `security_dir`: its profiles must be made over the manifest's DDS
/// profile (else the hosts would not find each other), and a Discovery Server cannot be secured
/// yet. InputError naming the manifest and the profile otherwise.
void check_secure_manifest(const Manifest& manifest, const std::filesystem::path& security_dir);

/// The secure profile of every role of a swarm-security folder ("launch" included), after
/// `swarm-security check DIR --domain D` accepted it. Any problem (missing file, expired or wrongly
/// signed certificate, permissions that do not match the governance) is an InputError carrying the
/// checker's message, which names the file: a run is never silently started unsecured.
std::map<std::string, std::filesystem::path> secure_profiles(const std::filesystem::path& dir,
                                                             int domain);

/// swarm-launch's option (hidden from --help) that runs check_secure_profile in a process of its
/// own.
inline constexpr const char* kCheckProfileOption = "--check-dds-profile";

/// Every profile of `profiles` makes a secured participant on `domain`: each is tried in a
/// swarm-launch process of its own (kCheckProfileOption), before any service starts. The first
/// refusal is an InputError carrying that process's one line (the profile file and Fast DDS's
/// error).
void verify_secure_profiles(const std::map<std::string, std::filesystem::path>& profiles,
                            int domain);

/// Creates and deletes a participant from `file` that must be secured (participant.hpp): an
/// XML profile error, a security plugin that does not start, or a participant without the three
/// plugins is an InputError naming the file.
void check_secure_profile(const std::filesystem::path& file, int domain);

}  // namespace swarm::launch

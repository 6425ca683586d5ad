#include "swarm/launch/run.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "swarm/core/error.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/endpoints.hpp"
#include "swarm/launch/launcher_lease.hpp"
#include "swarm/launch/pictures.hpp"
#include "swarm/launch/supervisor.hpp"
#include "swarm/service/cli.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/launcher_watch.hpp"
#include "swarm/world/strongest_spot.hpp"

namespace swarm::launch {
namespace {

using namespace std::chrono_literals;

/// What the launcher hears on the bus, filled in by DDS threads.
struct Observed {
  std::mutex mutex;
  std::map<std::string, swarm::msg::ServiceHealth> health;  // by service name
  std::optional<swarm::msg::SwarmState> state;
  std::map<std::uint32_t, swarm::msg::RobotStatus> robots;
  std::optional<swarm::msg::Belief> belief;  // the newest iteration's
  /// Raw readings per sample (kept + rejected), by (robot, iteration, walk point): a sample heard
  /// twice counts once.
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint16_t>, long> readings;
  std::optional<std::int64_t> first_sim_ns, last_sim_ns;  // the sim clock's ticks
};

std::string level_name(swarm::msg::HealthLevel l) {
  switch (l) {
    case swarm::msg::HEALTH_OK:
      return "ok";
    case swarm::msg::HEALTH_WARN:
      return "WARN";
    case swarm::msg::HEALTH_ERROR:
      return "ERROR";
    case swarm::msg::HEALTH_STOPPING:
      return "stopping";
  }
  return "?";
}

std::string termination_name(swarm::msg::TerminationReason t) {
  switch (t) {
    case swarm::msg::TERMINATION_RUNNING:
      return "running";
    case swarm::msg::TERMINATION_STALLED:
      return "stalled";
    case swarm::msg::TERMINATION_MAX_ITERATIONS:
      return "max_iterations";
    case swarm::msg::TERMINATION_NO_ROBOTS:
      return "no_robots";
    case swarm::msg::TERMINATION_ABORTED:
      return "aborted";
  }
  return "?";
}

std::string tail_of(const std::filesystem::path& file, std::size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) {
    out += "    " + all[i] + "\n";
  }
  return out;
}

// The run id and its folder. A generated id's folder is created here, atomically, so that two
// launchers that start in the same second on one output folder can never share one (a collision
// of the random part just draws again); a given id (a lab's, the same on every host) is used as is.
void claim_run_dir(const LaunchFile& launch, const RunOptions& options, RunResult& result) {
  std::filesystem::create_directories(launch.output_dir);
  if (!options.run_id.empty()) {
    result.run_id = options.run_id;
    result.run_dir = launch.output_dir / result.run_id;
    return;
  }
  for (int attempt = 0; attempt < 16; ++attempt) {
    result.run_id =
        swarm::service::make_run_id(launch.name + "-s" + std::to_string(launch.world.seed));
    result.run_dir = launch.output_dir / result.run_id;
    if (std::filesystem::create_directory(result.run_dir)) return;
  }
  throw swarm::dds::DdsError("cannot claim a run folder in " + launch.output_dir.string());
}

}  // namespace

nlohmann::json RunResult::to_json() const {
  nlohmann::json lost = nlohmann::json::array();
  for (auto id : lost_robots) lost.push_back(id);
  const auto or_null = [](const auto& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
  };
  nlohmann::json j = {
      {"run_id", run_id},
      {"completed", completed},
      {"termination", termination},
      {"termination_detail", termination_detail},
      {"gbest_dbm", or_null(gbest_dbm)},
      {"source_estimate_mm", source_estimate_mm
                                 ? nlohmann::json{source_estimate_mm->x(), source_estimate_mm->y()}
                                 : nlohmann::json(nullptr)},
      {"iterations", or_null(iterations)},
      {"no_result_reason",
       no_result_reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(no_result_reason)},
      {"distance_mm", distance_mm},
      {"wall_s", wall_s},
      {"field_max_dbm", field_max_dbm},
      {"strongest_reachable", strongest_reachable
                                  ? nlohmann::json{{"dbm", strongest_reachable->dbm},
                                                   {"x_mm", strongest_reachable->at_mm.x()},
                                                   {"y_mm", strongest_reachable->at_mm.y()}}
                                  : nlohmann::json(nullptr)},
      {"field_at_estimate_dbm", or_null(field_at_estimate_dbm)},
      {"estimate_error_mm", or_null(estimate_error_mm)},
      {"readings", or_null(readings)},
      {"sim_duration_s", or_null(sim_duration_s)},
      {"lost_robots", lost},
      {"recording", recording.string()},
      {"trajectories_svg", trajectories_svg.string()},
      {"gbest_svg", gbest_svg.string()}};
  // A recorder asked for "format": "mcap" or "both" writes recording.mcap beside recording.sqlite.
  auto mcap = recording;
  if (!recording.empty() && std::filesystem::exists(mcap.replace_extension(".mcap"))) {
    j["recording_mcap"] = mcap.string();
  }
  return j;
}

std::string RunResult::summary() const {
  std::ostringstream out;
  out << "run:              " << run_id << "\n"
      << "result:           " << termination
      << (termination_detail.empty() ? "" : " (" + termination_detail + ")") << "\n";
  if (source_estimate_mm && gbest_dbm && iterations) {
    out << "source estimate:  (" << source_estimate_mm->x() << ", " << source_estimate_mm->y()
        << ") mm\n"
        << "Gbest:            " << *gbest_dbm << " dBm (field maximum " << field_max_dbm
        << " dBm)\n"
        << "iterations:       " << *iterations << "\n";
    if (field_at_estimate_dbm && estimate_error_mm) {
      out << "truth:            " << *field_at_estimate_dbm << " dBm at the estimate, "
          << *estimate_error_mm << " mm from the strongest spot";
      if (strongest_reachable) {
        out << " a robot can reach (" << strongest_reachable->dbm << " dBm at ("
            << strongest_reachable->at_mm.x() << ", " << strongest_reachable->at_mm.y() << ") mm)";
      }
      out << "\n";
    }
    if (readings) {
      out << "readings:         " << *readings;
      if (sim_duration_s) out << " in " << *sim_duration_s << " s simulated";
      out << "\n";
    }
  } else {
    out << "source estimate:  none (" << no_result_reason << ")\n";
  }
  out << "distance driven:  " << distance_mm << " mm (all robots)\n"
      << "wall time:        " << wall_s << " s\n";
  if (!lost_robots.empty()) {
    out << "lost robots:     ";
    for (auto id : lost_robots) out << " " << id;
    out << "\n";
  }
  out << "recording:        " << recording.string() << "\n"
      << "pictures:         " << trajectories_svg.string() << ", " << gbest_svg.string() << "\n"
      << "logs:             " << (run_dir / "logs").string() << "\n";
  return out.str();
}

namespace {

// The dashboard reads as the monitor role in a secured run; it prints its URL, and a port in use
// ends the start-up like any service that exits (with its log line).
ChildSpec dashboard_spec(const RunOptions& options, const std::filesystem::path& bin,
                         const std::filesystem::path& run_dir) {
  ChildSpec spec;
  spec.role = "dashboard";
  spec.program = bin / "swarm-dashboard";
  spec.args = {"--port",      std::to_string(*options.dashboard_port),
               "--domain",    std::to_string(options.domain),
               "--log-level", options.log_level};
  if (const auto it = options.dds_profiles.find("monitor"); it != options.dds_profiles.end()) {
    spec.args.push_back("--dds-profiles");
    spec.args.push_back(it->second.string());
  }
  spec.log_file = run_dir / "logs" / "dashboard.log";
  if (!std::filesystem::exists(spec.program)) {
    throw swarm::dds::DdsError("program not found: " + spec.program.string());
  }
  return spec;
}

/// One run of a launch file (or one host's part of a manifest): the launcher's view of the bus,
/// the services it supervises, and the result it reports. run() is the whole life of the run:
/// start in order, watch until the search ends, stop in order, collect the result.
class LaunchSession {
 public:
  LaunchSession(const LaunchFile& launch, const RunOptions& options)
      : launch_(launch),
        options_(options),
        started_(std::chrono::steady_clock::now()),
        result_(prepare_result(launch, options)),
        participant_(participant_options(options)),
        health_reader_(
            participant_, swarm::dds::topics::kHealth,
            [this](const swarm::msg::ServiceHealth& h, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(h.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              seen_.health[h.service().to_string()] = h;
            }),
        state_reader_(
            participant_, swarm::dds::topics::kSwarmState,
            [this](const swarm::msg::SwarmState& s, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(s.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              seen_.state = s;
            }),
        status_reader_(
            participant_, swarm::dds::topics::kRobotStatus,
            [this](const swarm::msg::RobotStatus& s, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(s.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              seen_.robots[s.robot_id()] = s;
            }),
        belief_reader_(
            participant_, swarm::dds::topics::kBelief,
            [this](const swarm::msg::Belief& b, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(b.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              if (!seen_.belief || b.iteration() >= seen_.belief->iteration()) seen_.belief = b;
            }),
        rssi_reader_(
            participant_, swarm::dds::topics::kRssi,
            [this](const swarm::msg::RssiSample& r, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(r.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              seen_.readings[{r.robot_id(), r.iteration(), r.walk_point()}] =
                  r.sample_count() + r.rejected_count();
            }),
        clock_reader_(
            participant_, swarm::dds::topics::kClock,
            [this](const swarm::msg::ClockTick& t, const eprosima::fastdds::dds::SampleInfo&) {
              if (!ours(t.header())) return;
              std::lock_guard<std::mutex> lock(seen_.mutex);
              if (!seen_.first_sim_ns) seen_.first_sim_ns = t.sim_time_ns();
              seen_.last_sim_ns =
                  std::max(seen_.last_sim_ns.value_or(t.sim_time_ns()), t.sim_time_ns());
            }),
        run_config_writer_(participant_, swarm::dds::topics::kRunConfig),
        supervisor_(supervisor_env(launch, options)),
        bin_(own_bin_dir()) {}

  RunResult run() {
    // The launchers of a lab run watch each other (launcher_lease.hpp); one alone needs no lease:
    // its services stop with it by the kernel's parent-death signal.
    if (options_.launchers > 1) start_lease();
    for (const auto& helper : options_.helpers) supervisor_.start(helper);
    if (options_.dashboard_port) {
      supervisor_.start(dashboard_spec(options_, bin_, result_.run_dir));
    }
    if (start_services()) watch();
    if (swarm::Shutdown::requested() && result_.termination.empty()) {
      abort_with("stopped by a signal");
    }
    stop_services();
    collect_result();
    result_.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    draw_pictures();
    return result_;
  }

 private:
  static RunResult prepare_result(const LaunchFile& launch, const RunOptions& options) {
    RunResult result;
    claim_run_dir(launch, options, result);
    result.field_max_dbm = launch.world.field->max_dbm();
    if (launch.world.obstacles->floor()) {
      result.strongest_reachable = swarm::world::strongest_spot_of(launch.world);
    }
    std::filesystem::create_directories(result.run_dir / "config");
    std::filesystem::create_directories(result.run_dir / "logs");
    result.recording = result.run_dir / "recording.sqlite";
    return result;
  }

  // The launcher's own view of the bus.
  static swarm::dds::ParticipantOptions participant_options(const RunOptions& options) {
    swarm::dds::ParticipantOptions po;
    po.domain_id = options.domain;
    po.name = "swarm-launch";
    po.require_security = options.secured;
    if (const auto it = options.dds_profiles.find("launch"); it != options.dds_profiles.end()) {
      po.profiles_file = it->second;
    }
    return po;
  }

  // The swarm state's readers that must see every iteration: each host's launcher, the recorder
  // (wherever it runs) and this host's dashboard. The optimizer waits for them before it starts.
  static std::vector<std::string> supervisor_env(const LaunchFile& launch,
                                                 const RunOptions& options) {
    const auto& remote = options.remote_roles;
    const bool records = launch.find("recorder") ||
                         std::find(remote.begin(), remote.end(), "recorder") != remote.end();
    const int state_readers =
        options.launchers + (records ? 1 : 0) + (options.dashboard_port ? 1 : 0);
    return {"SWARM_DOMAIN=" + std::to_string(options.domain),
            std::string(swarm::service::kStateReadersEnv) + "=" + std::to_string(state_readers),
            std::string("SWARM_SECURE=") + (options.secured ? "1" : "0")};
  }

  bool ours(const swarm::msg::RunHeader& header) const {
    return header.run_id().to_string() == result_.run_id;
  }

  std::filesystem::path log_of(const std::string& role) const {
    return result_.run_dir / "logs" / (role + ".log");
  }

  ChildSpec spec_for(const ServiceEntry& s) const {
    const auto config_file = result_.run_dir / "config" / (s.role + ".json");
    std::ofstream(config_file)
        << service_config(launch_, s, result_.run_id, options_.domain).dump(2) << '\n';
    ChildSpec spec;
    spec.role = s.role;
    spec.program = bin_ / s.program();
    spec.args = {"--config",     config_file.string(), "--run-id",
                 result_.run_id, "--domain",           std::to_string(options_.domain),
                 "--log-level",  options_.log_level};
    if (const auto it = options_.dds_profiles.find(s.role); it != options_.dds_profiles.end()) {
      spec.args.push_back("--dds-profiles");
      spec.args.push_back(it->second.string());
    }
    if (s.role == "recorder") {
      spec.args.push_back("--output");
      spec.args.push_back(result_.recording.string());
    }
    spec.log_file = log_of(s.role);
    spec.restart = s.restart;
    spec.max_restarts = s.max_restarts;
    if (!std::filesystem::exists(spec.program)) {
      throw swarm::dds::DdsError("program not found: " + spec.program.string());
    }
    return spec;
  }

  void abort_with(const std::string& why) {
    result_.termination = "aborted: " + why;
    spdlog::error("{}", why);
  }

  // The roles of `roles` that have not published health for this run yet.
  std::vector<std::string> not_ready(const std::vector<std::string>& roles) {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    std::vector<std::string> missing;
    for (const auto& r : roles) {
      if (!seen_.health.count(r)) missing.push_back(r);
    }
    return missing;
  }

  // Waits until every role in `roles` has published health for this run; false (and the reason
  // in the result) when one dies or the timeout passes.
  bool wait_ready(const std::vector<std::string>& roles, double timeout_s) {
    const auto end =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                               std::chrono::duration<double>(timeout_s));
    while (std::chrono::steady_clock::now() < end && !swarm::Shutdown::requested()) {
      for (const auto& e : supervisor_.poll()) {
        if (e.gave_up) {
          abort_with(e.role + " exited with code " + std::to_string(e.exit_code) +
                     " during start-up; its log:\n" + tail_of(log_of(e.role), 8));
          return false;
        }
      }
      if (not_ready(roles).empty()) return true;
      if (another_launcher_lost()) return false;
      std::this_thread::sleep_for(10ms);
    }
    if (!swarm::Shutdown::requested()) {
      abort_with("services did not report healthy within the start-up timeout:" +
                 joined(not_ready(roles)));
    }
    return false;
  }

  static std::string joined(const std::vector<std::string>& names) {
    std::string l;
    for (const auto& n : names) l += " " + n;
    return l;
  }

  // Start order: the recorder, the devices and the planner together, then, once every one of
  // them reports healthy, the optimizer, whose first targets start the search: the recorder is up
  // before anything of the search is published (what the others publish before it, it gets from
  // the transient-local history, or it is a pose of robots at rest). A host's part of a manifest:
  // the optimizer starts the search once the other hosts' services are up; the hosts without it
  // only run their services until the search ends. False when the start failed (result says why).
  bool start_services() {
    std::vector<std::string> devices;
    for (const char* role : {"recorder", "localization", "gateway", "rssi", "planner"}) {
      if (const auto* s = launch_.find(role)) {
        supervisor_.start(spec_for(*s));
        devices.push_back(role);
      }
    }
    if (!devices.empty() && !wait_ready(devices, options_.startup_timeout_s)) return false;
    const bool starts_search = launch_.find("optimizer") || options_.remote_roles.empty();
    if (!starts_search) {
      spdlog::info(
          "run {} on domain {}: {} service(s) of this host started; the optimizer's host starts "
          "the search",
          result_.run_id, options_.domain, launch_.services.size());
      return true;
    }
    std::vector<std::string> remote;
    for (const auto& r : options_.remote_roles) {
      if (r != "optimizer") remote.push_back(r);
    }
    if (!remote.empty()) {
      spdlog::info("waiting up to {:.0f} s for the other hosts' services on domain {}:{}",
                   options_.remote_timeout_s, options_.domain, joined(remote));
      if (!wait_ready(remote, options_.remote_timeout_s)) {
        // Hosts on different domains, or secured and unsecured hosts, never see each other.
        if (result_.termination.find("did not report healthy") != std::string::npos) {
          result_.termination += " (every host must run the same --run-id on domain " +
                                 std::to_string(options_.domain) + ", all with --secure or none)";
        }
        return false;
      }
    }
    publish_run_config();
    if (const auto* opt = launch_.find("optimizer")) supervisor_.start(spec_for(*opt));
    spdlog::info("run {} started on domain {}: {} service(s), {} robot(s)", result_.run_id,
                 options_.domain, launch_.services.size(), launch_.world.robots.size());
    return true;
  }

  // The run's provenance, for the recording: seed, software, host, the launch file as given and
  // the world as resolved.
  void publish_run_config() {
    swarm::msg::RunConfig rc;
    rc.header().stamp_ns(swarm::service::wall_ns());
    rc.header().run_id(result_.run_id);
    rc.seed(launch_.world.seed);
    rc.software_version(swarm::service::software_version());
    rc.git_commit(swarm::service::git_revision());
    char host[64] = {0};
    gethostname(host, sizeof host - 1);
    rc.host(host);
    nlohmann::json provenance = launch_.raw;
    provenance["resolved_world"] = launch_.world_json;
    // The sensor as it reads in this run (--noise included), and whether the world's field is
    // the truth the run is judged by (the dashboard shows the field at the estimate then).
    provenance["sim_sensing"] = launch_.sim_sensing;
    if (const ServiceEntry* rssi = launch_.find("rssi"); rssi && rssi->config.contains("sensor")) {
      provenance["rssi_sensor"] = rssi->config["sensor"];
    }
    rc.config_json(provenance.dump());
    run_config_writer_.write(rc);
  }

  // Restarts are logged; a service that gave up (other than the optimizer's clean exit) ends the
  // run. False then.
  bool children_fine() {
    for (const auto& e : supervisor_.poll()) {
      if (e.restarted) {
        spdlog::warn("{} exited (code {}); restarted as the launch file allows", e.role,
                     e.exit_code);
      } else if (e.gave_up && !(e.role == "optimizer" && e.exit_code == 0)) {
        abort_with(e.role + " exited with code " + std::to_string(e.exit_code) +
                   "; stopping the run. Its log:\n" + tail_of(log_of(e.role), 8));
        return false;
      }
    }
    return true;
  }

  // A secured lab whose permissions were made before the launcher's lease (the launch role could
  // only publish the run configuration) refuses the lease's writer: the run goes on without it.
  void start_lease() {
    try {
      lease_.emplace(participant_, result_.run_id, options_.host);
    } catch (const swarm::dds::DdsError& e) {
      spdlog::warn(
          "no launcher lease ({}): this host's services will not stop when another host's "
          "launcher dies; a secured lab needs its permissions made again (swarm-security init)",
          e.what());
    }
  }

  // A lab run ends when one of its launchers dies (killed, say): this host's services are
  // stopped as on Ctrl-C, so its gateway halts every robot instead of driving on alone.
  bool another_launcher_lost() {
    const auto host = lease_ ? lease_->lost() : std::nullopt;
    if (!host) return false;
    abort_with("the launcher of host " + *host + " is gone (no lease renewal for " +
               std::to_string(kLeaseDuration.count()) + " ms): stopping this host's services");
    return true;
  }

  // The latest swarm state; health changes are logged on the way (a first OK is not news).
  std::optional<swarm::msg::SwarmState> look() {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    for (const auto& [name, h] : seen_.health) {
      auto it = last_level_.find(name);
      if (it == last_level_.end() || it->second != h.level()) {
        if (it != last_level_.end() || h.level() != swarm::msg::HEALTH_OK) {
          spdlog::info("health: {} {} ({})", name, level_name(h.level()), h.message());
        }
        last_level_[name] = h.level();
      }
    }
    return seen_.state;
  }

  static void log_iteration(const swarm::msg::SwarmState& state) {
    int live = 0;
    for (const auto& p : state.particles()) live += p.alive() ? 1 : 0;
    spdlog::info(
        "iteration {:3d}  gbest {:7.2f} dBm at ({:6.0f}, {:6.0f}) mm  stall {:2d}  robots {}/{}",
        state.iteration(), state.gbest_dbm(), state.gbest().x_mm(), state.gbest().y_mm(),
        state.stall_count(), live, state.particles().size());
  }

  // Watches until the optimizer reports the end of the search, a service fails, the run's
  // timeout passes or a signal comes.
  void watch() {
    std::uint32_t last_iteration = UINT32_MAX;
    const auto deadline = started_ + std::chrono::duration_cast<std::chrono::nanoseconds>(
                                         std::chrono::duration<double>(launch_.timeout_s));
    while (!swarm::Shutdown::requested() && children_fine()) {
      const auto state = look();
      if (state && state->iteration() != last_iteration) {
        last_iteration = state->iteration();
        log_iteration(*state);
      }
      if (state && state->termination() != swarm::msg::TERMINATION_RUNNING) {
        result_.completed = true;
        result_.termination = termination_name(state->termination());
        result_.termination_detail = state->termination_detail();
        return;
      }
      if (another_launcher_lost()) return;
      if (std::chrono::steady_clock::now() > deadline) {
        abort_with("the run did not finish within timeout_s = " +
                   std::to_string(launch_.timeout_s) + " s");
        return;
      }
      std::this_thread::sleep_for(10ms);
    }
  }

  // The optimizer first (it has published the final state), then the others together (each
  // stops on its own; the gateway halts its robots), the recorder last: a service's reliable
  // writers wait, on the way out, until their last samples are acknowledged
  // (dds::delete_writer_delivered), so once those have exited the recorder holds everything.
  void stop_services() {
    if (lease_) lease_->stopping();  // the other hosts' launchers: an orderly end, no loss
    supervisor_.stop("optimizer", 3s);
    supervisor_.stop_together({"planner", "rssi", "gateway", "localization"}, 3s);
    supervisor_.stop("recorder", 5s);
    if (options_.dashboard_port) supervisor_.stop("dashboard", 3s);  // last: the page saw the end
  }

  // The search's figures from the last swarm state, the distance from the robots' statuses.
  void collect_result() {
    std::lock_guard<std::mutex> lock(seen_.mutex);
    if (!seen_.state) {
      result_.no_result_reason = "the optimizer published no swarm state for this run";
    } else {
      result_.gbest_dbm = seen_.state->gbest_dbm();
      result_.source_estimate_mm =
          Eigen::Vector2d(seen_.state->gbest().x_mm(), seen_.state->gbest().y_mm());
      result_.iterations = static_cast<int>(seen_.state->iteration());
      for (const auto& p : seen_.state->particles()) {
        if (!p.alive()) result_.lost_robots.push_back(p.robot_id());
      }
      // The search's own estimate of the source (the surrogate's is its model's, not Gbest).
      if (seen_.belief) {
        result_.source_estimate_mm =
            Eigen::Vector2d(seen_.belief->estimate().x_mm(), seen_.belief->estimate().y_mm());
      }
      judge_by_truth();
    }
    for (const auto& [id, s] : seen_.robots) result_.distance_mm += s.total_distance_mm();
  }

  /// With simulated sensing the world's field is the truth: the field at the estimate, the
  /// estimate's distance from its strongest spot, the readings taken and the simulated duration
  /// (the sim clock's span, plus the readings' time, which the sim sensor does not spend: one
  /// stop per iteration, robots reading at once). Caller holds seen_.mutex.
  void judge_by_truth() {
    if (!launch_.sim_sensing || !result_.source_estimate_mm) return;
    const auto judged = field::judge_estimate(
        *launch_.world.field,
        result_.strongest_reachable.value_or(field::strongest_spot(*launch_.world.field)),
        *result_.source_estimate_mm);
    result_.field_at_estimate_dbm = judged.field_dbm;
    result_.estimate_error_mm = judged.error_mm;
    long readings = 0;
    for (const auto& [key, n] : seen_.readings) readings += n;
    result_.readings = readings;
    if (seen_.first_sim_ns && result_.iterations) {
      result_.sim_duration_s =
          static_cast<double>(*seen_.last_sim_ns - *seen_.first_sim_ns) * 1e-9 +
          (*result_.iterations + 1) * launch_.stop_seconds;
    }
  }

  void draw_pictures() {
    if (!std::filesystem::exists(result_.recording)) return;
    try {
      const auto pictures =
          draw_run_pictures(launch_.world, result_.recording, result_.run_id, result_.run_dir);
      result_.trajectories_svg = pictures.trajectories;
      result_.gbest_svg = pictures.gbest;
    } catch (const std::exception& e) {
      spdlog::warn("pictures not drawn: {}", e.what());
    }
  }

  const LaunchFile& launch_;
  const RunOptions& options_;
  const std::chrono::steady_clock::time_point started_;
  RunResult result_;
  swarm::dds::Participant participant_;
  Observed seen_;
  swarm::dds::Reader<swarm::msg::ServiceHealth> health_reader_;
  swarm::dds::Reader<swarm::msg::SwarmState> state_reader_;
  swarm::dds::Reader<swarm::msg::RobotStatus> status_reader_;
  swarm::dds::Reader<swarm::msg::Belief> belief_reader_;
  swarm::dds::Reader<swarm::msg::RssiSample> rssi_reader_;
  swarm::dds::Reader<swarm::msg::ClockTick> clock_reader_;
  swarm::dds::Writer<swarm::msg::RunConfig> run_config_writer_;
  Supervisor supervisor_;
  std::optional<LauncherLease> lease_;  // a lab run's: declared after the participant it uses
  const std::filesystem::path bin_;
  std::map<std::string, swarm::msg::HealthLevel> last_level_;
};

}  // namespace

RunResult run_launch(const LaunchFile& launch, const RunOptions& options) {
  LaunchSession session(launch, options);
  return session.run();
}

}  // namespace swarm::launch

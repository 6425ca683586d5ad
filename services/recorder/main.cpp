// swarm-recorder: record every topic into SQLite and/or MCAP; export or replay a recording.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "swarm/core/error.hpp"
#include "swarm/recorder/export.hpp"
#include "swarm/recorder/recorder_service.hpp"
#include "swarm/recorder/replay.hpp"
#include "swarm/service/service_main.hpp"

namespace {

/// `swarm-recorder export`: its options into `ex`.
CLI::App* add_export_command(CLI::App& app, swarm::recorder::ExportOptions& ex) {
  auto* export_cmd = app.add_subcommand(
      "export", "write a recording (or one run of it) as JSON lines, CSV or MCAP");
  export_cmd->add_option("recording", ex.recording, "the SQLite recording")->required();
  export_cmd->add_option("--run", ex.run_id, "only this run id");
  export_cmd->add_option("--topic", ex.topics, "only these topics (repeatable; short names work)");
  export_cmd
      ->add_option("--format", ex.format,
                   "json (JSON lines), csv, mcap (needs -o), or survey (the run's RSSI samples "
                   "as a survey CSV for swarm-experiment --field/--advise; needs -o)")
      ->capture_default_str();
  export_cmd->add_option("-o,--out", ex.out,
                         "output file (default: stdout; required for mcap and survey)");
  return export_cmd;
}

/// `swarm-recorder replay`: its options into `rp`.
CLI::App* add_replay_command(CLI::App& app, swarm::recorder::ReplayOptions& rp) {
  auto* replay_cmd = app.add_subcommand("replay", "play a recording back onto the topics");
  replay_cmd->add_option("recording", rp.recording, "the SQLite recording")->required();
  replay_cmd->add_option("--run", rp.run_id, "only this run id");
  replay_cmd->add_option("--topic", rp.topics, "only these topics (repeatable)");
  replay_cmd
      ->add_option("--speed", rp.speed, "1 = recorded timing, 2 = twice as fast, 0 = no pauses")
      ->capture_default_str();
  replay_cmd
      ->add_option("--time-base", rp.time_base,
                   "pace by the recorder's receive stamps or the writers' source stamps")
      ->check(CLI::IsMember({"receive", "source"}))
      ->capture_default_str();
  replay_cmd
      ->add_option("--wait-for-subscribers", rp.wait_for_subscribers_s,
                   "at most this many seconds, before the first message, for subscribers to match: "
                   "it plays once every topic has one, or a second after the last new match, "
                   "and names the topics nobody reads")
      ->capture_default_str();
  replay_cmd->add_flag("--hold", rp.hold,
                       "stay at the end until q or Ctrl-C, so the replay can still be steered");
  replay_cmd->footer(
      "Steering: in a terminal, space pauses and resumes, n / p go to the next / previous "
      "iteration, + / - double / halve the rate, t switches the time base, digits then Enter go "
      "to that iteration, q stops. The dashboard's replay bar sends the same commands over DDS "
      "(rt/swarm/replay/command); where the replay is goes out on rt/swarm/replay/status.");
  return replay_cmd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "swarm-recorder: records every topic of the system into a SQLite file (WAL mode: a killed "
      "recorder leaves a sound file holding every committed batch), an MCAP file, or both.\n"
      "Without a subcommand it records; `export` and `replay` read a recording."};
  app.fallthrough();  // common options may follow the subcommand
  swarm::service::CommonOptions options;
  swarm::service::add_common_options(app, options);
  std::string output;
  app.add_option(
         "-o,--output", output,
         "recording to create (default: the configuration's, else recordings/<run-id>.sqlite); "
         "an existing file is never overwritten. With --format both the MCAP file goes "
         "beside it (same name, .mcap)")
      ->option_text("FILE");
  std::string format;
  app.add_option("--format", format,
                 "sqlite, mcap or both (default: the configuration's, else sqlite); for mcap a "
                 "--output not ending in .mcap gets .mcap instead of its extension")
      ->option_text("FORMAT");
  std::optional<double> clock_hz;
  app.add_option("--clock-hz", clock_hz,
                 "record at most this many rt/swarm/clock ticks a second; 0 = none (default: the "
                 "configuration's, else 1)")
      ->option_text("HZ");

  swarm::recorder::ExportOptions ex;
  CLI::App* export_cmd = add_export_command(app, ex);
  swarm::recorder::ReplayOptions rp;
  CLI::App* replay_cmd = add_replay_command(app, rp);

  const swarm::service::ServiceProgram<swarm::recorder::RecorderConfig> program{
      "swarm-recorder", "recorder", app.get_description(),
      [] { return swarm::recorder::RecorderConfig{}; }, swarm::recorder::parse_config};
  return swarm::service::guarded_main("swarm-recorder", app, [&] {
    app.parse(argc, argv);
    if (*export_cmd || *replay_cmd) {
      swarm::service::start_service_logging(program.logger, options.log_level);
      const auto n =
          *export_cmd ? swarm::recorder::export_run(ex) : swarm::recorder::replay(rp, options);
      spdlog::info("{} {} message(s)", *export_cmd ? "exported" : "replayed", n);
      return 0;
    }
    const auto summary = swarm::service::run_service<swarm::recorder::RecorderService>(
        program, options, [&](swarm::recorder::RecorderConfig& config) {
          if (!output.empty()) config.output = output;
          if (!format.empty()) {
            swarm::recorder::check_format(format, "--format");
            config.format = format;
          }
          if (clock_hz) {
            if (*clock_hz < 0)
              swarm::throw_input_error("--clock-hz", "", "must be >= 0", std::to_string(*clock_hz));
            config.clock_hz = *clock_hz;
          }
        });
    for (const auto& [topic, n] : summary.counts) std::cout << topic << '\t' << n << '\n';
    if (!summary.file.empty()) std::cout << "recording\t" << summary.file.string() << '\n';
    if (!summary.mcap_file.empty()) std::cout << "mcap\t" << summary.mcap_file.string() << '\n';
    std::cout << "dropped\t" << summary.dropped << '\n';
    std::uint64_t lost = 0;
    for (const auto& [topic, n] : summary.lost) lost += n;
    std::cout << "lost\t" << lost << '\n';
    return 0;
  });
}

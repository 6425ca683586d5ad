// The live recorder. DDS listener threads only move each serialized sample into a bounded queue
// (RawReader); this thread converts (CDR -> JSON, for SQLite) and writes, in batches. Converting in
// the listener (about 230 us a sample with DynamicData) made the recorder miss reliable state
// samples under load: their writers keep 16 per robot, and overwrote what was not taken in time.
#include <spdlog/spdlog.h>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <thread>

#include "sample_queue.hpp"
#include "swarm/core/log_throttle.hpp"
#include "swarm/core/shutdown.hpp"
#include "swarm/dds/idl_schema.hpp"
#include "swarm/dds/raw_reader.hpp"
#include "swarm/recorder/mcap_sink.hpp"
#include "swarm/recorder/recorder_service.hpp"
#include "swarm/recording/floor_map_row.hpp"
#include "swarm/recording/recording.hpp"
#include "swarm/service/health.hpp"
#include "swarm/service/launcher_watch.hpp"
#include "swarm/service/service_context.hpp"

namespace swarm::recorder {
namespace {

using swarm::recording::MessageRow;
using swarm::recording::Recording;
using swarm::recording::RunRow;

/// How long the recorder keeps recording after its launcher died (see launcher_gone): the
/// gateway's last statuses follow its SIGTERM within a few milliseconds, and the whole stop must
/// stay well under the 2 s in which a killed launcher's services are gone.
constexpr std::chrono::milliseconds kLauncherGoneLinger{400};

struct OutputFiles {
  std::filesystem::path sqlite, mcap;  // "" = not written
};

OutputFiles output_files(const RecorderConfig& config, const std::string& run_id) {
  std::filesystem::path base = config.output;
  if (base.empty()) {
    std::filesystem::create_directories("recordings");
    base = std::filesystem::path("recordings") /
           (run_id + (config.format == "mcap" ? ".mcap" : ".sqlite"));
  }
  const bool named_mcap = base.extension() == ".mcap";
  OutputFiles files;
  if (config.format != "mcap") files.sqlite = named_mcap ? base.replace_extension(".sqlite") : base;
  if (config.format != "sqlite") files.mcap = named_mcap ? base : mcap_beside(base);
  return files;
}

// all_topics() holds copies of the topics:: specs: compare names, not addresses.
bool same_topic(const swarm::dds::TopicSpec& a, const swarm::dds::TopicSpec& b) {
  return std::string_view(a.name) == b.name;
}

RunRow run_of(const nlohmann::json& run_config, const std::string& run_id) {
  RunRow r;
  r.run_id = run_id;
  r.started_ns = run_config["header"].value("stamp_ns", std::int64_t{0});
  r.seed = run_config.value("seed", std::uint64_t{0});
  r.software_version = run_config.value("software_version", "");
  r.git_commit = run_config.value("git_commit", "");
  r.host = run_config.value("host", "");
  r.config_json = run_config.value("config_json", "");
  return r;
}

/// Converts and writes batches of samples into the SQLite and/or MCAP outputs (this thread only).
class BatchWriter {
 public:
  BatchWriter(Recording* sqlite, McapSink* mcap, std::shared_ptr<spdlog::logger> log)
      : sqlite_(sqlite), mcap_(mcap), log_(std::move(log)) {}

  void add_topic(const swarm::dds::TopicSpec& spec) {
    const auto& idl = swarm::dds::idl_schema(spec).text;
    if (sqlite_) sqlite_->topic_id(spec.name, spec.type_name, idl);
    if (mcap_) channels_[&spec] = mcap_->channel(spec.name, spec.type_name, idl);
    decoders_.emplace(&spec, swarm::dds::CdrDecoder(spec));
  }

  /// Returns the number of samples written.
  std::size_t write(std::vector<swarm::dds::RawSample>& batch) {
    std::vector<MessageRow> rows;
    rows.reserve(sqlite_ ? batch.size() : 0);
    std::size_t written = 0;
    for (auto& sample : batch) {
      const auto& spec = *sample.topic;
      const bool is_run_config = same_topic(spec, swarm::dds::topics::kRunConfig);
      nlohmann::json json;
      if (sqlite_ || is_run_config) {
        try {
          json = decoders_.at(&spec).to_json(sample.cdr);
        } catch (const std::exception& e) {
          ++undecodable_;
          if (auto quiet = problems_.admit(spec.name)) {
            log_->warn("dropped a sample of {}: {}{}", spec.name, e.what(),
                       swarm::LogThrottle::more(*quiet));
          }
          continue;
        }
      }
      if (is_run_config) note_run(run_of(json, header_run_id(json)));
      if (mcap_) {
        mcap_->write(channels_.at(&spec), sample.cdr, sample.receive_stamp_ns,
                     sample.source_stamp_ns);
      }
      if (sqlite_) rows.push_back(to_row(std::move(sample), json));
      ++counts_[spec.name];
      ++written;
    }
    if (sqlite_) sqlite_->insert(rows);
    return written;
  }

  void note_run(const RunRow& run) {
    if (sqlite_) {
      sqlite_->upsert_run(run);
      keep_floor_map(run);
    }
    if (mcap_) mcap_->note_run(run);
  }
  /// The floor map the run names, into the recording's maps table (once per digest); a map whose
  /// files are not on this host is logged once, and the recording then only names it.
  void keep_floor_map(const RunRow& run) {
    std::string why;
    const auto map = swarm::recording::floor_map_of_run(run.config_json, why);
    if (map && kept_maps_.insert(map->digest).second) {
      sqlite_->store_map(*map);
      spdlog::info("kept the floor map {} ({}) in the recording", map->yaml_name, map->digest);
    } else if (!why.empty() && unreadable_maps_.insert(why).second) {
      spdlog::warn("the run's floor map is not kept in the recording: {}", why);
    }
  }
  const std::map<std::string, std::int64_t>& counts() const { return counts_; }
  std::uint64_t undecodable() const { return undecodable_; }

 private:
  static std::string header_run_id(const nlohmann::json& j) {
    const auto h = j.find("header");
    return h != j.end() && h->is_object() ? h->value("run_id", "") : "";
  }
  static MessageRow to_row(swarm::dds::RawSample&& s, const nlohmann::json& j) {
    MessageRow row;
    row.topic = s.topic->name;
    row.type_name = s.topic->type_name;
    row.run_id = header_run_id(j);
    if (auto id = j.find("robot_id"); id != j.end() && id->is_number_integer()) {
      row.robot_id = id->get<std::int64_t>();
    }
    row.source_stamp_ns = s.source_stamp_ns;
    row.receive_stamp_ns = s.receive_stamp_ns;
    row.writer_guid = std::move(s.writer_guid);
    row.payload_json = swarm::dds::json_line(j);
    row.payload_cdr = std::move(s.cdr);
    return row;
  }

  Recording* sqlite_;
  McapSink* mcap_;
  std::shared_ptr<spdlog::logger> log_;
  std::map<const swarm::dds::TopicSpec*, swarm::dds::CdrDecoder> decoders_;
  std::map<const swarm::dds::TopicSpec*, std::uint16_t> channels_;
  std::set<std::string> kept_maps_, unreadable_maps_;
  std::map<std::string, std::int64_t> counts_;
  std::uint64_t undecodable_ = 0;
  swarm::LogThrottle problems_;  // one kind per topic
};

/// Lets at most `hz` clock ticks a second through (0: none), by receive stamp. One per reader, so
/// one listener thread at a time.
class ClockThinner {
 public:
  explicit ClockThinner(double hz)
      : period_ns_(hz > 0 ? static_cast<std::int64_t>(1e9 / hz) : -1) {}
  bool keep(std::int64_t receive_ns) {
    if (period_ns_ < 0 || (last_ns_ != 0 && receive_ns - last_ns_ < period_ns_)) {
      ++skipped_;
      return false;
    }
    last_ns_ = receive_ns;
    return true;
  }
  std::uint64_t skipped() const { return skipped_.load(); }

 private:
  std::int64_t period_ns_;
  std::int64_t last_ns_ = 0;
  std::atomic<std::uint64_t> skipped_{0};
};

bool wanted(const RecorderConfig& config, const swarm::dds::TopicSpec& spec) {
  if (config.topics.empty()) return true;
  for (const auto& t : config.topics) {
    if (t == spec.name) return true;
  }
  return false;
}

const RecorderConfig& checked(const RecorderConfig& config) {
  check_format(config.format, "format");
  return config;
}

/// The run id the recorder stamps: --run-id, the configuration's, else one of its own.
std::string recorder_run_id(const RecorderConfig& config,
                            const swarm::service::CommonOptions& options) {
  std::string run_id = swarm::service::resolve_run_id(options, config.run_id);
  return run_id.empty() ? swarm::service::make_run_id("rec") : run_id;
}

std::string describe(const OutputFiles& files) {
  if (files.sqlite.empty()) return files.mcap.string();
  if (files.mcap.empty()) return files.sqlite.string();
  return files.sqlite.string() + " and " + files.mcap.string();
}

}  // namespace

struct RecorderService::Impl {
  Impl(const RecorderConfig& c, const swarm::service::CommonOptions& options)
      : config(checked(c)),
        // The service's participant carries its health. The readers take one of their own: the
        // recorder reads rt/swarm/health raw, and one participant holds one type support a topic.
        context(options, config.domain, recorder_run_id(config, options), std::nullopt, "recorder",
                ""),
        files(output_files(config, context.run_id)),
        where(describe(files)),
        readers_participant([&] {
          auto po = context.participant_options;
          po.name = "swarm-recorder-readers";
          return po;
        }()),
        queue(static_cast<std::size_t>(config.queue_mb) << 20),
        clock(config.clock_hz) {
    // The files are created only once DDS is up, so a bad start leaves nothing behind.
    if (!files.sqlite.empty()) sqlite.emplace(files.sqlite, Recording::Mode::kCreate);
    if (!files.mcap.empty()) mcap = std::make_unique<McapSink>(files.mcap);
    writer = std::make_unique<BatchWriter>(sqlite ? &*sqlite : nullptr, mcap.get(), log);
    run.run_id = context.run_id;
    run.started_ns = swarm::service::wall_ns();
    run.software_version = swarm::service::software_version();
    run.git_commit = swarm::service::git_revision();
    writer->note_run(run);
    for (const auto& spec : swarm::dds::all_topics()) {
      if (!wanted(config, spec)) continue;
      reader_topics.push_back(&spec);
      writer->add_topic(spec);
      const bool is_clock = same_topic(spec, swarm::dds::topics::kClock);
      readers.push_back(std::make_unique<swarm::dds::RawReader>(
          readers_participant, spec, [this, is_clock](swarm::dds::RawSample&& s) {
            if (is_clock && !clock.keep(s.receive_stamp_ns)) return;
            queue.push(std::move(s));
          }));
    }
    log->info("recording {} topic(s) on domain {} into {}", readers.size(),
              context.participant_options.domain_id, where);
    context.health.set(swarm::service::HealthLevel::kOk, "recording to " + where);
  }

  /// Samples lost before they reached the queue, per topic and writer: into the recording, and
  /// into health whenever there are any.
  void note_drops() {
    std::vector<swarm::recording::DropRow> rows;
    std::uint64_t total = 0;
    std::string worst;
    for (std::size_t i = 0; i < readers.size(); ++i) {
      const auto counts = readers[i]->drops();
      const std::string topic = reader_topics[i]->name;
      lost[topic] = counts.lost();
      total += counts.lost();
      if (counts.lost() > 0 && (worst.empty() || counts.lost() > lost[worst])) worst = topic;
      for (const auto& w : counts.writers()) {
        rows.push_back({topic, w.guid, w.received, w.lost, counts.sample_lost_status()});
      }
    }
    if (sqlite) sqlite->upsert_drops(context.run_id, rows, swarm::service::wall_ns());
    if (total > 0) {
      context.health.set(swarm::service::HealthLevel::kWarn,
                         std::to_string(total) + " sample(s) lost on the bus, most on " + worst +
                             " (" + std::to_string(lost[worst]) + ")");
    }
  }

  /// Writes what the queue holds (one transaction); the drops once a second.
  void drain() {
    auto batch = queue.take();
    context.health.count_in(writer->write(batch));
    if (std::chrono::steady_clock::now() - last_drops >= std::chrono::seconds(1)) {
      note_drops();
      last_drops = std::chrono::steady_clock::now();
    }
    if (queue.dropped() > 0) {
      context.health.set(swarm::service::HealthLevel::kWarn,
                         std::to_string(queue.dropped()) + " sample(s) dropped: queue full");
    }
  }

  /// After the loop: the last samples, the run's end, the files closed.
  RecordSummary finish() {
    note_drops();
    readers.clear();  // no more samples after this point
    drain();
    run.ended_ns = swarm::service::wall_ns();
    if (sqlite) sqlite->end_run(context.run_id, *run.ended_ns);
    if (mcap) {
      mcap->note_run(run);
      mcap->close();
    }
    RecordSummary summary{
        files.sqlite,    files.mcap, writer->counts(), queue.dropped(), writer->undecodable(),
        clock.skipped(), lost};
    std::uint64_t lost_total = 0;
    for (const auto& [topic, n] : lost) lost_total += n;
    std::int64_t total = 0;
    for (const auto& [topic, n] : summary.counts) total += n;
    log->info(
        "stopped: {} message(s) into {}; {} lost on the bus, {} dropped (queue full), {} "
        "undecodable, {} clock tick(s) left out (clock_hz {}); queue peak {} KiB",
        total, where, lost_total, summary.dropped, summary.undecodable, summary.clock_skipped,
        config.clock_hz, queue.peak_bytes() / 1024);
    return summary;
  }

  const RecorderConfig config;
  std::shared_ptr<spdlog::logger> log = spdlog::default_logger();
  swarm::service::ServiceContext context;
  const OutputFiles files;
  const std::string where;
  swarm::dds::Participant readers_participant;
  std::optional<Recording> sqlite;
  std::unique_ptr<McapSink> mcap;
  std::unique_ptr<BatchWriter> writer;
  RunRow run;
  SampleQueue queue;
  ClockThinner clock;
  std::map<std::string, std::uint64_t> lost;
  std::chrono::steady_clock::time_point last_drops = std::chrono::steady_clock::now();
  std::vector<const swarm::dds::TopicSpec*> reader_topics;
  std::vector<std::unique_ptr<swarm::dds::RawReader>> readers;  // last: gone first
};

RecorderService::RecorderService(const RecorderConfig& config,
                                 const swarm::service::CommonOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}

RecorderService::~RecorderService() = default;

void RecorderService::stop() { impl_->context.stop.request(); }

RecordSummary RecorderService::run() {
  auto& stop = impl_->context.stop;
  const auto batch = std::chrono::milliseconds(impl_->config.batch_ms);
  while (!stop.requested()) {
    swarm::Shutdown::wait_for(stop.remaining(batch));  // one transaction per batch period
    impl_->drain();
  }
  if (swarm::service::launcher_gone()) {
    // Every service got its SIGTERM at once: the others' last messages (the gateway's halted
    // robots) are still on their way. The launcher's ordered stop would have waited for them.
    impl_->log->warn("the launcher is gone: recording {} ms more before closing",
                     kLauncherGoneLinger.count());
    const auto until = std::chrono::steady_clock::now() + kLauncherGoneLinger;
    while (std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::min(batch, kLauncherGoneLinger));
      impl_->drain();
    }
  }
  return impl_->finish();
}

}  // namespace swarm::recorder

// `swarm-recorder export REC.sqlite --format mcap -o OUT.mcap`: an existing SQLite recording as
// MCAP. Recordings made before topics carried their IDL (schema version 1) get this build's
// schemas.
#include <spdlog/spdlog.h>

#include "swarm/core/error.hpp"
#include "swarm/dds/topics.hpp"
#include "swarm/recorder/export.hpp"
#include "swarm/recorder/mcap_sink.hpp"
#include "swarm/recording/recording.hpp"

namespace swarm::recorder {

std::int64_t export_mcap(const ExportOptions& options) {
  if (options.out.empty()) throw_input_error("-o", "", "export --format mcap needs an output file");
  swarm::recording::Recording recording(options.recording,
                                        swarm::recording::Recording::Mode::kReadOnly);
  std::vector<std::string> topics;
  for (const auto& n : options.topics) {
    const auto* spec = swarm::dds::find_topic(n);
    if (!spec) throw_input_error("--topic", "", "unknown topic", n);
    topics.push_back(spec->name);
  }
  McapSink sink(options.out);
  std::map<std::string, std::uint16_t> channels;
  for (const auto& t : recording.topics()) {
    bool selected = topics.empty();
    for (const auto& name : topics) selected = selected || name == t.name;
    if (selected) channels[t.name] = sink.channel(t.name, t.type_name, t.idl);
  }
  for (const auto& run : recording.runs()) {
    if (options.run_id.empty() || run.run_id == options.run_id) sink.note_run(run);
  }
  std::int64_t n = 0, without_cdr = 0;
  recording.for_each_message(options.run_id, topics, [&](const swarm::recording::MessageRow& r) {
    if (r.payload_cdr.empty()) {
      ++without_cdr;  // MCAP carries the serialized bytes; a row without them cannot go there
      return;
    }
    sink.write(channels.at(r.topic), r.payload_cdr, r.receive_stamp_ns, r.source_stamp_ns);
    ++n;
  });
  sink.close();
  if (without_cdr)
    spdlog::warn("export: {} message(s) had no CDR payload and were left out", without_cdr);
  return n;
}

}  // namespace swarm::recorder

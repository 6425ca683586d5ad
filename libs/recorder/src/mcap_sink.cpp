#include "swarm/recorder/mcap_sink.hpp"

#include <algorithm>

#include "swarm/core/error.hpp"
#include "swarm/dds/dynamic.hpp"
#include "swarm/dds/idl_schema.hpp"
#include "swarm/service/cli.hpp"

namespace swarm::recorder {
namespace {

std::uint64_t as_time(std::int64_t ns) { return ns < 0 ? 0 : static_cast<std::uint64_t>(ns); }

}  // namespace

std::filesystem::path mcap_beside(const std::filesystem::path& sqlite_file) {
  auto out = sqlite_file;
  return out.replace_extension(".mcap");
}

void merge_run(swarm::recording::RunRow& into, const swarm::recording::RunRow& run) {
  if (into.run_id.empty()) into.run_id = run.run_id;
  if (into.started_ns == 0 || (run.started_ns != 0 && run.started_ns < into.started_ns)) {
    into.started_ns = run.started_ns;
  }
  if (run.ended_ns) into.ended_ns = run.ended_ns;
  if (run.seed) into.seed = run.seed;
  for (auto [field, value] :
       {std::pair{&into.software_version, &run.software_version},
        std::pair{&into.git_commit, &run.git_commit}, std::pair{&into.host, &run.host},
        std::pair{&into.config_json, &run.config_json}}) {
    if (!value->empty()) *field = *value;
  }
}

McapSink::McapSink(const std::filesystem::path& file) : path_(file) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    throw_input_error(file.string(), "", "recording already exists (choose another --output)");
  }
  if (file.has_parent_path() && !std::filesystem::is_directory(file.parent_path(), ec)) {
    throw_input_error(file.string(), "", "folder does not exist");
  }
  file_.open(file, std::ios::binary | std::ios::trunc);
  if (!file_) throw_input_error(file.string(), "", "cannot be written");
  swarm::recording::McapOptions options;
  options.library = std::string("swarm-recorder ") + swarm::service::software_version();
  writer_ = std::make_unique<swarm::recording::McapWriter>(file_, options);
}

McapSink::~McapSink() {
  try {
    close();
  } catch (...) {  // best effort: the file keeps what was written, without its summary
  }
}

std::uint16_t McapSink::channel(const std::string& topic, const std::string& type_name,
                                const std::string& idl) {
  if (auto it = channels_.find(topic); it != channels_.end()) return it->second;
  std::string schema_name = swarm::dds::idl_type_name(type_name);
  std::string text = idl;
  if (text.empty()) {
    try {
      const auto& schema = swarm::dds::idl_schema(type_name);
      schema_name = schema.name;
      text = schema.text;
    } catch (const std::invalid_argument&) {
      // A type this build does not know (an old recording without IDL): no schema, bytes only.
    }
  }
  std::uint16_t schema_id = 0;
  if (!text.empty()) {
    auto it = schemas_.find(schema_name);
    if (it == schemas_.end()) {
      it = schemas_.emplace(schema_name, writer_->add_schema(schema_name, "omgidl", text)).first;
    }
    schema_id = it->second;
  }
  const auto id = writer_->add_channel(schema_id, topic, "cdr", {{"dds_type_name", type_name}});
  channels_[topic] = id;
  return id;
}

void McapSink::write(std::uint16_t channel, const std::vector<std::uint8_t>& cdr,
                     std::int64_t receive_ns, std::int64_t source_ns) {
  writer_->write_message(channel, as_time(receive_ns), as_time(source_ns), cdr.data(), cdr.size());
}

void McapSink::note_run(const swarm::recording::RunRow& run) {
  if (run.run_id.empty()) return;
  merge_run(runs_[run.run_id], run);
}

void McapSink::close() {
  if (closed_) return;
  closed_ = true;
  for (const auto& [id, run] : runs_) {
    std::map<std::string, std::string> values{{"run_id", run.run_id},
                                              {"started_ns", std::to_string(run.started_ns)},
                                              {"software_version", run.software_version},
                                              {"git_commit", run.git_commit},
                                              {"host", run.host},
                                              {"config_json", run.config_json}};
    if (run.seed) values["seed"] = std::to_string(*run.seed);
    if (run.ended_ns) values["ended_ns"] = std::to_string(*run.ended_ns);
    writer_->write_metadata("run", values);
  }
  writer_->close();
  file_.close();
  if (!file_) throw swarm::recording::RecordingError(path_.string() + ": cannot be written");
}

}  // namespace swarm::recorder

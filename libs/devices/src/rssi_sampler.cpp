#include "swarm/devices/rssi_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "swarm/core/config.hpp"
#include "swarm/core/error.hpp"
#include "swarm/sensor/sensor_config.hpp"

namespace swarm::devices {
namespace {

void validate(const RssiConfig& c) {
  if (c.samples_per_request < 1 || c.samples_per_request > 1000) {
    throw_input_error("rssi config", "samples", "must be in [1, 1000]",
                      std::to_string(c.samples_per_request));
  }
  if (!(c.db_timeout_s > 0) || !(c.request_timeout_s > 0)) {
    throw_input_error("rssi config", "timeouts", "must be > 0");
  }
  if (!(c.outlier_mad_k > 0) || !(c.outlier_min_db >= 0)) {
    throw_input_error("rssi config", "outlier", "mad_k must be > 0 and min_db >= 0");
  }
}

}  // namespace

RssiConfig parse_rssi_config(const ConfigNode& node) {
  node.reject_unknown_keys(
      {"source_address", "samples", "db_timeout_s", "request_timeout_s", "outlier"});
  RssiConfig c;
  const std::string addr = node.string("source_address", std::string("0"));
  std::size_t used = 0;
  try {
    c.source_address64 = std::stoull(addr, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != addr.size() || addr.size() > 16) {
    node.fail(
        "source_address",
        "must be the source's 64-bit address in hex, e.g. 0013A20040AD142E (got " + addr + ")");
  }
  c.samples_per_request = static_cast<int>(node.integer("samples", c.samples_per_request, 1, 1000));
  c.db_timeout_s = node.number("db_timeout_s", c.db_timeout_s, 0.001, 10.0);
  c.request_timeout_s = node.number("request_timeout_s", c.request_timeout_s, 0.01, 600.0);
  if (node.has("outlier")) {
    sensor::parse_outlier_config(node.child("outlier"), c.outlier_mad_k, c.outlier_min_db);
  }
  return c;
}

const char* rssi_status_name(RssiStatus s) {
  switch (s) {
    case RssiStatus::kOk:
      return "ok";
    case RssiStatus::kPartial:
      return "partial (timeout)";
    case RssiStatus::kTimeout:
      return "timeout";
    case RssiStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

RssiSampler::RssiSampler(RssiConfig config, FramePort& out, LogFn log)
    : config_(config), out_(out), log_(std::move(log)) {
  validate(config_);
}

std::uint8_t RssiSampler::next_frame_id() {
  last_frame_id_ = static_cast<std::uint8_t>(last_frame_id_ == 255 ? 1 : last_frame_id_ + 1);
  return last_frame_id_;
}

void RssiSampler::request(int n, long long now_ns, Done done) {
  if (active_) finish(RssiStatus::kCancelled, now_ns);
  ++stats_.requests;
  Active a;
  a.wanted = n > 0 ? n : config_.samples_per_request;
  a.result.requested = a.wanted;
  a.result.started_ns = now_ns;
  a.done = std::move(done);
  active_ = std::move(a);
}

void RssiSampler::finish(RssiStatus status, long long now_ns) {
  Active a = std::move(*active_);
  active_.reset();
  RssiResult& r = a.result;
  r.finished_ns = now_ns;
  if (!r.readings_dbm.empty()) {
    const auto s = summarize_rssi(r.readings_dbm, config_.outlier_mad_k, config_.outlier_min_db);
    r.dbm = s.mean_dbm;
    r.median_dbm = s.median_dbm;
    r.spread_db = s.spread_db;
    r.sample_count = s.kept;
    r.outliers = s.rejected;
  }
  if (status == RssiStatus::kTimeout && !r.readings_dbm.empty()) status = RssiStatus::kPartial;
  r.status = status;
  if (status != RssiStatus::kOk) {
    log_to(log_, LogLevel::kWarn,
           std::string("rssi: request ") + rssi_status_name(status) + " with " +
               std::to_string(r.readings_dbm.size()) + " of " + std::to_string(r.requested) +
               " readings (" + std::to_string(r.overwritten) + " overwritten, " +
               std::to_string(r.db_timeouts) + " DB timeouts)");
  }
  if (a.done) a.done(r);
}

void RssiSampler::on_frame(const codecs::Bytes& frame_data, long long now_ns) {
  const auto decoded = codecs::decode_frame_data(frame_data);
  if (!decoded.ok()) {
    ++stats_.bad_frames;
    return;
  }
  if (const auto* rx = std::get_if<codecs::ReceivePacket>(&decoded.value)) {
    const bool from_source =
        config_.source_address64 == 0 || rx->source64 == config_.source_address64;
    if (!from_source) {
      ++stats_.other_packets;
      if (db_outstanding_) interfered_ = true;
      return;
    }
    ++stats_.source_packets;
    // A source packet after the query was sent still leaves a source reading: no harm done.
    if (!active_ || db_outstanding_) return;
    codecs::AtCommand q;
    q.frame_id = db_frame_id_ = next_frame_id();
    q.command = {'D', 'B'};
    out_.send_frame_data(codecs::encode_frame_data(q));
    ++stats_.db_queries;
    db_outstanding_ = true;
    interfered_ = false;
    db_sent_ns_ = now_ns;
    return;
  }
  if (std::holds_alternative<codecs::TransmitStatus>(decoded.value)) {
    if (db_outstanding_) interfered_ = true;  // an acknowledgement came in over the air
    return;
  }
  const auto* resp = std::get_if<codecs::AtCommandResponse>(&decoded.value);
  if (!resp || resp->command[0] != 'D' || resp->command[1] != 'B') return;
  if (!db_outstanding_ || resp->frame_id != db_frame_id_) {
    ++stats_.late_replies;
    return;
  }
  db_outstanding_ = false;
  if (resp->status != 0 || resp->data.size() != 1 || resp->data[0] == 0) {
    ++stats_.db_errors;
    return;
  }
  if (interfered_) {
    ++stats_.overwritten;
    if (active_) ++active_->result.overwritten;
    return;
  }
  ++stats_.readings;
  if (!active_) return;
  active_->result.readings_dbm.push_back(-static_cast<double>(resp->data[0]));
  if (static_cast<int>(active_->result.readings_dbm.size()) >= active_->wanted) {
    finish(RssiStatus::kOk, now_ns);
  }
}

void RssiSampler::poll(long long now_ns) {
  if (db_outstanding_ &&
      now_ns - db_sent_ns_ > static_cast<long long>(config_.db_timeout_s * 1e9)) {
    db_outstanding_ = false;
    ++stats_.db_timeouts;
    if (active_) ++active_->result.db_timeouts;
  }
  if (active_ && now_ns - active_->result.started_ns >
                     static_cast<long long>(config_.request_timeout_s * 1e9)) {
    finish(RssiStatus::kTimeout, now_ns);
  }
}

}  // namespace swarm::devices

#pragma once
// `swarm-recorder export REC.sqlite --format survey -o OUT.csv`: every RSSI sample of a run as a
// survey CSV (x_mm,y_mm,rssi_dbm; one row per sample, repeated positions kept), with the run id,
// the RSSI backend and the run's field in the comment header, so swarm-experiment --field and
// --advise replay other searches on the field a real run measured.
#include <cstdint>
#include <iosfwd>

#include "swarm/recorder/export.hpp"

namespace swarm::recorder {

/// Writes options.run_id's samples (the recording's only run when empty; more than one run is an
/// InputError asking for --run) to options.out (required). A recording without RSSI samples is
/// an InputError naming the file. Returns the number of samples written.
std::int64_t export_survey(const ExportOptions& options);

}  // namespace swarm::recorder

#pragma once
/// What a recording holds, for lists and `coxswain-recording info`: sim time
/// range, boats seen, counts, size, and whether it ended cleanly. Built
/// record by record (SummaryBuilder: the writer keeps one live, Summarise()
/// runs one over a file) or read from a clean file's end marker.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "recording/format.h"

namespace cox::recording {

struct RecordingSummary {
  RecordingHeader header;
  std::string path;
  uint64_t size_bytes{0};
  uint64_t states{0};
  uint64_t events{0};
  uint64_t dropped_states{0};      ///< States the writer dropped (disk too slow); clean files only
  double sim_start_s{0};           ///< first record (0 when there is none)
  double sim_end_s{0};             ///< last whole record
  std::vector<std::string> boats;  ///< every boat name seen in a State, in order of appearance
  bool complete{false};            ///< ended with an end marker (closed cleanly)
  std::string problem;             ///< "" or the reader's truncation message
  double duration_s() const { return sim_end_s - sim_start_s; }
};

/// Accumulates a summary from records (type, sim time, ServerMessage payload).
class SummaryBuilder {
 public:
  void Add(RecordType type, double sim_time_s, std::string_view payload);
  /// Counts, boats and sim range so far (header, path, size left to the caller).
  const RecordingSummary& summary() const { return s_; }
  RecordingSummary& summary() { return s_; }

 private:
  RecordingSummary s_;
  std::set<std::string> seen_;
  bool any_{false};
};

/// The end marker's payload: counts, sim range and boats.
std::string EndMarkerJson(const RecordingSummary& s);
/// Every field, for `coxswain-recording info --json`.
nlohmann::json SummaryToJson(const RecordingSummary& s);

/// Reads every record (checking each checksum). Throws RecordingError only
/// for what RecordingReader's constructor throws (not a recording, version).
RecordingSummary Summarise(const std::string& path);
/// The same, but for a cleanly closed file trusts its end marker and reads
/// only the header and the last record (what recording lists use).
RecordingSummary QuickSummary(const std::string& path);

}  // namespace cox::recording

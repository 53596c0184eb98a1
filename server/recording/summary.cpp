#include "recording/summary.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "coxswain.pb.h"
#include "recording/reader.h"

namespace cox::recording {

void SummaryBuilder::Add(RecordType type, double sim_time_s, std::string_view payload) {
  if (!any_) s_.sim_start_s = sim_time_s;
  any_ = true;
  s_.sim_end_s = sim_time_s;
  if (type == RecordType::kEvent) {
    ++s_.events;
    return;
  }
  ++s_.states;
  // Boats by name, in order of first appearance.
  wire::ServerMessage m;
  if (!m.ParseFromArray(payload.data(), static_cast<int>(payload.size())) || !m.has_state()) return;
  for (const auto& b : m.state().boats()) {
    if (seen_.insert(b.name()).second) s_.boats.push_back(b.name());
  }
}

std::string EndMarkerJson(const RecordingSummary& s) {
  return nlohmann::json{{"states", s.states},
                        {"events", s.events},
                        {"dropped_states", s.dropped_states},
                        {"sim_start_s", s.sim_start_s},
                        {"sim_end_s", s.sim_end_s},
                        {"boats", s.boats}}
      .dump();
}

nlohmann::json SummaryToJson(const RecordingSummary& s) {
  const auto& h = s.header;
  return nlohmann::json{{"path", s.path},
                        {"name", h.name},
                        {"format_version", h.version},
                        {"server", h.server},
                        {"started", h.started},
                        {"scenario", h.scenario},
                        {"physics_rate_hz", h.physics_rate_hz},
                        {"state_rate_hz", h.state_rate_hz},
                        {"record_state_rate_hz", h.record_state_rate_hz},
                        {"time_scale", h.time_scale},
                        {"size_bytes", s.size_bytes},
                        {"states", s.states},
                        {"events", s.events},
                        {"dropped_states", s.dropped_states},
                        {"sim_start_s", s.sim_start_s},
                        {"sim_end_s", s.sim_end_s},
                        {"duration_s", s.duration_s()},
                        {"boats", s.boats},
                        {"complete", s.complete},
                        {"truncated", !s.problem.empty()},
                        {"problem", s.problem}};
}

namespace {

RecordingSummary Start(const RecordingReader& r) {
  RecordingSummary s;
  s.header = r.header();
  s.path = r.path();
  std::error_code ec;
  const auto size = std::filesystem::file_size(r.path(), ec);
  s.size_bytes = ec ? 0 : static_cast<uint64_t>(size);
  return s;
}

/// The end marker's counts into s; false if the payload is not what we wrote.
bool FromEndMarker(const std::string& payload, RecordingSummary* s) {
  try {
    const auto j = nlohmann::json::parse(payload);
    s->states = j.at("states").get<uint64_t>();
    s->events = j.at("events").get<uint64_t>();
    s->dropped_states = j.value("dropped_states", uint64_t{0});
    s->sim_start_s = j.at("sim_start_s").get<double>();
    s->sim_end_s = j.at("sim_end_s").get<double>();
    s->boats = j.at("boats").get<std::vector<std::string>>();
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

}  // namespace

RecordingSummary Summarise(const std::string& path) {
  RecordingReader r(path);
  SummaryBuilder b;
  Record rec;
  while (r.Next(&rec)) b.Add(rec.type, rec.sim_time_s, rec.payload());
  RecordingSummary s = Start(r);
  const RecordingSummary& counted = b.summary();
  s.states = counted.states;
  s.events = counted.events;
  s.sim_start_s = counted.sim_start_s;
  s.sim_end_s = counted.sim_end_s;
  s.boats = counted.boats;
  s.complete = r.complete();
  s.problem = r.problem();
  // Only the writer knows what it dropped; it says so in the end marker.
  RecordingSummary marker;
  if (r.complete() && FromEndMarker(r.end_payload(), &marker))
    s.dropped_states = marker.dropped_states;
  return s;
}

RecordingSummary QuickSummary(const std::string& path) {
  RecordingReader r(path);
  RecordingSummary s = Start(r);
  // The last record, found from the length in its trailer: an end marker?
  if (s.size_bytes >= r.data_offset() + kRecordOverheadBytes) {
    std::ifstream in(path, std::ios::binary);
    unsigned char tail[8];
    in.seekg(static_cast<std::streamoff>(s.size_bytes - 8));
    if (in.read(reinterpret_cast<char*>(tail), 8)) {
      const uint64_t n = GetU32(tail);
      const uint64_t record = n + kRecordOverheadBytes;
      Record rec;
      std::string why;
      if (record <= s.size_bytes - r.data_offset() && r.ReadAt(s.size_bytes - record, &rec, &why) &&
          rec.type == RecordType::kEnd && FromEndMarker(std::string(rec.payload()), &s)) {
        s.complete = true;
        return s;
      }
    }
  }
  return Summarise(path);
}

}  // namespace cox::recording

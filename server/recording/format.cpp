#include "recording/format.h"

#include <boost/crc.hpp>
#include <chrono>
#include <cstring>
#include <ctime>
#include <nlohmann/json.hpp>

#include "wire/framing.h"

namespace cox::recording {

uint32_t Crc32(std::string_view first, std::string_view second) {
  // boost's crc_32_type is zlib's crc32: reflected 0x04C11DB7, init/xor ~0.
  boost::crc_32_type c;
  c.process_bytes(first.data(), first.size());
  c.process_bytes(second.data(), second.size());
  return c.checksum();
}

void PutU32(std::string* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out->push_back(static_cast<char>((v >> shift) & 0xff));
}

uint32_t GetU32(const unsigned char* p) { return wire::ReadFrameLength(p); }

void PutF64(std::string* out, double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  PutU32(out, static_cast<uint32_t>(bits >> 32));
  PutU32(out, static_cast<uint32_t>(bits));
}

double GetF64(const unsigned char* p) {
  const uint64_t bits = (uint64_t{GetU32(p)} << 32) | GetU32(p + 4);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string EncodeHeader(const RecordingHeader& h) {
  nlohmann::json j{
      {"format", "coxswain recording"},
      {"name", h.name},
      {"server", h.server},
      {"started", h.started},
      {"sim_time_s", h.sim_time_s},
      {"physics_rate_hz", h.physics_rate_hz},
      {"state_rate_hz", h.state_rate_hz},
      {"record_state_rate_hz", h.record_state_rate_hz},
      {"time_scale", h.time_scale},
      {"scenario", h.scenario}};
  if (!h.parent.empty()) {
    j["parent"] = h.parent;
    j["parent_sim_time_s"] = h.parent_sim_time_s;
  }
  const std::string json = j.dump();
  std::string out(kMagic, sizeof kMagic);
  out.push_back(static_cast<char>(h.version >> 8));
  out.push_back(static_cast<char>(h.version & 0xff));
  PutU32(&out, static_cast<uint32_t>(json.size()));
  out += json;
  PutU32(&out, Crc32(out));
  return out;
}

std::string EncodeTrailer(std::string_view frame, RecordType type, double sim_time_s) {
  std::string t;
  t.reserve(kTrailerBytes);
  t.push_back(static_cast<char>(type));
  PutF64(&t, sim_time_s);
  // The length again, so a reader can also walk records backwards from the end.
  PutU32(&t, static_cast<uint32_t>(frame.size() - wire::kFrameHeaderBytes));
  PutU32(&t, Crc32(frame, t));
  return t;
}

std::string EncodeEndRecord(const std::string& summary_json, double sim_time_s) {
  std::string r = wire::EncodeFrame(summary_json);
  r += EncodeTrailer(r, RecordType::kEnd, sim_time_s);
  return r;
}

bool ValidRecordingName(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string WithExtension(const std::string& name) {
  const std::string ext = kExtension;
  if (name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0) {
    return name;
  }
  return name + ext;
}

namespace {

std::tm Utc(int64_t unix_ms) {
  const std::time_t t = static_cast<std::time_t>(unix_ms / 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return tm;
}

}  // namespace

std::string AutoRecordingName(int64_t unix_ms, const std::string& scenario) {
  const std::tm tm = Utc(unix_ms);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  // The scenario name in allowed characters only, at most 40 of them.
  std::string s;
  for (char c : scenario) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_';
    if (s.size() < 40) s.push_back(ok ? c : '_');
  }
  return std::string(stamp) + "-" + (s.empty() ? std::string("exercise") : s);
}

std::string IsoTime(int64_t unix_ms) {
  const std::tm tm = Utc(unix_ms);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buf,
                static_cast<int>(((unix_ms % 1000) + 1000) % 1000));
  return out;
}

int64_t ParseIsoTime(const std::string& iso) {
  std::tm tm{};
  int ms = 0;
  if (std::sscanf(iso.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms) != 7) {
    return -1;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<int64_t>(timegm(&tm)) * 1000 + ms;
}

int64_t UnixNowMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace cox::recording

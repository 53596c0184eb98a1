#include "recording/reader.h"

#include <spdlog/fmt/fmt.h>

#include <cstring>
#include <nlohmann/json.hpp>

namespace cox::recording {

namespace {

/// Reads exactly n bytes at the current position; false if the file ends first.
bool ReadExactly(std::ifstream& in, char* out, size_t n) {
  in.read(out, static_cast<std::streamsize>(n));
  return static_cast<size_t>(in.gcount()) == n;
}

const unsigned char* U(const char* p) { return reinterpret_cast<const unsigned char*>(p); }

}  // namespace

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  in_.open(path, std::ios::binary);
  if (!in_) throw RecordingError(path + ": cannot open (" + std::strerror(errno) + ")");
  const std::string not_ours = path + ": not a coxswain recording";
  char fixed[kHeaderFixedBytes];
  if (!ReadExactly(in_, fixed, sizeof fixed) || std::memcmp(fixed, kMagic, sizeof kMagic) != 0) {
    throw RecordingError(not_ours);
  }
  const uint16_t version = static_cast<uint16_t>((U(fixed)[6] << 8) | U(fixed)[7]);
  if (version != kFormatVersion) {
    throw RecordingError(
        fmt::format("{}: format version {}, this build reads {}", path, version, kFormatVersion));
  }
  const uint32_t n = GetU32(U(fixed) + 8);
  if (n > kMaxHeaderBytes) throw RecordingError(not_ours + " (damaged header: length)");
  std::string json(n + 4, '\0');
  if (!ReadExactly(in_, json.data(), json.size())) {
    throw RecordingError(not_ours + " (damaged header: file ends inside it)");
  }
  const uint32_t crc = GetU32(U(json.data()) + n);
  json.resize(n);
  if (Crc32(std::string_view(fixed, sizeof fixed), json) != crc) {
    throw RecordingError(not_ours + " (damaged header: checksum)");
  }
  try {
    const auto j = nlohmann::json::parse(json);
    header_.version = version;
    header_.name = j.value("name", "");
    header_.server = j.value("server", "");
    header_.started = j.value("started", "");
    header_.sim_time_s = j.value("sim_time_s", 0.0);
    header_.physics_rate_hz = j.value("physics_rate_hz", 0.0);
    header_.state_rate_hz = j.value("state_rate_hz", 0.0);
    header_.record_state_rate_hz = j.value("record_state_rate_hz", 0.0);
    header_.time_scale = j.value("time_scale", 1.0);
    header_.scenario = j.value("scenario", "");
    header_.parent = j.value("parent", "");
    header_.parent_sim_time_s = j.value("parent_sim_time_s", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw RecordingError(not_ours + " (damaged header: " + e.what() + ")");
  }
  data_offset_ = pos_ = kHeaderFixedBytes + n + 4;
}

bool RecordingReader::ReadAt(uint64_t offset, Record* out, std::string* why) {
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  char len[4];
  if (!ReadExactly(in_, len, sizeof len)) {
    *why = in_.gcount() == 0 ? "end of file" : "file ends inside a record's length";
    return false;
  }
  const uint32_t n = GetU32(U(len));
  if (n > kMaxPayloadBytes) {
    *why = fmt::format("record length {} is beyond the maximum (damage)", n);
    return false;
  }
  out->frame.resize(4 + n + kTrailerBytes);
  std::memcpy(out->frame.data(), len, 4);
  if (!ReadExactly(in_, out->frame.data() + 4, n + kTrailerBytes)) {
    *why = "file ends inside a record";
    return false;
  }
  // Check the trailer: crc over frame + trailer head, the length repeated, a known type.
  const std::string_view frame(out->frame.data(), 4 + n);
  const std::string_view trailer(out->frame.data() + 4 + n, kTrailerBytes);
  const auto* t = U(trailer.data());
  if (Crc32(frame, trailer.substr(0, kTrailerBytes - 4)) != GetU32(t + 13) || GetU32(t + 9) != n ||
      t[0] < static_cast<uint8_t>(RecordType::kState) ||
      t[0] > static_cast<uint8_t>(RecordType::kEnd)) {
    *why = "record checksum mismatch (damage)";
    return false;
  }
  out->type = static_cast<RecordType>(t[0]);
  out->sim_time_s = GetF64(t + 1);
  out->offset = offset;
  out->frame.resize(4 + n);
  return true;
}

bool RecordingReader::Next(Record* out) {
  if (done_) return false;
  std::string why;
  if (!ReadAt(pos_, out, &why)) {
    Stop(why);
    return false;
  }
  pos_ += out->frame.size() + kTrailerBytes;
  if (out->type == RecordType::kEnd) {
    // Clean end: what follows (nothing, normally) is not read.
    complete_ = done_ = true;
    end_payload_ = std::string(out->payload());
    return false;
  }
  ++records_;
  last_sim_time_s_ = out->sim_time_s;
  return true;
}

void RecordingReader::Seek(uint64_t offset) {
  pos_ = offset < data_offset_ ? data_offset_ : offset;
  done_ = complete_ = false;
  problem_.clear();
  cause_.clear();
  records_ = 0;
}

void RecordingReader::Stop(const std::string& why) {
  done_ = true;
  problem_ = fmt::format(
      "{}: truncated at byte {} after {} records (sim time {:.3f} s); the rest "
      "is readable",
      path_, pos_, records_, last_sim_time_s_);
  cause_ = why;
}

}  // namespace cox::recording

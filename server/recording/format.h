#pragma once
/// The coxswain recording file (`*.coxrec`, docs/recording.md): a header,
/// then records, each one wire frame (protocol/wire/framing.h: 4-byte
/// big-endian length + a serialised ServerMessage holding a State or an
/// Event) followed by a 17-byte trailer that makes a torn tail detectable:
///
///   header : "COXREC" | u16 version | u32 H | H bytes of JSON | u32 crc32
///   record : u32 L | L bytes payload | u8 type | f64 sim_time_s | u32 L | u32 crc32
///
/// Every integer and the double are big-endian; each crc32 (IEEE 802.3, the
/// one of zlib) covers every byte of its header or record before it. A
/// frame is the exact bytes the server sends, so replay can send it as is.
/// The last record of a file closed cleanly is an end marker (type kEnd)
/// whose payload is the summary as JSON. Pure: no sockets, no threads.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cox::recording {

inline constexpr char kMagic[6] = {'C', 'O', 'X', 'R', 'E', 'C'};
/// Bumped when the layout changes meaning; a reader refuses any other version.
inline constexpr uint16_t kFormatVersion = 1;
/// Magic + version + header length.
inline constexpr size_t kHeaderFixedBytes = 12;
/// type + sim time + length again + crc.
inline constexpr size_t kTrailerBytes = 17;
/// Bytes a record adds around its payload (length prefix + trailer).
inline constexpr size_t kRecordOverheadBytes = 4 + kTrailerBytes;
/// Larger lengths are damage, not data (a State of 64 boats is ~40 KiB).
inline constexpr uint32_t kMaxPayloadBytes = 64u << 20;
inline constexpr uint32_t kMaxHeaderBytes = 1u << 20;
inline constexpr const char* kExtension = ".coxrec";

enum class RecordType : uint8_t {
  kState = 1,  ///< ServerMessage{state}
  kEvent = 2,  ///< ServerMessage{event}
  kEnd = 3,    ///< end marker: the file was closed cleanly; payload = summary JSON
};

/// Not a recording, another format version, or a file that cannot be read:
/// "FILE: reason".
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the header says about the exercise (JSON object in the file).
struct RecordingHeader {
  uint16_t version{kFormatVersion};
  std::string name;      ///< file name, e.g. "20261212-164500-two_boats.coxrec"
  std::string server;    ///< "coxswain-server 0.1.0"
  std::string started;   ///< wall clock at start, ISO 8601 UTC with ms
  double sim_time_s{0};  ///< sim time when recording started
  double physics_rate_hz{0};
  double state_rate_hz{0};         ///< the live stream's rate
  double record_state_rate_hz{0};  ///< States per sim second in the file
  double time_scale{1};            ///< at start
  std::string scenario;            ///< name of the scenario loaded last ("" = none)
  /// A take-over run (docs/replay.md): the recording it continues from and
  /// the sim time in it ("" = an ordinary recording; the keys are then absent).
  std::string parent;
  double parent_sim_time_s{0};
};

/// The header's bytes (fixed part, JSON, crc).
std::string EncodeHeader(const RecordingHeader& h);

/// The bytes that follow `frame` (as produced by wire::EncodeFrame) in a record.
std::string EncodeTrailer(std::string_view frame, RecordType type, double sim_time_s);
/// A whole end-marker record carrying `summary_json`.
std::string EncodeEndRecord(const std::string& summary_json, double sim_time_s);

/// CRC-32 (IEEE 802.3, zlib's crc32) of `first` followed by `second`.
uint32_t Crc32(std::string_view first, std::string_view second = {});

/// Big-endian helpers.
void PutU32(std::string* out, uint32_t v);
uint32_t GetU32(const unsigned char* p);
void PutF64(std::string* out, double v);
double GetF64(const unsigned char* p);

/// True if `name` is 1..100 characters of [A-Za-z0-9._-] and does not start with '.'.
bool ValidRecordingName(const std::string& name);
/// `name` with ".coxrec" appended (unless it ends so already).
std::string WithExtension(const std::string& name);
/// "YYYYMMDD-HHMMSS-scenario" (UTC) from a wall clock in ms since the epoch;
/// the scenario name is reduced to allowed characters ("" = "exercise").
std::string AutoRecordingName(int64_t unix_ms, const std::string& scenario);
/// "2026-12-12T16:45:00.123Z".
std::string IsoTime(int64_t unix_ms);
/// Inverse of IsoTime (ms since the epoch); nullopt-like -1 for a bad string.
int64_t ParseIsoTime(const std::string& iso);
/// Wall clock now, ms since the epoch.
int64_t UnixNowMs();

}  // namespace cox::recording

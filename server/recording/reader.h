#pragma once
/// Reads a `*.coxrec` recording (format.h, docs/recording.md) record by
/// record. A torn or damaged tail (a crash, a full disk) ends the iteration
/// at the last whole record and says so in problem(); nothing past the
/// header check ever throws. Replay iterates with Next() and jumps with Seek().

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>

#include "recording/format.h"

namespace cox::recording {

/// One record as stored.
struct Record {
  RecordType type{RecordType::kState};
  double sim_time_s{0};
  uint64_t offset{0};  ///< of its first byte in the file (for Seek)
  std::string frame;   ///< 4-byte length + payload: exactly the bytes sent on the wire
  std::string_view payload() const { return std::string_view(frame).substr(4); }
};

class RecordingReader {
 public:
  /// Opens and checks the header. Throws RecordingError: "FILE: cannot open
  /// (reason)", "FILE: not a coxswain recording", "FILE: format version 2,
  /// this build reads 1", "FILE: not a coxswain recording (damaged header)".
  explicit RecordingReader(const std::string& path);

  const RecordingHeader& header() const { return header_; }
  const std::string& path() const { return path_; }
  /// Byte offset of the first record.
  uint64_t data_offset() const { return data_offset_; }

  /// The next State or Event record. False at the end marker (complete()),
  /// at the end of a file without one, or at a damaged record (problem()).
  bool Next(Record* out);
  /// Positions the reader at a record boundary (a Record::offset, or
  /// data_offset()); the iteration state (complete, problem) is reset.
  void Seek(uint64_t offset);

  /// True once the end marker was read: the file was closed cleanly.
  bool complete() const { return complete_; }
  /// "" or "FILE: truncated at byte N after K records (sim time T s); the
  /// rest is readable", once Next() returned false without an end marker.
  const std::string& problem() const { return problem_; }
  /// Why the readable part ended there ("file ends inside a record", "record
  /// checksum mismatch (damage)", "end of file"), with problem().
  const std::string& cause() const { return cause_; }
  /// The end marker's payload (summary JSON), once complete().
  const std::string& end_payload() const { return end_payload_; }
  /// Whole State/Event records returned since the start (or the last Seek).
  uint64_t records() const { return records_; }
  /// Sim time of the last whole record read.
  double last_sim_time_s() const { return last_sim_time_s_; }
  /// Byte just after the last whole record read.
  uint64_t end_offset() const { return pos_; }

  /// Reads the record starting at `offset` without moving the iteration.
  /// False (and *why) if it is not a whole, intact record.
  bool ReadAt(uint64_t offset, Record* out, std::string* why);

 private:
  void Stop(const std::string& why);

  std::string path_;
  std::ifstream in_;
  RecordingHeader header_;
  uint64_t data_offset_{0};
  uint64_t pos_{0};
  uint64_t records_{0};
  double last_sim_time_s_{0};
  bool done_{false};
  bool complete_{false};
  std::string problem_;
  std::string cause_;
  std::string end_payload_;
};

}  // namespace cox::recording

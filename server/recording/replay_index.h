#pragma once
/// The index a replay seeks with (docs/replay.md): one pass over a
/// recording, done once when the replay starts, keeps the byte offset and
/// sim time of every State and every Event (and what each Event says, for
/// the timeline's marks). A seek is then a binary search and one read at an
/// offset, however long the file. A torn or damaged tail ends the index at
/// the last whole record (problem() says so); nothing past the header throws.
/// Pure: no sockets, no clocks.

#include <cstdint>
#include <string>
#include <vector>

#include "recording/reader.h"

namespace cox::recording {

/// An Event of the file, decoded for the timeline.
struct IndexedEvent {
  uint64_t offset{0};
  double sim_time_s{0};
  /// Index of the first State after the event in the file: the first that
  /// shows what it changed (== states() if none).
  uint32_t state_index{0};
  std::string what, who, new_value;
};

class ReplayIndex {
 public:
  /// Opens `path` and walks it once. Throws RecordingError as
  /// RecordingReader does (not a recording, another version, cannot open),
  /// and for a recording without a single State ("FILE: no States to replay").
  explicit ReplayIndex(const std::string& path);

  const RecordingHeader& header() const { return reader_.header(); }
  const std::string& path() const { return reader_.path(); }
  /// "" or the reader's truncation message.
  const std::string& problem() const { return problem_; }

  uint32_t states() const { return static_cast<uint32_t>(state_offset_.size()); }
  double state_time_s(uint32_t i) const { return state_time_[i]; }
  double start_s() const { return state_time_.front(); }
  double end_s() const { return state_time_.back(); }
  const std::vector<IndexedEvent>& events() const { return events_; }

  /// Index of the first State with sim time >= t (clamped to the last State).
  uint32_t FirstStateAtOrAfter(double t_s) const;
  /// Events whose sim time is in (after_s, upto_s], in file order:
  /// [first, last) indices into events().
  void EventsBetween(double after_s, double upto_s, size_t* first, size_t* last) const;

  /// The State record `i` (its wire frame, exactly as recorded). False (and
  /// *why) if the bytes changed under us since the index was built.
  bool ReadState(uint32_t i, Record* out, std::string* why);
  /// The Event record events()[k], likewise.
  bool ReadEvent(size_t k, Record* out, std::string* why);

 private:
  RecordingReader reader_;
  std::vector<uint64_t> state_offset_;
  std::vector<double> state_time_;
  std::vector<IndexedEvent> events_;
  std::string problem_;
};

}  // namespace cox::recording

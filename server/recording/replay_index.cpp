#include "recording/replay_index.h"

#include <algorithm>

#include "coxswain.pb.h"

namespace cox::recording {

ReplayIndex::ReplayIndex(const std::string& path) : reader_(path) {
  Record rec;
  wire::ServerMessage m;
  while (reader_.Next(&rec)) {
    if (rec.type == RecordType::kState) {
      // States keep their order in sim time; a State that goes back (never
      // written by the server) would break the binary search: it is skipped.
      if (!state_time_.empty() && rec.sim_time_s < state_time_.back()) continue;
      state_offset_.push_back(rec.offset);
      state_time_.push_back(rec.sim_time_s);
    } else if (rec.type == RecordType::kEvent) {
      IndexedEvent e;
      e.offset = rec.offset;
      e.sim_time_s = rec.sim_time_s;
      // The State after it in the file (one queue writes both, in the order
      // they happened): the first one that shows what the event changed.
      e.state_index = static_cast<uint32_t>(state_offset_.size());
      const auto payload = rec.payload();
      if (m.ParseFromArray(payload.data(), static_cast<int>(payload.size())) && m.has_event()) {
        e.what = m.event().what();
        e.who = m.event().who();
        e.new_value = m.event().new_value();
      } else {
        e.what = "(unreadable event)";
      }
      events_.push_back(std::move(e));
    }
  }
  problem_ = reader_.problem();
  if (state_offset_.empty()) {
    throw RecordingError(path + ": no States to replay" +
                         (problem_.empty() ? std::string() : " (" + reader_.cause() + ")"));
  }
  // Events are sorted by sim time for EventsBetween (file order is nearly so).
  std::stable_sort(events_.begin(), events_.end(),
                   [](const IndexedEvent& a, const IndexedEvent& b) {
                     return a.sim_time_s < b.sim_time_s;
                   });
}

uint32_t ReplayIndex::FirstStateAtOrAfter(double t_s) const {
  const auto it = std::lower_bound(state_time_.begin(), state_time_.end(), t_s);
  const auto i = static_cast<uint32_t>(it - state_time_.begin());
  return std::min(i, states() - 1);
}

void ReplayIndex::EventsBetween(double after_s, double upto_s, size_t* first, size_t* last) const {
  auto by_time = [](const IndexedEvent& e, double t) { return e.sim_time_s <= t; };
  *first = static_cast<size_t>(
      std::lower_bound(events_.begin(), events_.end(), after_s, by_time) - events_.begin());
  *last = static_cast<size_t>(
      std::lower_bound(events_.begin(), events_.end(), upto_s, by_time) - events_.begin());
}

bool ReplayIndex::ReadState(uint32_t i, Record* out, std::string* why) {
  if (i >= states()) {
    *why = "no such State";
    return false;
  }
  if (!reader_.ReadAt(state_offset_[i], out, why)) return false;
  if (out->type != RecordType::kState) {
    *why = "the file changed since the replay started";
    return false;
  }
  return true;
}

bool ReplayIndex::ReadEvent(size_t k, Record* out, std::string* why) {
  if (k >= events_.size()) {
    *why = "no such Event";
    return false;
  }
  if (!reader_.ReadAt(events_[k].offset, out, why)) return false;
  if (out->type != RecordType::kEvent) {
    *why = "the file changed since the replay started";
    return false;
  }
  return true;
}

}  // namespace cox::recording

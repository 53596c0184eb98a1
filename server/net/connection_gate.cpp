#include "net/connection_gate.h"

namespace cox::net {

uint64_t ConnectionGate::Enter(Evict evict) {
  Evict oldest;
  uint64_t ticket = 0;
  {
    std::lock_guard lock(mu_);
    if (max_waiting_ > 0 && waiting_.size() >= max_waiting_) {
      auto it = waiting_.begin();
      oldest = std::move(it->second);
      waiting_.erase(it);
      ++evicted_;
    }
    ticket = next_++;
    waiting_.emplace(ticket, std::move(evict));
  }
  if (oldest) oldest();
  return ticket;
}

void ConnectionGate::Leave(uint64_t ticket) {
  if (ticket == 0) return;
  std::lock_guard lock(mu_);
  waiting_.erase(ticket);
}

bool ConnectionGate::EvictOldest() {
  Evict oldest;
  {
    std::lock_guard lock(mu_);
    if (waiting_.empty()) return false;
    auto it = waiting_.begin();
    oldest = std::move(it->second);
    waiting_.erase(it);
    ++evicted_;
  }
  if (oldest) oldest();
  return true;
}

size_t ConnectionGate::waiting() const {
  std::lock_guard lock(mu_);
  return waiting_.size();
}

uint64_t ConnectionGate::evicted() const {
  std::lock_guard lock(mu_);
  return evicted_;
}

}  // namespace cox::net

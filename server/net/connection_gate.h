#pragma once
/// Connections that have not been admitted yet: protocol sessions (TCP or
/// WebSocket) before their Hello, and HTTP connections waiting for a
/// request. They cost a file descriptor and memory each, and nothing else
/// bounds them, so the gate does: when one more would pass the cap, the
/// OLDEST waiting connection is evicted. A real client says Hello (or sends
/// its request) within milliseconds of connecting, so only silent ones ever
/// grow old here: a flood of silent sockets evicts itself, and an
/// instructor who connects in the middle of it is admitted (issue 14,
/// "unauthenticated lock-out"). Thread-safe.

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

namespace cox::net {

class ConnectionGate {
 public:
  /// Closes the connection; runs on the thread that called Enter() or
  /// EvictOldest(), outside the gate's lock: it must only post to the
  /// connection's strand.
  using Evict = std::function<void()>;

  explicit ConnectionGate(size_t max_waiting) : max_waiting_(max_waiting) {}

  /// A connection starts waiting: its ticket (never 0). Evicts the oldest
  /// waiting connection first if the gate is full.
  uint64_t Enter(Evict evict);
  /// It stopped waiting (admitted, answered, or closed). Idempotent; 0 is ignored.
  void Leave(uint64_t ticket);
  /// Evicts the oldest waiting connection (the accept loop out of file
  /// descriptors). Returns false if none waits.
  bool EvictOldest();

  size_t waiting() const;
  uint64_t evicted() const;
  size_t max_waiting() const { return max_waiting_; }

 private:
  const size_t max_waiting_;
  mutable std::mutex mu_;
  uint64_t next_{1};
  uint64_t evicted_{0};
  std::map<uint64_t, Evict> waiting_;  ///< by ticket: the first is the oldest
};

}  // namespace cox::net

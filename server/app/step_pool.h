#pragma once
/// A fixed pool of threads that runs the world's per-boat jobs
/// (physics::StepExecutor): the boats of one step in parallel, on every core.
/// The threads are made once; a Run allocates nothing. The caller's thread
/// works too, so `threads` = 2 is one worker plus the real-time loop.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "physics/step_executor.h"

namespace cox::app {

class StepPool final : public physics::StepExecutor {
 public:
  /// `threads` in 1..64 (1: every job on the caller's thread). Throws
  /// std::invalid_argument outside that.
  explicit StepPool(int threads);
  ~StepPool() override;
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  void Run(size_t n, Job job, void* ctx) override;

  /// 0 ("auto") → the machine's cores, at most 8; anything else as given.
  static int Resolve(int configured);

 private:
  void Work();
  /// Takes jobs of the current run until none are left.
  void Drain(Job job, void* ctx, size_t n);

  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable wake_;  ///< a new run, or stop
  std::condition_variable idle_;  ///< the last job of a run, or a worker left it
  uint64_t generation_{0};
  bool stop_{false};
  Job job_{nullptr};
  void* ctx_{nullptr};
  size_t n_{0};
  int active_{0};                 ///< workers inside the current run
  std::atomic<size_t> next_{0};   ///< next job index to take
  std::atomic<size_t> done_{0};   ///< jobs finished in this run
};

}  // namespace cox::app

#pragma once
/// How World::Step runs its independent per-boat jobs. The physics owns no
/// threads: the real-time loop hands it an executor (app/step_pool.h), a
/// test or a benchmark may hand it another, and without one the jobs run
/// one after the other on the caller's thread.

#include <cstddef>

namespace cox::physics {

class StepExecutor {
 public:
  /// One job: `ctx` is the caller's, `i` in [0, n). Jobs touch disjoint data.
  using Job = void (*)(void* ctx, size_t i);

  virtual ~StepExecutor() = default;
  /// Runs job(ctx, i) for every i in [0, n) and returns when all are done.
  /// Jobs must not throw (World::Step catches inside each job).
  virtual void Run(size_t n, Job job, void* ctx) = 0;
};

}  // namespace cox::physics

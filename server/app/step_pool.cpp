#include "app/step_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cox::app {

StepPool::StepPool(int threads) {
  if (threads < 1 || threads > 64) {
    throw std::invalid_argument("physics_threads: " + std::to_string(threads) + " out of range, allowed 1..64");
  }
  workers_.reserve(static_cast<size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { Work(); });
}

StepPool::~StepPool() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int StepPool::Resolve(int configured) {
  if (configured != 0) return configured;
  const unsigned cores = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(cores, 1u, 8u));
}

void StepPool::Drain(Job job, void* ctx, size_t n) {
  for (size_t i = next_.fetch_add(1, std::memory_order_relaxed); i < n;
       i = next_.fetch_add(1, std::memory_order_relaxed)) {
    job(ctx, i);
    if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == n) {
      std::lock_guard<std::mutex> l(m_);
      idle_.notify_all();
    }
  }
}

void StepPool::Run(size_t n, Job job, void* ctx) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    for (size_t i = 0; i < n; ++i) job(ctx, i);
    return;
  }
  {
    std::unique_lock<std::mutex> l(m_);
    // A worker that woke late for the last run (and found nothing left)
    // must be out of it before its counters are reset.
    idle_.wait(l, [&] { return active_ == 0; });
    job_ = job;
    ctx_ = ctx;
    n_ = n;
    next_.store(0, std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    ++generation_;
  }
  wake_.notify_all();
  Drain(job, ctx, n);
  // Done when every job has finished and no worker is still inside this run
  // (one that woke late must not take an index of the next run with this
  // run's job).
  std::unique_lock<std::mutex> l(m_);
  idle_.wait(l, [&] { return done_.load(std::memory_order_acquire) == n && active_ == 0; });
}

void StepPool::Work() {
  uint64_t seen = 0;
  std::unique_lock<std::mutex> l(m_);
  for (;;) {
    wake_.wait(l, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const Job job = job_;
    void* const ctx = ctx_;
    const size_t n = n_;
    ++active_;
    l.unlock();
    Drain(job, ctx, n);
    l.lock();
    --active_;
    if (active_ == 0) idle_.notify_all();
  }
}

}  // namespace cox::app

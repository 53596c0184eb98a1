#include "common/video_sender.h"

#include <chrono>

#include "common/connection.h"

namespace cox::client {

namespace {

uint64_t NowNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

}  // namespace

VideoSender::VideoSender(double max_fps)
    : min_interval_s_(max_fps > 0.0 ? 1.0 / max_fps : 0.0), worker_([this] { Run(); }) {}

VideoSender::~VideoSender() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void VideoSender::Attach(Connection* connection) {
  std::unique_lock lock(mu_);
  // The old connection must not be in use once this returns.
  cv_.wait(lock, [&] { return !sending_; });
  connection_ = connection;
  pending_.reset();
}

bool VideoSender::Offer(wire::ChannelFrame frame) {
  std::lock_guard lock(mu_);
  ++stats_.offered;
  if (connection_ == nullptr) {
    ++stats_.offline;
    return false;
  }
  // The cap, with 1 ms slack so a render rate equal to the cap is not halved by jitter.
  const uint64_t now = NowNs();
  if (have_last_ && static_cast<double>(now - last_taken_ns_) * 1e-9 + 1e-3 < min_interval_s_) {
    ++stats_.capped;
    return false;
  }
  have_last_ = true;
  last_taken_ns_ = now;
  if (pending_) ++stats_.replaced;
  pending_.emplace();
  *pending_->mutable_channel_frame() = std::move(frame);
  cv_.notify_all();
  return true;
}

VideoSenderStats VideoSender::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

void VideoSender::Run() {
  std::unique_lock lock(mu_);
  for (;;) {
    cv_.wait(lock, [&] { return stop_ || (pending_ && connection_ != nullptr); });
    if (stop_) return;
    // Take the waiting frame; newer ones replace the next waiting slot meanwhile.
    wire::ClientMessage m = std::move(*pending_);
    pending_.reset();
    Connection* c = connection_;
    sending_ = true;
    lock.unlock();
    const bool ok = c->Send(m);
    lock.lock();
    sending_ = false;
    if (ok) {
      ++stats_.sent;
    } else {
      ++stats_.failed;
    }
    cv_.notify_all();
  }
}

}  // namespace cox::client

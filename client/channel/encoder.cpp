#include "channel/encoder.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <opencv2/imgcodecs.hpp>

namespace cox::channel {

uint64_t SteadyNowNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

Encoder::Encoder(const EncoderOptions& options, int width_px, int height_px) : opts_(options) {
  opts_.queue_capacity = std::max<size_t>(opts_.queue_capacity, 1);
  if (!opts_.record_path.empty()) {
    recorder_ =
        std::make_unique<VideoRecorder>(opts_.record_path, opts_.video_fps, width_px, height_px);
  }
  worker_ = std::thread([this] { Run(); });
}

Encoder::~Encoder() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
  if (recorder_) recorder_->Close();
}

bool Encoder::Submit(Frame frame) {
  bool dropped = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    ++stats_.submitted;
    if (queue_.size() >= opts_.queue_capacity) {
      queue_.pop_front();
      ++stats_.dropped;
      dropped = true;
    }
    queue_.push_back(std::move(frame));
  }
  cv_.notify_all();
  return !dropped;
}

void Encoder::Flush() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [&] { return queue_.empty() && !busy_; });
}

EncoderStats Encoder::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

void Encoder::Run() {
  std::vector<uint8_t> jpeg;
  int quality = opts_.jpeg_quality;
  bool told_oversized = false;
  for (;;) {
    Frame f;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping and drained
      f = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    // JPEG for the live view, then the recording.
    const uint64_t t0 = SteadyNowNs();
    bool oversized = false;
    if (opts_.jpeg) {
      cv::imencode(".jpg", f.bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
      // Over the server's frame cap: lower the quality until it fits (the
      // server would refuse the frame and close the connection).
      const size_t cap = max_jpeg_bytes_.load();
      while (cap > 0 && jpeg.size() > cap && quality > kMinJpegQuality) {
        const size_t was = jpeg.size();
        quality = std::max(kMinJpegQuality, quality - 10);
        cv::imencode(".jpg", f.bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
        spdlog::warn("JPEG of {} bytes is over the server's frame cap of {} bytes: quality lowered to {}",
                     was, cap, quality);
      }
      oversized = cap > 0 && jpeg.size() > cap;
      if (oversized && !told_oversized) {
        spdlog::error("JPEG of {} bytes is over the server's frame cap of {} bytes even at quality {}; "
                      "frames are not sent (use a smaller --size or raise the server's max_frame_bytes)",
                      jpeg.size(), cap, quality);
        told_oversized = true;
      }
      if (opts_.on_jpeg && !oversized) opts_.on_jpeg(jpeg, f);
    }
    const uint64_t t1 = SteadyNowNs();
    if (recorder_) recorder_->Add(f.bgr, f.sim_time_s);
    {
      std::lock_guard<std::mutex> lock(mu_);
      ++stats_.encoded;
      const double n = static_cast<double>(stats_.encoded);
      const double jpeg_ms = 1e-6 * static_cast<double>(t1 - t0);
      stats_.jpeg_ms_mean += (jpeg_ms - stats_.jpeg_ms_mean) / n;
      if (f.state_ns != 0) {
        const double lat = 1e-6 * static_cast<double>(t1 - f.state_ns);
        stats_.latency_ms_mean += (lat - stats_.latency_ms_mean) / n;
        stats_.latency_ms_max = std::max(stats_.latency_ms_max, lat);
      }
      stats_.last_jpeg_bytes = jpeg.size();
      stats_.jpeg_quality = quality;
      stats_.oversized += oversized ? 1 : 0;
      stats_.video_frames = recorder_ ? recorder_->frames_written() : 0;
      busy_ = false;
    }
    cv_.notify_all();
  }
}

}  // namespace cox::channel

#pragma once
/// The channel's encoding stage: a worker thread that JPEG-encodes rendered
/// frames (for live viewing) and feeds the MP4 recorder, behind a bounded
/// queue. When encoding falls behind, the oldest waiting frame is dropped and
/// counted, so memory stays bounded and the live view shows the newest frame.

#include <condition_variable>
#include <cstdint>
#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core/mat.hpp>
#include <string>
#include <thread>
#include <vector>

#include "channel/video_recorder.h"

namespace cox::channel {

struct Frame {
  cv::Mat bgr;  ///< owned (the renderer's image is reused)
  double sim_time_s{0.0};
  uint64_t tick{0};      ///< State tick it shows (0 offline)
  uint64_t state_ns{0};  ///< steady clock [ns] when its State arrived (latency start)
};

struct EncoderOptions {
  bool jpeg{true};
  int jpeg_quality{80};     ///< 0..100; 80 keeps a 1280x1024 sea frame near 150 KiB
  std::string record_path;  ///< "" = no MP4
  double video_fps{30.0};
  size_t queue_capacity{2};  ///< frames waiting; one encoding + two waiting bounds the lag
  /// Called on the worker thread with each JPEG (e.g. to send it to the server).
  std::function<void(const std::vector<uint8_t>& jpeg, const Frame& frame)> on_jpeg;
};

struct EncoderStats {
  uint64_t submitted{0};
  uint64_t encoded{0};
  uint64_t dropped{0};   ///< frames dropped because the queue was full
  long video_frames{0};  ///< frames written to the MP4
  size_t last_jpeg_bytes{0};
  double jpeg_ms_mean{0.0};
  double latency_ms_mean{0.0};  ///< state arrival -> frame encoded
  double latency_ms_max{0.0};
  int jpeg_quality{0};         ///< the quality in use (lowered to fit the server's cap)
  uint64_t oversized{0};       ///< JPEGs over the cap even at the lowest quality (not sent)
};

class Encoder {
 public:
  /// Starts the worker; opens the recording (throws std::runtime_error).
  Encoder(const EncoderOptions& options, int width_px, int height_px);
  /// Drains the queue and closes the recording.
  ~Encoder();
  Encoder(const Encoder&) = delete;
  Encoder& operator=(const Encoder&) = delete;

  /// Queues a frame; returns false if an older frame had to be dropped for it.
  bool Submit(Frame frame);
  /// Waits until every queued frame is encoded.
  void Flush();
  EncoderStats stats() const;
  /// The largest JPEG the server takes (its max_frame_bytes less the
  /// message around it; 0 = no cap). A bigger one is encoded again at a
  /// lower quality (down to kMinJpegQuality), which then stays: told once
  /// by the server's Welcome, never learned by being disconnected.
  void SetMaxJpegBytes(size_t bytes) { max_jpeg_bytes_ = bytes; }
  static constexpr int kMinJpegQuality = 20;

 private:
  void Run();

  EncoderOptions opts_;
  std::unique_ptr<VideoRecorder> recorder_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Frame> queue_;
  bool busy_{false};
  bool stop_{false};
  EncoderStats stats_;
  std::atomic<size_t> max_jpeg_bytes_{0};
  std::thread worker_;
};

/// Steady clock now [ns] (the Frame::state_ns clock).
uint64_t SteadyNowNs();

}  // namespace cox::channel

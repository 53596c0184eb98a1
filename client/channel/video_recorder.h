#pragma once
/// H.264 MP4 recording (OpenCV VideoWriter, fourcc avc1) with frame times
/// tied to sim time: the video has a fixed frame rate and video frame n shows
/// sim time t0 + n / fps, filled with the newest rendered frame at or before
/// that time. A channel that renders slower than the video rate repeats
/// frames; a faster one skips them; a paused sim adds none.

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace cox::channel {

class VideoRecorder {
 public:
  /// Opens path for width x height frames at fps. Throws std::runtime_error
  /// naming the file if OpenCV cannot open an avc1 writer for it.
  VideoRecorder(const std::string& path, double fps, int width_px, int height_px);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Adds a rendered frame (BGR, the recorder's size) showing sim time t_s.
  /// Sim time going back by more than one video frame (a reset, a server
  /// restart) or forward by more than max_gap_s continues the video from
  /// this frame instead of rewinding or filling the gap.
  void Add(const cv::Mat& bgr, double t_s);
  /// Finishes the file (also done by the destructor).
  void Close();

  long frames_written() const { return written_; }
  double fps() const { return fps_; }
  const std::string& path() const { return path_; }

  /// Gaps longer than this [s] are not filled with repeated frames.
  static constexpr double kMaxGapS = 5.0;

 private:
  std::string path_;
  double fps_;
  cv::VideoWriter writer_;
  bool started_{false};
  double t0_{0.0};  // sim time of video frame 0 (after rebasing)
  long next_{0};    // next video frame index
  double last_t_{0.0};
  long written_{0};
};

}  // namespace cox::channel

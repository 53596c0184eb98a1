#include "channel/video_recorder.h"

namespace cox::channel {

VideoRecorder::VideoRecorder(const std::string& path, double fps, int width_px, int height_px)
    : path_(path), fps_(fps) {
  if (!(fps > 0.0 && fps <= 240.0)) {
    throw std::runtime_error(path + ": video fps must be in (0, 240]");
  }
  writer_.open(path, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps,
               cv::Size(width_px, height_px), true);
  if (!writer_.isOpened()) {
    throw std::runtime_error(path + ": OpenCV cannot open an H.264 (avc1) MP4 writer");
  }
}

VideoRecorder::~VideoRecorder() { Close(); }

void VideoRecorder::Close() {
  if (writer_.isOpened()) writer_.release();
}

void VideoRecorder::Add(const cv::Mat& bgr, double t_s) {
  if (!writer_.isOpened()) return;
  const double frame_s = 1.0 / fps_;
  // Half a frame of slack: a frame rendered for exactly a slot's time fills it
  // despite rounding in the sim clock.
  const double eps = 0.5 * frame_s;
  if (!started_ || t_s < last_t_ - frame_s || t_s > last_t_ + kMaxGapS) {
    // Start, or continue after a jump: this frame takes the next slot.
    started_ = true;
    t0_ = t_s - static_cast<double>(next_) * frame_s;
  }
  last_t_ = t_s;
  // Every slot whose time has come shows this frame.
  while (t0_ + static_cast<double>(next_) * frame_s <= t_s + eps) {
    writer_.write(bgr);
    ++next_;
    ++written_;
  }
}

}  // namespace cox::channel

#pragma once
/// H.264 MP4 written by Debian's ffmpeg as a child process: raw BGR frames
/// go down a pipe, libx264 encodes them to yuv420p (avc1) at a fixed frame
/// rate, and `-movflags +faststart` puts the moov atom before mdat so a
/// browser plays and seeks the file while it downloads. OpenCV's writer can
/// do neither faststart nor the x264 preset; one ffmpeg process does both in
/// one pass, on its own threads, beside the renderer.
///
/// The file appears under its name only once ffmpeg finished it (written to
/// NAME.part, renamed), so a half-written video is never served.

#include <sys/types.h>

#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace cox::debrief {

struct Mp4Options {
  double fps{30.0};
  std::string preset{"veryfast"};  ///< x264 preset: speed against size
  int crf{23};                     ///< x264 quality (lower = better, larger)
  int threads{0};                  ///< x264 threads (0 = ffmpeg's choice)
  std::string ffmpeg{"ffmpeg"};    ///< program (found on PATH)
};

class Mp4Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Mp4Writer {
 public:
  /// Starts ffmpeg for width x height frames (both even). Throws Mp4Error
  /// ("PATH: cannot start ffmpeg (reason)").
  Mp4Writer(const std::string& path, int width_px, int height_px, const Mp4Options& o = {});
  /// Abort() unless Finish() was called.
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Sends one frame (BGR, the writer's size). Throws Mp4Error if ffmpeg
  /// went away (with the end of its log).
  void Write(const cv::Mat& bgr);
  /// Closes the pipe, waits for ffmpeg and moves the file into place.
  /// Throws Mp4Error with ffmpeg's message if it failed.
  void Finish();
  /// Kills ffmpeg and removes the partial file.
  void Abort();

  long frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string LogTail() const;

  std::string path_, part_, log_;
  int width_, height_;
  pid_t pid_{-1};
  int fd_{-1};
  long frames_{0};
};

}  // namespace cox::debrief

#include "debrief/mp4_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace cox::debrief {

Mp4Writer::Mp4Writer(const std::string& path, int w, int h, const Mp4Options& o)
    : path_(path), part_(path + ".part"), log_(path + ".ffmpeg.log"), width_(w), height_(h) {
  if (w <= 0 || h <= 0 || w % 2 || h % 2) {
    throw Mp4Error(path + ": frame size " + std::to_string(w) + "x" + std::to_string(h) +
                   " must be even (yuv420p)");
  }
  // A broken pipe is an error to report, not a signal that kills us.
  ::signal(SIGPIPE, SIG_IGN);
  char fps[32], crf[16], threads[16];
  std::snprintf(fps, sizeof fps, "%.6g", o.fps);
  std::snprintf(crf, sizeof crf, "%d", o.crf);
  std::snprintf(threads, sizeof threads, "%d", o.threads);
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  std::vector<std::string> args = {o.ffmpeg, "-hide_banner", "-nostdin", "-loglevel", "error",
                                   "-y", "-f", "rawvideo", "-pix_fmt", "bgr24", "-s", size,
                                   "-framerate", fps, "-i", "pipe:0", "-an", "-c:v", "libx264",
                                   "-preset", o.preset, "-crf", crf, "-threads", threads,
                                   "-pix_fmt", "yuv420p", "-tag:v", "avc1", "-r", fps,
                                   "-movflags", "+faststart", "-f", "mp4", part_};
  int pipe_fd[2];
  if (pipe2(pipe_fd, O_CLOEXEC) != 0) {
    throw Mp4Error(path + ": cannot start ffmpeg (pipe: " + std::strerror(errno) + ")");
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipe_fd[0], 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawnp(&pid_, o.ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(pipe_fd[0]);
  if (rc != 0) {
    close(pipe_fd[1]);
    pid_ = -1;
    throw Mp4Error(path + ": cannot start " + o.ffmpeg + " (" + std::strerror(rc) +
                   "); install Debian's ffmpeg");
  }
  fd_ = pipe_fd[1];
}

Mp4Writer::~Mp4Writer() {
  if (pid_ > 0 || fd_ >= 0) Abort();
}

std::string Mp4Writer::LogTail() const {
  std::ifstream in(log_);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (s.size() > 400) s = s.substr(s.size() - 400);
  return s.empty() ? "no message" : s;
}

void Mp4Writer::Write(const cv::Mat& bgr) {
  if (fd_ < 0) throw Mp4Error(path_ + ": the video is closed");
  if (bgr.cols != width_ || bgr.rows != height_ || bgr.type() != CV_8UC3) {
    throw Mp4Error(path_ + ": frame of the wrong size or type");
  }
  const cv::Mat c = bgr.isContinuous() ? bgr : bgr.clone();
  const char* p = reinterpret_cast<const char*>(c.data);
  size_t left = c.total() * c.elemSize();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      Abort();
      throw Mp4Error(path_ + ": ffmpeg stopped taking frames (" + why + "): " + LogTail());
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  ++frames_;
}

void Mp4Writer::Finish() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  if (pid_ <= 0) throw Mp4Error(path_ + ": the video was aborted");
  int st = 0;
  while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  std::error_code ec;
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    const std::string tail = LogTail();
    std::filesystem::remove(part_, ec);
    throw Mp4Error(path_ + ": ffmpeg failed: " + tail);
  }
  std::filesystem::rename(part_, path_, ec);
  if (ec) throw Mp4Error(path_ + ": cannot move the video into place (" + ec.message() + ")");
  std::filesystem::remove(log_, ec);
}

void Mp4Writer::Abort() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int st = 0;
    while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(part_, ec);
  std::filesystem::remove(log_, ec);
}

}  // namespace cox::debrief

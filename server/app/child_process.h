#pragma once
/// A bounded background child process for the server (debrief jobs): its own
/// process group, a lower CPU priority (nice) and a CPU-time limit, stdout
/// read line by line through a pipe, stderr into a log file; terminated with
/// SIGTERM, then SIGKILL of the whole group after a grace period. The real-time
/// loop never touches one: the job thread owns it.

#include <sys/types.h>

#include <string>
#include <vector>

namespace cox::app {

struct ChildLimits {
  /// SCHED_IDLE: the child (its threads and its own children, e.g. ffmpeg)
  /// runs only on CPU time nothing else wants. Off by default: on a machine
  /// kept busy by other work such a child starves (it may not even reach
  /// exec); nice 19 alone already left the loop's jitter unchanged
  /// (tests/bench/debrief_bench.cpp).
  bool idle_priority{false};
  int nice{19};                 ///< CPU niceness (0..19), inherited by its threads and children
  double cpu_limit_s{7200.0};   ///< RLIMIT_CPU, all threads together [s]
  std::string log_path;         ///< stderr goes here ("" = /dev/null)
};

class ChildProcess {
 public:
  /// Starts argv[0] (a path) with argv. Throws std::runtime_error naming the
  /// program if it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const ChildLimits& limits);
  /// Kills the group and reaps it if still running.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Waits up to timeout_s for a whole stdout line. True with *line set;
  /// false on timeout or at end of output (then eof()).
  bool ReadLine(std::string* line, double timeout_s);
  bool eof() const { return eof_; }
  /// SIGTERM to the group (the child cleans up).
  void Terminate();
  /// SIGKILL to the group.
  void Kill();
  /// Waits for the exit; returns the exit code, or 128 + signal.
  int Wait();
  /// Non-blocking: true (and *code) if it exited.
  bool Exited(int* code);
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_{-1};
  int out_fd_{-1};
  bool eof_{false};
  bool reaped_{false};
  int code_{-1};
  std::string buf_;
};

}  // namespace cox::app

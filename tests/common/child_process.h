#pragma once
// A program run by a test as a child process (the real coxswain-server,
// coxswain-channel, ...), stopped with SIGTERM and reaped on destruction.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

namespace cox::testing {

/// A loopback TCP port nobody listens on right now (for a program the test
/// starts with --port; the kernel could hand it out again before then).
inline int FreeLoopbackPort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  close(s);
  return ntohs(a.sin_port);
}

/// A child process started with execv; SIGTERM and reaped on destruction.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv, const std::string& log_path = "/dev/null") {
    pid_ = fork();
    if (pid_ == 0) {
      if (FILE* f = std::fopen(log_path.c_str(), "w")) {
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
      }
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Child() { Stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// SIGTERM, then waits; returns the exit code (-1 if killed by a signal).
  int Stop() {
    if (pid_ <= 0) return code_;
    kill(pid_, SIGTERM);
    int st = 0;
    waitpid(pid_, &st, 0);
    pid_ = -1;
    code_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return code_;
  }
  /// kill -9 (no goodbye, no flush), then waits; true if it died of it.
  bool Kill() {
    if (pid_ <= 0) return false;
    kill(pid_, SIGKILL);
    int st = 0;
    waitpid(pid_, &st, 0);
    pid_ = -1;
    code_ = -1;
    return WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL;
  }
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_{-1};
  int code_{-1};
};

}  // namespace cox::testing

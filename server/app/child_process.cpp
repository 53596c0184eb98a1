#include "app/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace cox::app {
namespace {

int Decode(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st); }

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const ChildLimits& lim) {
  if (argv.empty()) throw std::runtime_error("no program to run");
  int p[2];
  if (pipe2(p, O_CLOEXEC) != 0) {
    throw std::runtime_error(argv[0] + ": cannot start (pipe: " + std::strerror(errno) + ")");
  }
  // Everything the child needs is prepared before fork: after it, in a
  // threaded program, only async-signal-safe calls are allowed.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log = lim.log_path.empty() ? "/dev/null" : lim.log_path;
  rlimit cpu{};
  cpu.rlim_cur = static_cast<rlim_t>(std::ceil(lim.cpu_limit_s));
  cpu.rlim_max = cpu.rlim_cur + 10;
  int err_pipe[2];
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    close(p[0]);
    close(p[1]);
    throw std::runtime_error(argv[0] + ": cannot start (pipe: " + std::strerror(errno) + ")");
  }
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);
    setpriority(PRIO_PROCESS, 0, lim.nice);
    if (lim.idle_priority) {
      sched_param sp{};
      sched_setscheduler(0, SCHED_IDLE, &sp);
    }
    setrlimit(RLIMIT_CPU, &cpu);
    const int in = open("/dev/null", O_RDONLY);
    const int errf = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in >= 0) dup2(in, 0);
    dup2(p[1], 1);
    if (errf >= 0) dup2(errf, 2);
    execv(args[0], args.data());
    // Tell the parent why exec failed (errno), then leave.
    const int e = errno;
    (void)!write(err_pipe[1], &e, sizeof e);
    _exit(127);
  }
  close(p[1]);
  close(err_pipe[1]);
  if (pid_ < 0) {
    const int e = errno;
    close(p[0]);
    close(err_pipe[0]);
    throw std::runtime_error(argv[0] + ": cannot start (fork: " + std::strerror(e) + ")");
  }
  // Closed on exec (CLOEXEC): nothing to read means exec worked.
  int e = 0;
  ssize_t n;
  while ((n = read(err_pipe[0], &e, sizeof e)) < 0 && errno == EINTR) {
  }
  close(err_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof e)) {
    int st = 0;
    waitpid(pid_, &st, 0);
    reaped_ = true;
    close(p[0]);
    throw std::runtime_error(argv[0] + ": cannot start (" + std::strerror(e) + ")");
  }
  out_fd_ = p[0];
}

ChildProcess::~ChildProcess() {
  if (!reaped_ && pid_ > 0) {
    Kill();
    Wait();
  }
  if (out_fd_ >= 0) close(out_fd_);
}

bool ChildProcess::ReadLine(std::string* line, double timeout_s) {
  while (true) {
    const size_t nl = buf_.find('\n');
    if (nl != std::string::npos) {
      *line = buf_.substr(0, nl);
      buf_.erase(0, nl + 1);
      return true;
    }
    if (eof_) {
      if (buf_.empty()) return false;
      *line = std::move(buf_);
      buf_.clear();
      return true;
    }
    pollfd pf{out_fd_, POLLIN, 0};
    const int r = poll(&pf, 1, static_cast<int>(timeout_s * 1000));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    char tmp[4096];
    const ssize_t n = read(out_fd_, tmp, sizeof tmp);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      eof_ = true;
      continue;
    }
    buf_.append(tmp, static_cast<size_t>(n));
    // A child printing without newlines cannot grow the buffer forever.
    if (buf_.size() > (1u << 20)) buf_.erase(0, buf_.size() - 4096);
  }
}

void ChildProcess::Terminate() {
  if (!reaped_ && pid_ > 0) kill(-pid_, SIGTERM);
}

void ChildProcess::Kill() {
  if (!reaped_ && pid_ > 0) kill(-pid_, SIGKILL);
}

int ChildProcess::Wait() {
  if (reaped_) return code_;
  int st = 0;
  while (waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
  code_ = Decode(st);
  return code_;
}

bool ChildProcess::Exited(int* code) {
  if (!reaped_) {
    int st = 0;
    const pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r != pid_) return false;
    reaped_ = true;
    code_ = Decode(st);
  }
  *code = code_;
  return true;
}

}  // namespace cox::app

#pragma once
// A real PostgreSQL server for a test: Debian's initdb and pg_ctl
// (/usr/lib/postgresql/<version>/bin) make a cluster in a temporary folder
// and run it on a free loopback port, trust authentication for the user
// "coxswain", fsync off; stopped and removed on destruction. Run as root,
// the cluster belongs to "nobody" (PostgreSQL refuses to run as root).
// Available() is false only when the binaries are absent (deploy/install-deps.sh
// installs them).

#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "child_process.h"

namespace cox::testing {

class PgServer {
 public:
  PgServer() {
    bin_ = FindBin();
    if (bin_.empty()) return;
    dir_ = std::filesystem::temp_directory_path() /
           ("cox-pg-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
    if (::geteuid() == 0) {
      if (const passwd* pw = ::getpwnam("nobody")) {
        run_as_ = "runuser -u nobody -- ";
        if (::chown(dir_.c_str(), pw->pw_uid, pw->pw_gid) != 0) error_ = "cannot chown " + dir_.string();
      }
    }
    port_ = FreeLoopbackPort();
    const std::string init = run_as_ + bin_ + "/initdb -D " + data() + " -U coxswain -A trust -E UTF8 --no-sync >" +
                             dir_.string() + "/initdb.log 2>&1";
    if (std::system(init.c_str()) != 0) {
      error_ = "initdb failed: see " + dir_.string() + "/initdb.log";
      return;
    }
    Start();
  }
  ~PgServer() {
    if (!bin_.empty() && !dir_.empty()) {
      Stop();
      std::error_code ec;
      std::filesystem::remove_all(dir_, ec);
    }
  }
  PgServer(const PgServer&) = delete;
  PgServer& operator=(const PgServer&) = delete;

  /// The postgres binaries are installed.
  bool Available() const { return !bin_.empty(); }
  /// "" = running; else what went wrong.
  const std::string& error() const { return error_; }
  uint16_t port() const { return static_cast<uint16_t>(port_); }
  /// The connection URI of its "postgres" database.
  std::string url() const { return "postgresql://coxswain@127.0.0.1:" + std::to_string(port_) + "/postgres"; }

  /// Starts (again) on the same port and waits until it takes connections.
  bool Start() {
    const std::string cmd = run_as_ + bin_ + "/pg_ctl -D " + data() + " -l " + dir_.string() + "/server.log -w -t 60" +
                            " -o \"-p " + std::to_string(port_) + " -k " + dir_.string() +
                            " -c listen_addresses=127.0.0.1 -c fsync=off -c full_page_writes=off\" start >/dev/null 2>&1";
    running_ = std::system(cmd.c_str()) == 0;
    if (!running_) error_ = "pg_ctl start failed: see " + dir_.string() + "/server.log";
    return running_;
  }
  /// Stops at once (a database going down under the server).
  void Stop() {
    if (!running_) return;
    const std::string cmd = run_as_ + bin_ + "/pg_ctl -D " + data() + " -m immediate -w stop >/dev/null 2>&1";
    (void)std::system(cmd.c_str());
    running_ = false;
  }

 private:
  std::string data() const { return dir_.string() + "/data"; }

  static std::string FindBin() {
    std::vector<std::filesystem::path> found;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/usr/lib/postgresql", ec)) {
      if (std::filesystem::exists(e.path() / "bin" / "initdb")) found.push_back(e.path() / "bin");
    }
    if (found.empty()) return "";
    std::sort(found.begin(), found.end());
    return found.back().string();  // the newest version
  }

  std::string bin_;
  std::filesystem::path dir_;
  std::string run_as_;
  std::string error_;
  int port_{0};
  bool running_{false};
};

}  // namespace cox::testing

#pragma once
// Running the real programs (coxswain-channel, coxswain-server) from tests.

#include <sys/wait.h>

#include <cstdio>
#include <string>
#include <vector>

#include "../common/child_process.h"

namespace cox::channel::testing {

inline const std::string kChannelBin =
    std::string(COXSWAIN_BINARY_DIR) + "/client/coxswain-channel";
inline const std::string kServerBin = std::string(COXSWAIN_BINARY_DIR) + "/server/coxswain-server";

/// Runs a shell command, returns its stdout (and sets *status to the exit code).
inline std::string Run(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = pclose(p);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

/// The programs run as children (tests/common/child_process.h).
using ::cox::testing::Child;

}  // namespace cox::channel::testing

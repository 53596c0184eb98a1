#pragma once
// The real clients as child processes for the fault and restart tests: a
// coxswain-helm on a script, a coxswain-channel with small frames, and an
// observer process (Python, reading the state stream) that can be killed -9.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../common/child_process.h"
#include "../recording/temp_dir.h"
#include "common/connection.h"
#include "wire/framing.h"

namespace cox::testing {

inline const std::string kHelmBin = COXSWAIN_BINARY_DIR "/client/coxswain-helm";
inline const std::string kChannelBin = COXSWAIN_BINARY_DIR "/client/coxswain-channel";

/// A helm script that swings the helm +15 / -15 deg every sim second for an
/// hour (engine idle in neutral): a State's helm_deg shows which of the
/// helm's commands arrived last.
inline std::string WriteSwingScript(const TempDir& dir) {
  const std::string path = dir.File("swing.txt");
  std::ofstream out(path);
  for (int t = 0; t < 3600; ++t) out << t << " 0 N " << (t % 2 ? -15 : 15) << "\n";
  return path;
}

struct Swings {
  bool plus{false}, minus{false};
  bool both() const { return plus && minus; }
};

/// Watches `c`'s States until `boat` has been seen swung both ways (+15 and
/// -15 deg, the swing script) by `who`'s connected helm, or `timeout_s`
/// passes; returns what every boat in `also` did meanwhile (any owner).
inline std::map<std::string, Swings> WatchSwings(client::Connection* c, const std::string& boat,
                                                 const std::string& who, double timeout_s,
                                                 const std::vector<std::string>& also = {}) {
  std::map<std::string, Swings> seen;
  c->WaitFor(
      [&](const wire::State& s) {
        for (const auto& b : s.boats()) {
          if (b.name() != boat && std::find(also.begin(), also.end(), b.name()) == also.end()) continue;
          if (b.name() == boat && (b.owner() != who || !b.owner_connected())) continue;
          if (b.helm_deg() > 10) seen[b.name()].plus = true;
          if (b.helm_deg() < -10) seen[b.name()].minus = true;
        }
        return seen[boat].both();
      },
      timeout_s);
  return seen;
}

/// coxswain-helm -i IDENTITY -b BOAT on the swing script, its claim key in
/// `claim_file`, stderr and stdout into `log`.
inline std::unique_ptr<Child> StartHelm(uint16_t port, const std::string& identity,
                                        const std::string& boat, const std::string& script,
                                        const std::string& claim_file, const std::string& log,
                                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{kHelmBin, "-p", std::to_string(port), "-i", identity, "-b", boat,
                                "--script", script, "--claim-file", claim_file, "--print-rate", "0"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<Child>(argv, log);
}

/// coxswain-channel on boat 1 as channel `name`, 160x120 frames at 5 per second.
inline std::unique_ptr<Child> StartChannel(uint16_t port, const std::string& name, const std::string& log) {
  return std::make_unique<Child>(
      std::vector<std::string>{kChannelBin, "--server", "127.0.0.1:" + std::to_string(port), "--boat", "1",
                               "--camera", "chase", "--name", name, "--size", "160x120", "--send-fps", "5",
                               "--no-corridor"},
      log);
}

/// An observer in its own process (so it can be killed -9): says Hello as
/// `identity` and reads the stream until killed.
inline std::unique_ptr<Child> StartObserverProcess(uint16_t port, const std::string& identity,
                                                   const TempDir& dir) {
  wire::ClientMessage h;
  h.mutable_hello()->set_protocol_version(wire::kProtocolVersion);
  h.mutable_hello()->set_role(wire::ROLE_OBSERVER);
  h.mutable_hello()->set_identity(identity);
  const std::string hello = dir.File("hello-" + identity + ".bin");
  {
    std::ofstream out(hello, std::ios::binary);
    out << wire::EncodeMessage(h);
  }
  const std::string code =
      "import socket,sys\n"
      "s=socket.create_connection(('127.0.0.1',int(sys.argv[1])))\n"
      "s.sendall(open(sys.argv[2],'rb').read())\n"
      "while s.recv(65536): pass\n";
  return std::make_unique<Child>(
      std::vector<std::string>{"/usr/bin/python3", "-c", code, std::to_string(port), hello});
}

}  // namespace cox::testing

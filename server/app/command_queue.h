#pragma once
/// The mutex-protected hand-over from sessions (io threads) to the real-time
/// loop: instructor commands in arrival order, and the newest controls per
/// boat (older controls for the same boat are superseded, never queued).

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "coxswain.pb.h"
#include "net/hub.h"

namespace cox::boat {
struct BoatConfig;
}

namespace cox::app {

struct Scenario;

/// One instructor command waiting for the next tick.
struct Inbound {
  uint64_t session{0};   ///< who gets the CommandResult
  std::string who;       ///< for the event log
  wire::Command command;
  /// LoadScenario (a path or inline JSON), read and parsed beside the loop
  /// (app/scenario_reader.h): the parsed scenario, or why it could not be read.
  std::shared_ptr<const Scenario> scenario;
  /// SpawnBoat{boat_file}, read the same way: the parsed boat.
  std::shared_ptr<const boat::BoatConfig> boat_config;
  std::string prepare_error;
};

/// A session that joined or left.
struct Presence {
  uint64_t session{0};
  std::string who;        ///< "trainee tess (session 4)"
  wire::Role role{wire::ROLE_UNSPECIFIED};
  uint32_t boat{0};       ///< a trainee's boat
  bool joined{true};
};

class CommandQueue : public net::CommandSink {
 public:
  /// Commands beyond this many pending are refused (a runaway script): each
  /// gets its CommandResult (ERROR_OVERLOADED with its request_id), up to
  /// kMaxRefusals waiting; beyond that a session is flooding and is closed.
  static constexpr size_t kMaxPending = 1024;
  static constexpr size_t kMaxRefusals = 1u << 16;

  bool PushCommand(uint64_t session, const std::string& who, wire::Command cmd) override;
  /// A LoadScenario read by the ScenarioReader (or refused by it).
  bool PushPrepared(Inbound in);
  void PushControls(uint32_t boat, const wire::Controls& controls) override;
  void PushPresence(uint64_t session, const std::string& who, wire::Role role, uint32_t boat,
                    bool joined) override;

  /// Loop thread: takes everything pending. `overflowed` receives the
  /// commands that found the queue full, each with only its request id (to be refused).
  void Drain(std::vector<Inbound>* commands, std::map<uint32_t, wire::Controls>* controls,
             std::vector<Inbound>* overflowed);
  /// Loop thread: the joins and leaves since the last call, in order.
  void DrainPresence(std::vector<Presence>* out);

 private:
  std::mutex mu_;
  std::vector<Inbound> commands_;
  std::vector<Inbound> overflow_;
  std::map<uint32_t, wire::Controls> controls_;
  std::vector<Presence> presence_;
};

}  // namespace cox::app

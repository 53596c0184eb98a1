#pragma once
/// The server's replay (docs/replay.md), on the loop thread: the Replay
/// command (start, play, pause, seek, speed, step, stop, take over), the
/// refusal of world-changing commands while the live world is held, and the
/// frames a replay publishes through the hub in place of the live State.

#include <chrono>
#include <future>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/replay.h"
#include "net/hub.h"
#include "physics/world.h"

namespace cox::app {

class RecordingControl;

class ReplayControl {
 public:
  using Clock = std::chrono::steady_clock;

  /// `recordings_dir`: where ReplayStart names are looked up.
  ReplayControl(physics::World& world, LoopControl& control, CommandProcessor& processor,
                net::Hub& hub, RecordingControl* recording, std::string recordings_dir);

  bool active() const { return player_ != nullptr; }
  /// Changes whenever the live world's clock must be re-anchored (replay
  /// start, stop, take-over).
  uint64_t epoch() const { return epoch_; }

  /// A Replay command from `session`. Never throws. A start opens and
  /// indexes the file on a thread of its own (an hour is ~1 s of disk): its
  /// result is deferred and comes from News().
  Outcome Apply(const std::string& who, const wire::Replay& r, uint64_t session, uint64_t request,
                Clock::time_point now);
  /// A start whose index is ready (or failed): its result, for its session.
  std::vector<std::pair<Outcome, uint64_t>> News(Clock::time_point now);
  /// `coxswain-server --replay FILE`: any path. Throws recording::RecordingError.
  Outcome StartFile(const std::string& who, const std::string& path, Clock::time_point now);
  /// "" if `c` may run now, else why not (the live world is held in replay).
  std::string Refuses(const wire::Command& c) const;

  /// At the state rate while active: publishes the State shown when it
  /// changed (and once a second), broadcasts the recorded Events passed.
  /// `tick` is the live stream's counter (incremented per frame). Returns
  /// events of its own (replay ended / failed) for the caller to broadcast.
  std::vector<wire::Event> Publish(Clock::time_point now, uint64_t* tick);

 private:
  /// Makes `player` the replay (the live world held from now).
  Outcome Activate(const std::string& who, std::unique_ptr<ReplayPlayer> player, double index_ms);
  Outcome Stop(const std::string& who, const std::string& why_event);
  Outcome TakeOver(const std::string& who, const wire::TakeOver& t);
  std::string Describe() const;

  physics::World& world_;
  LoopControl& control_;
  CommandProcessor& processor_;
  net::Hub& hub_;
  RecordingControl* recording_;
  std::string dir_;
  std::unique_ptr<ReplayPlayer> player_;
  std::vector<std::shared_ptr<const std::string>> events_;  ///< reused
  uint64_t epoch_{0};
  uint32_t marks_revision_{0};
  Clock::time_point last_sent_{}, marks_sent_{};
  bool marks_due_{true};
  /// A start being indexed on its own thread.
  struct Pending {
    std::future<std::unique_ptr<ReplayPlayer>> player;
    std::string who;
    uint64_t session{0}, request{0};
    Clock::time_point began{};
  };
  std::unique_ptr<Pending> pending_;
};

}  // namespace cox::app

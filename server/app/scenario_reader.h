#pragma once
/// Files a client names are read and parsed here, on a thread of its own,
/// and only the parsed result goes to the real-time loop: LoadScenario (a
/// path, or inline JSON, whose boats name boat files) and SpawnBoat{boat_file}.
/// A slow disk, a huge file or a FIFO never stalls the physics or the State
/// stream (issue 14, "file reads on the loop thread"). Every other command,
/// control and presence passes straight to the CommandQueue — except that a
/// session's commands keep their order: while a read of that session waits,
/// its later commands wait behind it (other sessions' do not).

#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "app/command_queue.h"

namespace cox::app {

class ScenarioReader : public net::CommandSink {
 public:
  /// Reads waiting beyond this are refused at once.
  static constexpr size_t kMaxWaiting = 16;
  /// Commands waiting behind their session's read beyond this are refused.
  static constexpr size_t kMaxWaitingBehind = 1024;

  explicit ScenarioReader(CommandQueue& queue);
  /// Where saved scenarios are (a bare name loads NAME.json from there); set before sessions start.
  void SetScenariosDir(const std::string& dir) { scenarios_dir_ = dir; }
  ~ScenarioReader() override;
  ScenarioReader(const ScenarioReader&) = delete;
  ScenarioReader& operator=(const ScenarioReader&) = delete;

  bool PushCommand(uint64_t session, const std::string& who, wire::Command cmd) override;
  void PushControls(uint32_t boat, const wire::Controls& controls) override;
  void PushPresence(uint64_t session, const std::string& who, wire::Role role, uint32_t boat,
                    bool joined) override;

 private:
  void Run();
  CommandQueue& queue_;
  std::string scenarios_dir_{"scenarios"};
  std::mutex mu_;
  std::condition_variable cv_;
  struct Waiting {
    Inbound in;
    bool read{false};  ///< a file to read (else only waiting for its session's read)
  };
  std::deque<Waiting> waiting_;
  size_t reads_waiting_{0};   ///< reads not yet handed on (waiting or being read)
  size_t behind_waiting_{0};  ///< commands waiting behind their session's read
  std::map<uint64_t, size_t> pending_reads_;  ///< session → its reads not yet handed on
  bool stop_{false};
  std::thread thread_;
};

}  // namespace cox::app

#pragma once
/// LoadScenario{path} is read and parsed here, on a thread of its own, and
/// only the parsed Scenario goes to the real-time loop: a slow disk, a huge
/// file or a FIFO named by the instructor never stalls the physics or the
/// State stream (issue 14, "file reads on the loop thread"). Every other
/// command, control and presence passes straight to the CommandQueue. The
/// loaded scenario reaches the loop in the order its read finishes; commands
/// sent after it may be applied first (a client waits for its result).

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "app/command_queue.h"

namespace cox::app {

class ScenarioReader : public net::CommandSink {
 public:
  /// Loads waiting to be read beyond this are refused at once.
  static constexpr size_t kMaxWaiting = 16;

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
  std::deque<Inbound> waiting_;
  bool stop_{false};
  std::thread thread_;
};

}  // namespace cox::app

#include "app/scenario_reader.h"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "app/scenario.h"
#include "app/scenario_writer.h"
#include "boat/boat_config.h"

namespace cox::app {

ScenarioReader::ScenarioReader(CommandQueue& queue) : queue_(queue) {
  thread_ = std::thread([this] { Run(); });
}

ScenarioReader::~ScenarioReader() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool ScenarioReader::PushCommand(uint64_t session, const std::string& who, wire::Command cmd) {
  if (!(cmd.has_load_scenario() && cmd.load_scenario().source_case() == wire::LoadScenario::kPath)) {
    return queue_.PushCommand(session, who, std::move(cmd));
  }
  std::unique_lock lock(mu_);
  if (waiting_.size() >= kMaxWaiting) {
    lock.unlock();
    Inbound refused{session, who, std::move(cmd), nullptr, ""};
    refused.prepare_error = "too many scenario files waiting to be read; try again";
    return queue_.PushPrepared(std::move(refused));
  }
  waiting_.push_back(Inbound{session, who, std::move(cmd), nullptr, ""});
  lock.unlock();
  cv_.notify_one();
  return true;
}

void ScenarioReader::PushControls(uint32_t boat, const wire::Controls& controls) {
  queue_.PushControls(boat, controls);
}

void ScenarioReader::PushPresence(uint64_t session, const std::string& who, wire::Role role,
                                  uint32_t boat, bool joined) {
  queue_.PushPresence(session, who, role, boat, joined);
}

void ScenarioReader::Run() {
  for (;;) {
    Inbound in;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !waiting_.empty(); });
      if (stop_) return;
      in = std::move(waiting_.front());
      waiting_.pop_front();
    }
    const std::string path = ResolveScenarioPath(in.command.load_scenario().path(), scenarios_dir_);
    try {
      in.scenario = std::make_shared<const Scenario>(LoadScenarioFile(path));
    } catch (const ScenarioError& e) {
      in.prepare_error = e.what();
    } catch (const boat::ConfigError& e) {
      in.prepare_error = e.what();
    } catch (const std::exception& e) {
      in.prepare_error = path + ": " + e.what();
    }
    if (!in.prepare_error.empty()) spdlog::info("{}: scenario refused: {}", in.who, in.prepare_error);
    queue_.PushPrepared(std::move(in));
  }
}

}  // namespace cox::app

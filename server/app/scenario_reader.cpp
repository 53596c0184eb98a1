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
  // Everything that reads a file a client names, or parses a large text:
  // LoadScenario (a path, or inline JSON whose boats name files) and
  // SpawnBoat{boat_file}. The rest goes straight to the loop.
  const bool load = cmd.has_load_scenario() && cmd.load_scenario().source_case() != wire::LoadScenario::SOURCE_NOT_SET;
  const bool spawn_file = cmd.has_spawn_boat() && !cmd.spawn_boat().boat_file().empty();
  const bool read = load || spawn_file;
  std::unique_lock lock(mu_);
  auto pending = pending_reads_.find(session);
  if (!read && pending == pending_reads_.end()) {
    lock.unlock();
    return queue_.PushCommand(session, who, std::move(cmd));
  }
  // A session's commands keep their order: while a read of its is waiting,
  // its other commands wait behind it.
  const size_t cap = read ? kMaxWaiting : kMaxWaitingBehind;
  const size_t now = read ? reads_waiting_ : behind_waiting_;
  if (now >= cap) {
    lock.unlock();
    Inbound refused{session, who, std::move(cmd), nullptr, nullptr, ""};
    refused.prepare_error = read ? "too many files waiting to be read; try again"
                                 : "too many commands waiting behind a file being read; try again";
    return queue_.PushPrepared(std::move(refused));
  }
  if (read) {
    ++reads_waiting_;
    ++pending_reads_[session];
  } else {
    ++behind_waiting_;
  }
  waiting_.push_back(Waiting{Inbound{session, who, std::move(cmd), nullptr, nullptr, ""}, read});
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
    bool read = false;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !waiting_.empty(); });
      if (stop_) return;
      in = std::move(waiting_.front().in);
      read = waiting_.front().read;
      waiting_.pop_front();
      if (!read) --behind_waiting_;
    }
    if (!read) {
      queue_.PushPrepared(std::move(in));
      continue;
    }
    std::string what = "scenario";
    std::string source;
    try {
      if (in.command.has_spawn_boat()) {
        what = "boat file";
        source = in.command.spawn_boat().boat_file();
        in.boat_config = std::make_shared<const boat::BoatConfig>(boat::LoadBoatConfig(source));
      } else if (in.command.load_scenario().source_case() == wire::LoadScenario::kPath) {
        source = ResolveScenarioPath(in.command.load_scenario().path(), scenarios_dir_);
        in.scenario = std::make_shared<const Scenario>(LoadScenarioFile(source));
      } else {
        source = "scenario from " + in.who;
        in.scenario = std::make_shared<const Scenario>(ParseScenarioText(in.command.load_scenario().json(), source));
      }
    } catch (const ScenarioError& e) {
      in.prepare_error = e.what();
    } catch (const boat::ConfigError& e) {
      in.prepare_error = e.what();
    } catch (const std::exception& e) {
      in.prepare_error = source + ": " + e.what();
    }
    if (!in.prepare_error.empty()) spdlog::info("{}: {} refused: {}", in.who, what, in.prepare_error);
    const uint64_t session = in.session;
    queue_.PushPrepared(std::move(in));
    // Only now: a command of this session arriving meanwhile waited behind it.
    std::lock_guard lock(mu_);
    --reads_waiting_;
    if (auto it = pending_reads_.find(session); it != pending_reads_.end() && --it->second == 0) {
      pending_reads_.erase(it);
    }
  }
}

}  // namespace cox::app

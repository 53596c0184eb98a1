#include "app/command_queue.h"

namespace cox::app {

bool CommandQueue::PushCommand(uint64_t session, const std::string& who, wire::Command cmd) {
  return PushPrepared(Inbound{session, who, std::move(cmd), nullptr, nullptr, ""});
}

bool CommandQueue::PushPrepared(Inbound in) {
  std::lock_guard lock(mu_);
  if (commands_.size() < kMaxPending) {
    commands_.push_back(std::move(in));
    return true;
  }
  // Overflowed commands keep only what is needed to refuse them.
  if (overflow_.size() >= kMaxRefusals) return false;
  wire::Command refused;
  refused.set_request_id(in.command.request_id());
  overflow_.push_back(Inbound{in.session, std::string(), std::move(refused), nullptr, nullptr, ""});
  return true;
}

void CommandQueue::PushControls(uint32_t boat, const wire::Controls& controls) {
  std::lock_guard lock(mu_);
  controls_[boat] = controls;
}

void CommandQueue::PushPresence(uint64_t session, const std::string& who, wire::Role role,
                                uint32_t boat, bool joined) {
  std::lock_guard lock(mu_);
  // Bounded like the commands: a flood of connections cannot grow it without end.
  if (presence_.size() >= kMaxPending) return;
  presence_.push_back(Presence{session, who, role, boat, joined});
}

void CommandQueue::DrainPresence(std::vector<Presence>* out) {
  out->clear();
  std::lock_guard lock(mu_);
  out->swap(presence_);
}

void CommandQueue::Drain(std::vector<Inbound>* commands,
                         std::map<uint32_t, wire::Controls>* controls,
                         std::vector<Inbound>* overflowed) {
  commands->clear();
  controls->clear();
  overflowed->clear();
  std::lock_guard lock(mu_);
  commands->swap(commands_);
  controls->swap(controls_);
  overflowed->swap(overflow_);
}

}  // namespace cox::app

#include "net/claims.h"

#include <algorithm>
#include <chrono>
#include <random>

#include <fmt/format.h>

#include "net/same_secret.h"
#include "net/snapshot.h"

namespace cox::net {

uint64_t SteadyNowNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

namespace {

/// 128 random bits as hex, from the OS's generator.
std::string NewClaimKey() {
  std::random_device rd;
  std::string out;
  for (int i = 0; i < 4; ++i) out += fmt::format("{:08x}", rd());
  return out;
}

}  // namespace

bool ClaimRegistry::Expired(const Holder& h, std::chrono::steady_clock::time_point now) const {
  return h.session == 0 &&
         std::chrono::duration<double>(now - h.since_closed).count() > hold_s_;
}

ClaimRegistry::Result ClaimRegistry::Claim(uint32_t boat, const std::string& identity,
                                           uint64_t session, const std::string& key,
                                           std::string* holder, std::string* key_out) {
  std::lock_guard lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  std::string new_key;
  auto it = by_boat_.find(boat);
  if (it != by_boat_.end() && !Expired(it->second, now)) {
    if (it->second.identity != identity) {
      *holder = it->second.identity;
      return Result::kTakenByOther;
    }
    if (key.empty() || !SameSecret(key, it->second.key)) {
      *holder = it->second.identity;
      return Result::kKeyRequired;
    }
    new_key = it->second.key;  // the holder's helm again: same key
  } else {
    new_key = NewClaimKey();
  }
  // One boat per identity: release any other boat it held.
  for (auto o = by_boat_.begin(); o != by_boat_.end();) {
    o = (o->first != boat && o->second.identity == identity) ? by_boat_.erase(o) : std::next(o);
  }
  for (auto o = parked_.begin(); o != parked_.end();) {
    o = o->second.identity == identity ? parked_.erase(o) : std::next(o);
  }
  by_boat_[boat] = Holder{identity, session, new_key, {}};
  *key_out = new_key;
  return Result::kClaimed;
}

std::optional<uint32_t> ClaimRegistry::BoatOf(const std::string& identity) const {
  std::lock_guard lock(mu_);
  for (const auto& [boat, h] : by_boat_) {
    if (h.identity == identity) return boat;
  }
  return std::nullopt;
}

std::string ClaimRegistry::OwnerOf(uint32_t boat) const {
  std::lock_guard lock(mu_);
  auto it = by_boat_.find(boat);
  // An expired claim shows as free: anyone may take the boat.
  return it == by_boat_.end() || Expired(it->second, std::chrono::steady_clock::now())
             ? std::string()
             : it->second.identity;
}

uint64_t ClaimRegistry::SteeringSession(uint32_t boat) const {
  std::lock_guard lock(mu_);
  auto it = by_boat_.find(boat);
  return it == by_boat_.end() ? 0 : it->second.session;
}

bool ClaimRegistry::OwnerConnected(uint32_t boat) const {
  std::lock_guard lock(mu_);
  auto it = by_boat_.find(boat);
  return it != by_boat_.end() && it->second.session != 0;
}

bool ClaimRegistry::IsSteering(uint32_t boat, uint64_t session) const {
  std::lock_guard lock(mu_);
  auto it = by_boat_.find(boat);
  return it != by_boat_.end() && it->second.session == session && session != 0;
}

void ClaimRegistry::SessionClosed(uint64_t session) {
  std::lock_guard lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  for (auto& [boat, h] : by_boat_) {
    if (h.session == session) {
      h.session = 0;
      h.since_closed = now;
    }
  }
  for (auto o = parked_.begin(); o != parked_.end();) {
    o = o->second.session == session ? parked_.erase(o) : std::next(o);
  }
}

void ClaimRegistry::BoatRemoved(uint32_t boat) {
  std::lock_guard lock(mu_);
  Park(boat);
}

void ClaimRegistry::BoatAdded(uint32_t boat) {
  std::lock_guard lock(mu_);
  auto it = parked_.find(boat);
  if (it == parked_.end()) return;
  if (by_boat_.count(boat) == 0) by_boat_[boat] = it->second;
  parked_.erase(it);
}

void ClaimRegistry::Park(uint32_t boat) {
  auto it = by_boat_.find(boat);
  if (it == by_boat_.end()) return;
  if (it->second.session != 0) parked_[boat] = it->second;
  by_boat_.erase(it);
}

void ClaimRegistry::RetainOnly(const std::vector<uint32_t>& alive) {
  std::lock_guard lock(mu_);
  for (auto it = by_boat_.begin(); it != by_boat_.end();) {
    bool keep = false;
    for (uint32_t id : alive) keep = keep || id == it->first;
    const auto next = std::next(it);
    if (!keep) Park(it->first);
    it = next;
  }
}

}  // namespace cox::net

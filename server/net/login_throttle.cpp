#include "net/login_throttle.h"

#include <algorithm>
#include <cmath>

namespace cox::net {

double LoginThrottle::WaitS(const std::string& address, Clock::time_point now) const {
  std::lock_guard lock(mu_);
  auto it = by_address_.find(address);
  if (it == by_address_.end() || now >= it->second.blocked_until) return 0.0;
  return std::chrono::duration<double>(it->second.blocked_until - now).count();
}

void LoginThrottle::Failed(const std::string& address, Clock::time_point now) {
  std::lock_guard lock(mu_);
  if (by_address_.size() >= kMaxAddresses && by_address_.count(address) == 0) {
    auto oldest = std::min_element(by_address_.begin(), by_address_.end(),
                                   [](const auto& a, const auto& b) { return a.second.last < b.second.last; });
    by_address_.erase(oldest);
  }
  Record& r = by_address_[address];
  // Failures a minute apart are a person mistyping, not a guesser.
  if (r.failures > 0 && now - r.first > std::chrono::minutes(1) && now >= r.blocked_until) r.failures = 0;
  if (r.failures == 0) r.first = now;
  ++r.failures;
  r.last = now;
  if (r.failures >= kFreeFailures) {
    const double s = std::min(600.0, 30.0 * std::pow(2.0, r.failures - kFreeFailures));
    r.blocked_until = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
}

void LoginThrottle::Succeeded(const std::string& address) {
  std::lock_guard lock(mu_);
  by_address_.erase(address);
}

std::string AddressOf(const std::string& remote) {
  const size_t colon = remote.rfind(':');
  if (colon == std::string::npos || (!remote.empty() && remote.back() == ']')) return remote;
  return remote.substr(0, colon);
}

}  // namespace cox::net

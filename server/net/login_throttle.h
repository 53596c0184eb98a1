#pragma once
/// Back-off after failed instructor logins, per remote address: after
/// kFreeFailures wrong tokens within a minute, that address's instructor
/// Hellos are refused for 30 s, doubling with each further failure up to
/// 10 min; a right token clears it. Guessing the token from one machine
/// becomes slow, and the instructor at another machine is unaffected.
/// Thread-safe; bounded (the oldest addresses are forgotten).

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace cox::net {

class LoginThrottle {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr int kFreeFailures = 5;
  static constexpr size_t kMaxAddresses = 4096;

  /// Seconds this address must still wait (0 = it may try).
  double WaitS(const std::string& address, Clock::time_point now) const;
  void Failed(const std::string& address, Clock::time_point now);
  void Succeeded(const std::string& address);

 private:
  struct Record {
    int failures{0};
    Clock::time_point first{};     ///< of the failures counted
    Clock::time_point blocked_until{};
    Clock::time_point last{};
  };
  mutable std::mutex mu_;
  std::map<std::string, Record> by_address_;
};

/// "1.2.3.4" of "1.2.3.4:5678" ("[::1]:5678" gives "[::1]").
std::string AddressOf(const std::string& remote);

}  // namespace cox::net

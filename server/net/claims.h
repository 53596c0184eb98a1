#pragma once
/// Which trainee identity holds which boat. A claim comes with a claim key,
/// a random secret the server gives the claiming helm in its Welcome: the
/// identity is public (every State shows a boat's owner), the key is not.
/// A boat stays with its holder across disconnects for `hold_s`, so a helm
/// that reconnects with its key (coxswain-helm keeps it in a file) gets its
/// boat back and becomes the steering session; the same identity without
/// the key is refused, and after `hold_s` with no session anyone may claim
/// the boat (issue 14, "boat hijack").
/// Thread-safe: sessions (io threads) claim, the loop reads owners for State.

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace cox::net {

class ClaimRegistry {
 public:
  enum class Result { kClaimed, kTakenByOther, kKeyRequired };

  explicit ClaimRegistry(double hold_s = 300.0) : hold_s_(hold_s) {}

  /// Gives `boat` to `identity` and makes `session` its steering session.
  /// A boat held (and not expired) by the same identity is taken over only
  /// with its claim `key`; a free or expired boat gets a new key. The key
  /// is returned in *key_out. An identity holds at most one boat: claiming
  /// another releases the old. Returns kTakenByOther (and *holder) if
  /// another identity holds it, kKeyRequired if `key` is not its key.
  Result Claim(uint32_t boat, const std::string& identity, uint64_t session,
               const std::string& key, std::string* holder, std::string* key_out);
  /// The boat this identity holds, if any.
  std::optional<uint32_t> BoatOf(const std::string& identity) const;
  /// The identity holding the boat ("" if free).
  std::string OwnerOf(uint32_t boat) const;
  /// The boat's steering session (0 = none connected).
  uint64_t SteeringSession(uint32_t boat) const;
  /// True if the boat's holder has a live session (its helm is connected).
  bool OwnerConnected(uint32_t boat) const;
  /// True if `session` is the current steering session of `boat`.
  bool IsSteering(uint32_t boat, uint64_t session) const;
  /// The session ended: its boat stays claimed by its identity, but nobody steers it.
  void SessionClosed(uint64_t session);
  /// The boat left the world: whoever held it holds nothing now. A claim
  /// with a live session is parked: the helm steers again when a boat with
  /// that id comes back (ids follow names, app/commands.h), until its session
  /// ends or its identity claims another boat.
  void BoatRemoved(uint32_t boat);
  /// A boat entered the world: a parked claim on its id is live again.
  void BoatAdded(uint32_t boat);
  /// Parks the claims on boats not in `alive`; call after a scenario load
  /// (then BoatAdded for the boats that came back).
  void RetainOnly(const std::vector<uint32_t>& alive);

 private:
  struct Holder {
    std::string identity;
    uint64_t session{0};  ///< 0 = no live session
    std::string key;      ///< the claim key (hex)
    std::chrono::steady_clock::time_point since_closed{};  ///< when session became 0
  };
  void Park(uint32_t boat);  ///< with mu_ held
  /// No session for longer than hold_s (with mu_ held).
  bool Expired(const Holder& h, std::chrono::steady_clock::time_point now) const;
  const double hold_s_;
  mutable std::mutex mu_;
  std::map<uint32_t, Holder> by_boat_;
  std::map<uint32_t, Holder> parked_;  ///< claims on boats that left, with a live session
};

}  // namespace cox::net

#pragma once
/// Motion cueing inside the server (SPEC §1 "Motion cueing", docs/motion.md):
/// one MotionCueing per configured platform, bound to a boat by name, stepped
/// after every physics step with that boat's specific force and angular
/// velocity at the helm, its newest PlatformCommand kept for the state stream
/// and offered to the platform's UDP sender (non-blocking: a datagram that
/// would block is dropped and counted). Loop thread only.
///
/// The platform's state belongs to the platform, not to the boat: when its
/// boat is reset the washout forgets (ResetWashout) and the commanded pose
/// glides back to neutral under the limits; when its boat is removed the
/// binding and the washout memory go, and the platform is fed the rest input
/// so it glides to neutral too and keeps its datagram stream alive. A boat of
/// the same name spawned later picks the platform up where it is — a real
/// platform never jumps.

#include <boost/asio/io_context.hpp>
#include <memory>
#include <string>
#include <vector>

#include "motion/motion_config.h"
#include "motion/motion_cueing.h"
#include "motion_udp/platform_udp_sender.h"
#include "physics/world.h"

namespace cox::app {

/// One platform: model, mutable state, newest command, output.
struct PlatformSlot {
  motion::MotionConfig config{};
  std::unique_ptr<motion::MotionCueing> cueing;  ///< immutable model
  motion::MotionCueingState state{};
  motion::PlatformCommand command{};             ///< newest command (neutral before the first step)
  std::unique_ptr<motion::PlatformUdpSender> udp;  ///< null when udp.enabled is false
  physics::BoatId boat{physics::kNoBoat};        ///< bound boat, kNoBoat = none present
  int boat_resets{0};  ///< the bound boat's BoatState::resets seen last step (bad-number resets)
};

class MotionOutput {
 public:
  /// Builds every platform's cueing and opens the UDP senders of those with
  /// udp.enabled. Throws std::runtime_error naming the platform and the field
  /// ("motion: platforms[1] 'bay-2': udp.host: cannot resolve ...") and for two
  /// platforms assigned to the same boat.
  MotionOutput(boost::asio::io_context& io, const std::vector<motion::MotionConfig>& configs);

  /// Binds platforms to the world's boats by name; call after boats were
  /// added or removed (spawn, remove, scenario). A platform whose boat went
  /// away (or changed id) forgets its washout and glides to neutral.
  void SyncBoats(const physics::World& world);
  /// The boat was reset (ResetBoat command, a fault or a runaway): its platform's washout forgets.
  void BoatReset(physics::BoatId id);
  /// One step after World::Step: feeds every platform, keeps the command,
  /// offers it to the UDP sender at the world's sim time. Never throws.
  void Step(const physics::World& world);

  /// The platform bound to a boat, or nullptr.
  const PlatformSlot* ForBoat(physics::BoatId id) const;
  const std::vector<PlatformSlot>& platforms() const { return platforms_; }
  bool empty() const { return platforms_.empty(); }

 private:
  std::vector<PlatformSlot> platforms_;
};

}  // namespace cox::app

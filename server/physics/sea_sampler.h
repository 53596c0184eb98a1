#pragma once
/// The sea around one boat, sampled at two times T = 0.05 s apart and blended
/// linearly for each physics step in between: the inverted 16-wave queries of
/// the patch then run at 20 Hz instead of at the physics rate. Linear
/// interpolation in time errs by at most A (omega T)^2 / 8: under 0.3 % of a
/// component's amplitude for omega <= 4 rad/s (periods >= 1.6 s), far inside
/// the patch's 1 cm budget. While the boat stays inside the grid, each new
/// interval reuses the previous later sample and takes one new one; the pair
/// is resampled whole when the boat leaves its coverage or the sea changes.

#include <cstdint>

#include "physics/boat_snapshot.h"
#include "sea/sea_patch.h"

namespace cox::physics {

class SeaSampler {
 public:
  static constexpr double kInterval_s = 0.05;

  /// The patch for time t around a boat whose CoM is at (x, y) moving at
  /// (vx, vy), with cubes within `radius_m` of the CoM. `sea_version` changes
  /// whenever the sea parameters change.
  const sea::SeaPatch& At(const sea::Sea& sea, uint64_t sea_version, double t, double x, double y,
                          double vx, double vy, double radius_m);
  /// Forgets the samples (after a reset or a teleport).
  void Invalidate() { valid_ = false; rebuild_ = false; }
  /// Where the pair lies now (part of a boat's snapshot; the patches are not).
  SeaGrid grid() const { return {valid_, ta_, cx_, cy_, half_}; }
  /// Puts the pair back on `g` for the current sea: the next At() samples
  /// the same two patches there again (a pure function of the grid and the
  /// sea), so a restored boat reads exactly the sea the original read.
  void Restore(const SeaGrid& g);
  const sea::SeaPatch& current() const { return now_; }
  /// Patch samples taken so far (each one inverts the sea at every grid node).
  long samples() const { return samples_; }

 private:
  sea::SeaPatch a_, b_, now_;
  double ta_{0.0};                   // time of a_; b_ is at ta_ + kInterval_s
  double cx_{0.0}, cy_{0.0}, half_{0.0};  // the pair's grid
  uint64_t version_{0};
  bool valid_{false};
  bool rebuild_{false};              // Restore(): resample a_, b_ on the grid at the next At()
  long samples_{0};
};

}  // namespace cox::physics

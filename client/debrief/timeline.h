#pragma once
/// Poses and telemetry at any sim time of a loaded exercise, interpolated
/// between the recorded States (30 per sim second) so a 30 fps video whose
/// frames fall between States moves smoothly: positions and scalars linearly,
/// orientations by slerp, headings the short way round north. Pure.

#include <memory>
#include <optional>

#include "channel/scene.h"
#include "channel/scene_wire.h"
#include "debrief/exercise.h"

namespace cox::debrief {

class Timeline {
 public:
  explicit Timeline(const Exercise& ex) : ex_(ex) {}

  /// Index of the last State at or before t (0 before the first).
  size_t IndexAt(double t_s) const;
  /// The boat at t: interpolated between the States around t when it is in
  /// both, else the nearer one's; nullopt if the boat is in neither.
  std::optional<BoatSample> BoatAt(uint32_t id, double t_s) const;
  /// Wind (mean speed m/s, from deg) at t, interpolated.
  void WindAt(double t_s, double* speed_mps, double* from_deg) const;
  /// What the renderer draws at t: boats and traffic interpolated, the sea
  /// of the State before t (rebuilt only when its parameters change), the course.
  channel::Scene SceneAt(double t_s);

  const Exercise& exercise() const { return ex_; }

 private:
  const Exercise& ex_;
  channel::SeaCache seas_;
};

/// a + (b - a) f for headings in degrees, the short way round; result in [0, 360).
double LerpHeadingDeg(double a, double b, double f);
/// Interpolation between two samples of one boat (f in [0, 1]).
BoatSample Lerp(const BoatSample& a, const BoatSample& b, double f);

}  // namespace cox::debrief

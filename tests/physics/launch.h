#pragma once
// For the physics tests: a boat launched at speed. Added at (x, y) heading
// `heading_deg`, afloat, then moving at `kn` ahead with the engine in neutral
// (through the take-over restart, World::RestoreBoat).

#include <cmath>
#include <string>

#include "math/units.h"
#include "physics/world.h"

namespace cox::physics::test_support {

inline BoatId Launch(World& w, const std::string& name, double x, double y, double heading_deg,
                     double kn) {
  BoatDef d;
  d.name = name;
  d.spawn = {x, y, heading_deg};
  d.controls = {0.0, Gear::kNeutral, 0.0};
  const BoatId id = w.AddBoat(d);
  const BoatState s = w.Boat(id);
  BoatRestart r;
  r.position_m = s.position_m;
  r.orientation = s.orientation;
  const double h = DegToRad(heading_deg);
  r.velocity_mps = Eigen::Vector3d(std::sin(h), std::cos(h), 0.0) * KnotsToMps(kn);
  r.controls = d.controls;
  r.engine_omega_revps = s.engine_omega_revps;
  w.RestoreBoat(id, r);
  return id;
}

}  // namespace cox::physics::test_support

#pragma once
/// The course's buoys as floating bodies in the World (physics/buoy_body.h:
/// they heave, tilt, get knocked and come back on their moorings) and their
/// live poses in the State (State.buoys, in the Course's order).

#include "coxswain.pb.h"
#include "course/course.h"
#include "physics/world.h"

namespace cox::app {

/// Replaces every buoy in the world by the course's, moored where charted
/// (BuoyDef defaults: a 0.7 m x 1.2 m can on 8 m of line). World ids follow
/// the course's order.
void PlaceBuoys(physics::World& world, const course::Course& course);

/// Each buoy's pose (foot, orientation, tilt, offset) into State.buoys.
void BuoysToWire(const physics::World& world, wire::State* out);

}  // namespace cox::app

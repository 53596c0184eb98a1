#pragma once
/// The squall front and a wind between physics and the wire
/// (Environment.squall, SetSquall; physics/squall_front.h).

#include "coxswain.pb.h"
#include "physics/world_types.h"

namespace cox::app {

void WindToWire(const physics::WindParams& w, wire::Wind* out);
physics::WindParams WindFromWire(const wire::Wind& w);
void SquallToWire(const physics::SquallFront& f, wire::SquallFront* out);
physics::SquallFront SquallFromWire(const wire::SquallFront& f);

}  // namespace cox::app

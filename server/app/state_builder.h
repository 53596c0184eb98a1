#pragma once
/// World -> wire State: the one place that maps physics values onto the
/// state message (every BoatState field, the environment, the loop's health).

#include "app/commands.h"
#include "app/motion_output.h"
#include "coxswain.pb.h"
#include "net/claims.h"
#include "physics/world.h"

namespace cox::app {

/// Fills *out (cleared first) from the world. Reuses out's allocations, so
/// the loop keeps one State and rebuilds it each time.
/// `motion` (may be null) adds BoatState.platform for boats with a platform.
/// `with_course` adds State.course (the loop sends it after a change and once
/// a second); State.course_revision is always set. `with_hulls` likewise
/// adds State.hulls (every boat type's hull); State.hulls_revision is always set.
void BuildState(const physics::World& world, const LoopControl& control,
                const net::ClaimRegistry& claims, wire::State* out,
                const MotionOutput* motion = nullptr, bool with_course = false, bool with_hulls = false);

/// One platform's newest command onto the wire (degrees for the angles).
void ToWire(const PlatformSlot& p, wire::Platform* out);

/// physics <-> wire gear.
wire::Gear ToWire(physics::Gear g);
physics::Gear FromWire(wire::Gear g);

}  // namespace cox::app

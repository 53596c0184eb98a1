#pragma once
/// Take over from a replay (docs/replay.md): the live World is set to a
/// recorded State — sim time (so the gusts and the sea are where they were),
/// environment, every boat's pose, velocities, engine speed and controls,
/// the traffic's routes and leg progress — so training resumes from that
/// moment. Only through the World's restart accessors (SetTime, RestoreBoat,
/// RestoreTraffic), never into the engine or body internals. Pure: no clock,
/// no I/O.

#include <string>
#include <vector>

#include "coxswain.pb.h"
#include "net/claims.h"
#include "physics/world.h"

namespace cox::app {

struct TakeOverReport {
  std::vector<std::string> notes;  ///< what could not be restored exactly (old files, new boats)
  bool boats_changed{false};
};

/// Applies `state` to `world`. Boats are matched by id (and name): a recorded
/// boat the world lacks is spawned with the default boat under its name (a
/// note says so); a live boat the State lacks is removed. Throws
/// std::invalid_argument (nothing changed) for values the World refuses.
TakeOverReport ApplyTakeOver(const wire::State& state, physics::World& world,
                             net::ClaimRegistry& claims);

/// physics <-> wire for a traffic vessel's route and progress (State.traffic_restart).
void ToWire(const physics::TrafficRestart& in, wire::TrafficRestart* out);
physics::TrafficRestart FromWire(const wire::TrafficRestart& in);

}  // namespace cox::app

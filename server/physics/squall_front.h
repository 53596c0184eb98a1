#pragma once
/// A squall line arriving (docs/physics.md "Wind"): a straight front moving
/// over the area at its own ground speed. Ahead of it the old wind blows,
/// behind it the squall's (its own mean speed, direction and gusts), and
/// across a ramp of ramp_m the one gives way to the other. Pure functions of
/// position and sim time: WindField samples them for every boat, buoy and
/// person, and the console draws the line where they put it.

#include <Eigen/Core>

#include "physics/world_types.h"

namespace cox::physics {

// struct SquallFront is in world_types.h (WorldParams holds one).

/// How far [m] the point (x, y) is ahead of the line at sim time t: > 0 the
/// front has yet to reach it, < 0 it has passed.
double AheadOfFront(const SquallFront& f, double x_m, double y_m, double t_s);

/// The squall's share of the wind at `ahead_m` ahead of the line: 0 more
/// than half a ramp ahead, 1 more than half a ramp behind, smooth (C1) across.
double SquallShare(const SquallFront& f, double ahead_m);

/// The unit vector the front moves toward (world x east, y north).
Eigen::Vector2d FrontMotion(const SquallFront& f);

/// Throws std::invalid_argument naming the field ("squall.speed_mps: ...").
void CheckSquallFront(const SquallFront& f);

}  // namespace cox::physics

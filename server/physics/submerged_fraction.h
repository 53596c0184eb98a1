#pragma once
/// Seed 000 eq. 2's V as a share of the cell: the fraction of a cell of
/// vertical extent `span` below a level water line, for its centre `depth_m`
/// below the surface (negative: above). Linear across the cell: 0 with the
/// centre span/2 above the surface, 1/2 at it, 1 with it span/2 below. The
/// one home of this law: the hull's cubes (hull_forces.cpp), the float-level
/// bisection of a reset (boat_body.cpp) and the buoy's slices (buoy_body.cpp).
/// Takes 1/span so the cube loop multiplies (min/max, no branches).

#include <algorithm>

namespace cox::physics {

inline double SubmergedFraction(double depth_m, double inv_span) {
  return std::min(1.0, std::max(0.0, depth_m * inv_span + 0.5));
}

}  // namespace cox::physics

#pragma once
/// hull::VoxelHull <-> wire::BoatHull: a boat type's hull as it travels in
/// the State (State.hulls), so clients draw each boat with its own hull
/// without reading boat files. The cubes go as runs along x (five numbers a
/// run), so a 6.2 m RIB at 0.1 m cubes is a few kilobytes.

#include <stdexcept>
#include <string>

#include "coxswain.pb.h"
#include "hull/voxel_hull.h"

namespace cox::wire {

/// A BoatHull that cannot be decoded: "hull 'TYPE': what is wrong".
class HullWireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The hull of boat type `type`: cubes, bounds, mass and plan outline.
void ToWire(const std::string& type, const hull::VoxelHull& h, BoatHull* out);

/// The cubes back (material, cell, centre; one density giving mass_kg;
/// exposed faces recomputed). Throws HullWireError for runs that are not
/// whole, a count below 1, a bad material, a cube size not in (0, 10] m or
/// more than 2,000,000 cubes.
hull::VoxelHull FromWire(const BoatHull& w);

}  // namespace cox::wire

#pragma once
/// Tuning of the per-face force laws that seed 000 leaves open. SPEC §1's
/// prototype notes explain each choice; docs/physics.md has the derivation.
/// The per-boat options (literal drag, skin friction, trailing-face factor,
/// pressure recovery, run-up, ventilation depth) come from the boat file's
/// "hydro" object (boat::HydroConfig, docs/boat-config.md); the densities
/// are the water's and the air's.

#include "boat/boat_config.h"

namespace cox::physics {

struct HydroParams : boat::HydroConfig {
  double water_density_kgpm3{1025.0};
  double air_density_kgpm3{1.225};
};

/// The boat file's options with the standard densities.
inline HydroParams HydroParamsOf(const boat::HydroConfig& c) {
  HydroParams h;
  static_cast<boat::HydroConfig&>(h) = c;
  return h;
}

}  // namespace cox::physics

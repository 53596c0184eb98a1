#pragma once
/// Conversions between the sea description (shared/sea/sea_params.h) and its
/// wire form, so every client regenerates exactly the server's sea. Lossless:
/// FromWire(ToWire(p)) == p for every field.

#include "coxswain.pb.h"
#include "sea/sea_params.h"

namespace cox::wire {

void ToWire(const sea::SwellComponent& in, SwellComponent* out);
sea::SwellComponent FromWire(const SwellComponent& in);

void ToWire(const sea::SeaStateDef& in, SeaState* out);
sea::SeaStateDef FromWire(const SeaState& in);

void ToWire(const sea::SeaParams& in, SeaParams* out);
sea::SeaParams FromWire(const SeaParams& in);

}  // namespace cox::wire

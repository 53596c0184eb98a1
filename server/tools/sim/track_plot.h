#pragma once
/// PNG plots for coxswain-sim: the x,y track with a marker every 0.25 s
/// (seed 000 Fig. 3-4) and speed/heading against time, drawn with OpenCV.

#include <string>
#include <vector>

#include "physics/manoeuvre.h"

namespace cox::tools {

/// Writes the plot; throws std::runtime_error if the file cannot be written.
void WriteTrackPlot(const physics::ManoeuvreResult& r, const std::string& path);

}  // namespace cox::tools

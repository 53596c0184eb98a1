#pragma once
/// The head-up display drawn into every debrief video frame: sim time, speed
/// in knots (its own opaque box, so it reads on any sea), heading, rpm,
/// throttle, helm, gear, wind, the platform pose, and a caption for a few
/// seconds after each event ("wind 12 → 25 kn by ines"). Drawn with OpenCV;
/// sizes scale with the frame height (designed at 720 px). Pure.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "debrief/exercise.h"

namespace cox::debrief {

/// How long an event's caption stays on screen [sim s].
inline constexpr double kCaptionS = 4.0;

struct HudData {
  double sim_time_s{0};
  double start_s{0};  ///< of the video, for the elapsed time
  std::string boat_name;
  std::string recording;
  bool boat_present{true};  ///< false: the boat is not in the exercise at this time
  BoatSample boat;
  double wind_mps{0}, wind_from_deg{0};
  std::vector<std::string> captions;  ///< newest last
};

/// Where the HUD draws in a frame of this size (tests look at these boxes).
struct HudLayout {
  cv::Rect speed_box;    ///< big speed readout
  cv::Rect info_box;     ///< time, heading, engine, controls, wind, platform
  cv::Rect caption_box;  ///< event captions (top centre)
};
HudLayout LayoutFor(cv::Size frame);

/// Draws the HUD into img (BGR).
void DrawHud(cv::Mat& img, const HudData& d);

/// Captions of the events in (t - kCaptionS, t], oldest first, at most `max`.
std::vector<std::string> CaptionsAt(const std::vector<ExerciseEvent>& events, double t_s,
                                    size_t max = 3);

/// putText that draws each "→" of the text as an arrow (the Hershey fonts
/// have no such glyph). Returns the width drawn [px].
int PutTextArrows(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                  const cv::Scalar& colour, int thickness);
/// Width PutTextArrows would draw.
int TextArrowsWidth(const std::string& text, double scale, int thickness);

}  // namespace cox::debrief

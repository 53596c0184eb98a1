#pragma once
/// The debrief's plots (shared/plot): the track of every boat with the
/// course and a marker every 0.25 s (seed 000 Fig. 3-4), the chosen boat's
/// telemetry against time with events as vertical lines, and the live plots
/// of the 2x2 video (the last minute up to the frame's time). Pure but for
/// the PNG writes.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "debrief/exercise.h"

namespace cox::debrief {

/// One boat's recorded States in a time range, as columns.
struct BoatSeries {
  uint32_t id{0};
  std::string name;
  std::vector<double> t, x, y, speed_kn, rpm, throttle_pct, helm_deg, heading_deg, roll_deg,
      pitch_deg;
  size_t size() const { return t.size(); }
};

/// The boat's States with from_s <= t <= to_s.
BoatSeries SeriesOf(const Exercise& ex, uint32_t boat_id, double from_s, double to_s);

/// Track plot of every boat in [from_s, to_s] (each in its console colour,
/// `focus` drawn thicker), buoys, a marker every 0.25 s. Throws
/// std::runtime_error if the file cannot be written.
void WriteTrackPlot(const Exercise& ex, uint32_t focus, double from_s, double to_s,
                    const std::string& path);
/// Speed, rpm, throttle and helm, heading, roll and pitch of one boat
/// against sim time; every event in the range as a labelled vertical line.
void WriteTelemetryPlot(const Exercise& ex, const BoatSeries& s, double from_s, double to_s,
                        const std::string& path);
/// The 2x2 video's fourth quarter: speed, rpm, throttle/helm of the last
/// `window_s` up to t_s, into img (its size is the quarter's).
void DrawLivePlots(cv::Mat& img, const BoatSeries& s, double t_s, double window_s = 60.0);

}  // namespace cox::debrief

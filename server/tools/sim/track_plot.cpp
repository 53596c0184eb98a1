#include "sim/track_plot.h"

#include "plot/plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cox::tools {
namespace {

using plot::DrawAxes;
using plot::Panel;
const cv::Scalar kTrack(200, 90, 20), kMark(30, 30, 200);

}  // namespace

void WriteTrackPlot(const physics::ManoeuvreResult& r, const std::string& path) {
  const auto& s = r.samples;
  if (s.empty()) throw std::runtime_error("nothing to plot: the run has no samples");
  cv::Mat img(760, 1400, CV_8UC3, cv::Scalar(255, 255, 255));

  // Left: the x,y track, equal scales, a marker every 0.25 s.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& m : s) {
    if (m.t_s < r.focus_from_s) continue;
    x0 = std::min(x0, m.x_m); x1 = std::max(x1, m.x_m);
    y0 = std::min(y0, m.y_m); y1 = std::max(y1, m.y_m);
  }
  const double span = std::max({x1 - x0, y1 - y0, 5.0}) * 1.08;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  Panel track{{80, 70, 620, 620}, cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2};
  DrawAxes(img, track, "x east (m)", "y north (m)", "coxswain " + r.name + ": track, marker every 0.25 s");
  double next_mark = std::max(s.front().t_s, r.focus_from_s);
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i - 1].t_s < r.focus_from_s) continue;
    cv::line(img, track.Map(s[i - 1].x_m, s[i - 1].y_m), track.Map(s[i].x_m, s[i].y_m), kTrack, 1, cv::LINE_AA);
    if (s[i].t_s >= next_mark) {
      cv::circle(img, track.Map(s[i].x_m, s[i].y_m), 2, kMark, cv::FILLED, cv::LINE_AA);
      next_mark += 0.25;
    }
  }

  const double t0 = s.front().t_s, t1 = std::max(s.back().t_s, t0 + 1.0);
  // Seakeeping manoeuvres measure heave and roll: the right side shows the
  // CoM height with the sea surface under it, and roll and pitch.
  const bool seakeeping = r.name == "float" || r.name == "swell" || r.name == "heave-decay" ||
                          r.name == "roll-decay" || r.name == "drift";
  if (seakeeping) {
    double z0 = 1e9, z1 = -1e9, a0 = -1.0, a1 = 1.0;
    for (const auto& m : s) {
      z0 = std::min({z0, m.z_m, m.surface_z_m});
      z1 = std::max({z1, m.z_m, m.surface_z_m});
      a0 = std::min({a0, m.roll_deg, m.pitch_deg});
      a1 = std::max({a1, m.roll_deg, m.pitch_deg});
    }
    const double zpad = std::max(0.05, 0.1 * (z1 - z0));
    Panel heave{{800, 70, 560, 270}, t0, t1, z0 - zpad, z1 + zpad};
    DrawAxes(img, heave, "time (s)", "height (m)", "heave: CoM (blue), sea surface at the CoM (grey)");
    const double apad = std::max(0.2, 0.1 * (a1 - a0));
    Panel angles{{800, 420, 560, 270}, t0, t1, a0 - apad, a1 + apad};
    DrawAxes(img, angles, "time (s)", "angle (deg)", "roll (red, to starboard), pitch (green, bow up)");
    const cv::Scalar kSea(160, 160, 160), kPitch(40, 150, 40);
    for (size_t i = 1; i < s.size(); ++i) {
      const auto &a = s[i - 1], &b = s[i];
      cv::line(img, heave.Map(a.t_s, a.surface_z_m), heave.Map(b.t_s, b.surface_z_m), kSea, 2, cv::LINE_AA);
      cv::line(img, heave.Map(a.t_s, a.z_m), heave.Map(b.t_s, b.z_m), kTrack, 2, cv::LINE_AA);
      cv::line(img, angles.Map(a.t_s, a.roll_deg), angles.Map(b.t_s, b.roll_deg), kMark, 2, cv::LINE_AA);
      cv::line(img, angles.Map(a.t_s, a.pitch_deg), angles.Map(b.t_s, b.pitch_deg), kPitch, 2, cv::LINE_AA);
    }
    plot::WritePng(img, path);
    return;
  }

  // Right: speed (kn) and pitch (deg) against time.
  double vmax = 5.0;
  for (const auto& m : s) vmax = std::max(vmax, m.speed_kn);
  Panel speed{{800, 70, 560, 270}, t0, t1, 0.0, vmax * 1.1};
  DrawAxes(img, speed, "time (s)", "speed (kn)", "speed over ground");
  double p0 = -2.0, p1 = 2.0;
  for (const auto& m : s) { p0 = std::min(p0, m.pitch_deg); p1 = std::max(p1, m.pitch_deg); }
  Panel pitch{{800, 420, 560, 270}, t0, t1, p0 - 0.5, p1 + 0.5};
  DrawAxes(img, pitch, "time (s)", "pitch (deg, bow up)", "trim");
  for (size_t i = 1; i < s.size(); ++i) {
    cv::line(img, speed.Map(s[i - 1].t_s, s[i - 1].speed_kn), speed.Map(s[i].t_s, s[i].speed_kn), kTrack, 2, cv::LINE_AA);
    cv::line(img, pitch.Map(s[i - 1].t_s, s[i - 1].pitch_deg), pitch.Map(s[i].t_s, s[i].pitch_deg), kMark, 2, cv::LINE_AA);
  }
  plot::WritePng(img, path);
}

}  // namespace cox::tools

#include "sim/track_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cox::tools {
namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kTrack(200, 90, 20), kMark(30, 30, 200);

// "Nice" tick step for a range: 1, 2 or 5 times a power of ten.
double TickStep(double range, int ticks) {
  const double raw = range / std::max(1, ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

struct Panel {
  cv::Rect box;
  double x0, x1, y0, y1;
  cv::Point Map(double x, double y) const {
    return {box.x + static_cast<int>((x - x0) / (x1 - x0) * box.width),
            box.y + box.height - static_cast<int>((y - y0) / (y1 - y0) * box.height)};
  }
};

void DrawAxes(cv::Mat& img, const Panel& p, const std::string& xl, const std::string& yl,
              const std::string& title) {
  char buf[32];
  const double sx = TickStep(p.x1 - p.x0, 8), sy = TickStep(p.y1 - p.y0, 6);
  for (double x = std::ceil(p.x0 / sx) * sx; x <= p.x1; x += sx) {
    cv::line(img, p.Map(x, p.y0), p.Map(x, p.y1), kGrid, 1);
    std::snprintf(buf, sizeof buf, "%g", x);
    cv::putText(img, buf, p.Map(x, p.y0) + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(p.y0 / sy) * sy; y <= p.y1; y += sy) {
    cv::line(img, p.Map(p.x0, y), p.Map(p.x1, y), kGrid, 1);
    std::snprintf(buf, sizeof buf, "%g", y);
    cv::putText(img, buf, p.Map(p.x0, y) + cv::Point(-45, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, kInk, 1, cv::LINE_AA);
  }
  cv::rectangle(img, p.box, kInk, 1);
  cv::putText(img, xl, {p.box.x + p.box.width / 2 - 20, p.box.y + p.box.height + 36},
              cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
  cv::putText(img, yl, {p.box.x - 55, p.box.y - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
  cv::putText(img, title, {p.box.x, p.box.y - 26}, cv::FONT_HERSHEY_SIMPLEX, 0.6, kInk, 1, cv::LINE_AA);
}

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

  // Right: speed (kn) and pitch (deg) against time.
  const double t0 = s.front().t_s, t1 = std::max(s.back().t_s, t0 + 1.0);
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
  if (!cv::imwrite(path, img)) throw std::runtime_error("cannot write plot '" + path + "'");
}

}  // namespace cox::tools

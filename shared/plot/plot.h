#pragma once
/// Line plots drawn with OpenCV into PNGs: axes with "nice" ticks, a panel
/// that maps data to pixels, series with gaps, and the boat palette the web
/// console uses (web/src/ui/format.ts), so a boat has one colour everywhere.
/// Used by coxswain-sim (track and trim plots) and coxswain-debrief (track,
/// telemetry and the live plots of the 2x2 video). No I/O except WritePng.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cox::plot {

inline const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kWhite(255, 255, 255);

/// "Nice" tick step for a range: 1, 2 or 5 times a power of ten, about `ticks` of them.
double TickStep(double range, int ticks);

/// A plot area and the data range it shows.
struct Panel {
  cv::Rect box;
  double x0{0}, x1{1}, y0{0}, y1{1};
  /// Data -> pixel (y up).
  cv::Point Map(double x, double y) const;
  /// True if the data point lies inside the range.
  bool Contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct AxesStyle {
  cv::Scalar ink{kInk};
  cv::Scalar grid{kGrid};
  double font_scale{0.4};  ///< tick labels; titles are 1.5x
};

/// Grid, ticks with labels, frame, axis labels and a title above the panel.
void DrawAxes(cv::Mat& img, const Panel& p, const std::string& x_label, const std::string& y_label,
              const std::string& title, const AxesStyle& style = {});

/// Polyline through (x[i], y[i]) clipped to the panel; a step in y larger
/// than `break_jump` (> 0) lifts the pen (a heading crossing north).
void DrawSeries(cv::Mat& img, const Panel& p, const std::vector<double>& x,
                const std::vector<double>& y, const cv::Scalar& colour, int thickness = 1,
                double break_jump = 0.0);

/// A legend entry row at `at` (a short line, then the label).
void DrawLegend(cv::Mat& img, cv::Point at, const std::vector<std::string>& labels,
                const std::vector<cv::Scalar>& colours, double font_scale = 0.45,
                const cv::Scalar& ink = kInk);

/// [lo, hi] of the values, padded by `pad` of the span, at least `min_span` wide.
void Range(const std::vector<double>& v, double min_span, double pad, double* lo, double* hi);

/// The console's colour of boat `id` (BGR), the same palette as the web map.
cv::Scalar BoatColour(uint32_t id);

/// Writes img as PNG; throws std::runtime_error "PATH: cannot write plot".
void WritePng(const cv::Mat& img, const std::string& path);

}  // namespace cox::plot

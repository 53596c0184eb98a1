#include "plot/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cox::plot {

double TickStep(double range, int ticks) {
  const double raw = range / std::max(1, ticks);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * p) return m * p;
  }
  return 10.0 * p;
}

cv::Point Panel::Map(double x, double y) const {
  return {box.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * box.width)),
          box.y + box.height - static_cast<int>(std::lround((y - y0) / (y1 - y0) * box.height))};
}

void DrawAxes(cv::Mat& img, const Panel& p, const std::string& xl, const std::string& yl,
              const std::string& title, const AxesStyle& st) {
  char buf[32];
  const double fs = st.font_scale;
  const auto text = [&](const std::string& s, cv::Point at, double scale) {
    cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, st.ink, 1, cv::LINE_AA);
  };
  const double sx = TickStep(p.x1 - p.x0, 8), sy = TickStep(p.y1 - p.y0, 6);
  // Ticks from the first multiple of the step inside the range; the count is
  // bounded by the step choice (about 8 and 6), never by the data.
  for (double x = std::ceil(p.x0 / sx) * sx; x <= p.x1 + 1e-9 * sx; x += sx) {
    cv::line(img, p.Map(x, p.y0), p.Map(x, p.y1), st.grid, 1);
    std::snprintf(buf, sizeof buf, "%g", std::abs(x) < 1e-9 * sx ? 0.0 : x);
    text(buf, p.Map(x, p.y0) + cv::Point(-10, static_cast<int>(45 * fs)), fs);
  }
  for (double y = std::ceil(p.y0 / sy) * sy; y <= p.y1 + 1e-9 * sy; y += sy) {
    cv::line(img, p.Map(p.x0, y), p.Map(p.x1, y), st.grid, 1);
    std::snprintf(buf, sizeof buf, "%g", std::abs(y) < 1e-9 * sy ? 0.0 : y);
    text(buf, p.Map(p.x0, y) + cv::Point(-static_cast<int>(110 * fs), 4), fs);
  }
  cv::rectangle(img, p.box, st.ink, 1);
  if (!xl.empty()) {
    text(xl, {p.box.x + p.box.width / 2 - 20, p.box.y + p.box.height + static_cast<int>(90 * fs)},
         fs * 1.25);
  }
  if (!yl.empty()) text(yl, {p.box.x - static_cast<int>(130 * fs), p.box.y - 8}, fs * 1.25);
  if (!title.empty()) text(title, {p.box.x, p.box.y - static_cast<int>(65 * fs)}, fs * 1.5);
}

void DrawSeries(cv::Mat& img, const Panel& p, const std::vector<double>& x,
                const std::vector<double>& y, const cv::Scalar& colour, int thickness,
                double break_jump) {
  const size_t n = std::min(x.size(), y.size());
  cv::Mat roi = img(p.box & cv::Rect(0, 0, img.cols, img.rows));
  const cv::Point off(p.box.x, p.box.y);
  for (size_t i = 1; i < n; ++i) {
    if (!std::isfinite(y[i - 1]) || !std::isfinite(y[i])) continue;
    if (break_jump > 0.0 && std::abs(y[i] - y[i - 1]) > break_jump) continue;
    // Drawing into the panel's sub-image clips the line to the panel.
    cv::line(roi, p.Map(x[i - 1], y[i - 1]) - off, p.Map(x[i], y[i]) - off, colour, thickness,
             cv::LINE_AA);
  }
}

void DrawLegend(cv::Mat& img, cv::Point at, const std::vector<std::string>& labels,
                const std::vector<cv::Scalar>& colours, double fs, const cv::Scalar& ink) {
  for (size_t i = 0; i < labels.size() && i < colours.size(); ++i) {
    cv::line(img, at + cv::Point(0, -4), at + cv::Point(18, -4), colours[i], 2, cv::LINE_AA);
    cv::putText(img, labels[i], at + cv::Point(24, 0), cv::FONT_HERSHEY_SIMPLEX, fs, ink, 1,
                cv::LINE_AA);
    int base = 0;
    at.x += 40 + cv::getTextSize(labels[i], cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base).width;
  }
}

void Range(const std::vector<double>& v, double min_span, double pad, double* lo, double* hi) {
  double a = 1e300, b = -1e300;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    a = std::min(a, x);
    b = std::max(b, x);
  }
  if (a > b) a = b = 0.0;
  if (b - a < min_span) {
    const double c = 0.5 * (a + b);
    a = c - 0.5 * min_span;
    b = c + 0.5 * min_span;
  }
  const double m = pad * (b - a);
  *lo = a - m;
  *hi = b + m;
}

cv::Scalar BoatColour(uint32_t id) {
  // web/src/ui/format.ts kPalette (RGB), here as BGR.
  static const int kRgb[8][3] = {{230, 57, 70},  {69, 123, 157},  {255, 183, 3},  {42, 157, 143},
                                 {181, 101, 216}, {244, 132, 95}, {131, 197, 190}, {239, 71, 111}};
  const int* c = kRgb[(id + 7) % 8];
  return cv::Scalar(c[2], c[1], c[0]);
}

void WritePng(const cv::Mat& img, const std::string& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, img);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error(path + ": cannot write plot");
}

}  // namespace cox::plot

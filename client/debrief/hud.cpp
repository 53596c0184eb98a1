#include "debrief/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace cox::debrief {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kText(240, 240, 240), kDim(170, 180, 190), kAccent(80, 200, 255);
const std::string kArrow = "→";

// Darkens a box (alpha 0..1 of black) so text over the sea reads.
void Shade(cv::Mat& img, cv::Rect r, double alpha) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.empty()) return;
  cv::Mat roi = img(r);
  roi.convertTo(roi, -1, 1.0 - alpha, 0.0);
}

std::string Fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

const char* GearName(int g) { return g == 1 ? "F" : g == 2 ? "R" : "N"; }

// "mm:ss.s" of a duration.
std::string Clock(double s) {
  if (s < 0) s = 0;
  char buf[32];
  const int m = static_cast<int>(s / 60.0);
  std::snprintf(buf, sizeof buf, "%d:%04.1f", m, s - 60.0 * m);
  return buf;
}

}  // namespace

int TextArrowsWidth(const std::string& text, double scale, int thickness) {
  int w = 0, base = 0;
  size_t from = 0;
  const int arrow = static_cast<int>(26 * scale);
  while (true) {
    const size_t at = text.find(kArrow, from);
    const std::string part = text.substr(from, at == std::string::npos ? std::string::npos : at - from);
    if (!part.empty()) w += cv::getTextSize(part, kFont, scale, thickness, &base).width;
    if (at == std::string::npos) break;
    w += arrow;
    from = at + kArrow.size();
  }
  return w;
}

int PutTextArrows(cv::Mat& img, const std::string& text, cv::Point o, double scale,
                  const cv::Scalar& colour, int thickness) {
  int x = o.x, base = 0;
  size_t from = 0;
  const int arrow = static_cast<int>(26 * scale);
  const int mid = o.y - static_cast<int>(9 * scale);
  while (true) {
    const size_t at = text.find(kArrow, from);
    const std::string part = text.substr(from, at == std::string::npos ? std::string::npos : at - from);
    if (!part.empty()) {
      cv::putText(img, part, {x, o.y}, kFont, scale, colour, thickness, cv::LINE_AA);
      x += cv::getTextSize(part, kFont, scale, thickness, &base).width;
    }
    if (at == std::string::npos) break;
    cv::arrowedLine(img, {x + arrow / 6, mid}, {x + arrow - arrow / 6, mid}, colour, thickness,
                    cv::LINE_AA, 0, 0.35);
    x += arrow;
    from = at + kArrow.size();
  }
  return x - o.x;
}

HudLayout LayoutFor(cv::Size f) {
  const double k = f.height / 720.0;
  const auto px = [k](double v) { return static_cast<int>(std::lround(v * k)); };
  HudLayout l;
  l.speed_box = {px(16), f.height - px(16) - px(132), px(190), px(132)};
  l.info_box = {l.speed_box.x + l.speed_box.width + px(8), l.speed_box.y,
                std::min(px(620), f.width - l.speed_box.width - px(40)), px(132)};
  l.caption_box = {f.width / 2 - std::min(px(460), f.width / 2 - px(8)), px(14),
                   2 * std::min(px(460), f.width / 2 - px(8)), px(36)};
  return l;
}

void DrawHud(cv::Mat& img, const HudData& d) {
  const HudLayout l = LayoutFor(img.size());
  const double k = img.rows / 720.0;
  const int th = std::max(1, static_cast<int>(std::lround(1.5 * k)));
  const auto px = [k](double v) { return static_cast<int>(std::lround(v * k)); };
  const auto text = [&](const std::string& s, int x, int y, double scale, const cv::Scalar& c) {
    cv::putText(img, s, {x, y}, kFont, scale * k, c, th, cv::LINE_AA);
  };

  // Top left: boat and recording.
  Shade(img, {px(12), px(10), px(430), px(30)}, 0.55);
  text(d.boat_name + "  |  " + d.recording, px(20), px(31), 0.55, kText);

  // Speed: an opaque box, so the readout depends on the speed alone.
  cv::rectangle(img, l.speed_box, cv::Scalar(25, 25, 25), cv::FILLED);
  const int sx = l.speed_box.x + px(12), sy = l.speed_box.y;
  if (d.boat_present) {
    text(Fmt("%.1f", d.boat.speed_kn), sx, sy + px(76), 1.9, kText);
    text("kn", sx, sy + px(114), 0.7, kDim);
    text(Fmt("%03.0f", std::fmod(std::round(d.boat.heading_deg) + 360.0, 360.0)) + " deg",
         sx + px(70), sy + px(114), 0.7, kAccent);
  } else {
    text("--", sx, sy + px(70), 1.9, kDim);
    text("not in the exercise", sx, sy + px(104), 0.45, kDim);
  }

  // Info lines beside it.
  Shade(img, l.info_box, 0.6);
  const int ix = l.info_box.x + px(12);
  int iy = l.info_box.y + px(26);
  const double fs = 0.55;
  text("sim " + Fmt("%.1f s", d.sim_time_s) + "   +" + Clock(d.sim_time_s - d.start_s), ix, iy, fs, kText);
  iy += px(24);
  if (d.boat_present) {
    const BoatSample& b = d.boat;
    text(Fmt("%.0f rpm", b.rpm) + "   throttle " + Fmt("%.0f%%", 100.0 * b.throttle) +
             "   helm " + Fmt("%+.0f deg", b.helm_deg) + "   gear " + GearName(b.gear),
         ix, iy, fs, kText);
    iy += px(24);
    text("roll " + Fmt("%+.1f", b.roll_deg) + "  pitch " + Fmt("%+.1f deg", b.pitch_deg), ix, iy, fs, kText);
  }
  iy += px(24);
  text("wind " + Fmt("%.0f kn", d.wind_mps * 1.943844) + " from " + Fmt("%03.0f deg", d.wind_from_deg),
       ix, iy, fs, kText);
  iy += px(24);
  if (d.boat_present && d.boat.has_platform) {
    const BoatSample& b = d.boat;
    text("platform " + Fmt("x %+.0f", 1000 * b.platform_x_m) + Fmt(" y %+.0f", 1000 * b.platform_y_m) +
             Fmt(" z %+.0f mm", 1000 * b.platform_z_m) + Fmt("  r %+.1f", b.platform_roll_deg) +
             Fmt(" p %+.1f", b.platform_pitch_deg) + Fmt(" y %+.1f deg", b.platform_yaw_deg),
         ix, iy, fs, kText);
  } else {
    text("platform: none", ix, iy, fs, kDim);
  }

  // Event captions, newest at the top.
  int cy = l.caption_box.y;
  for (auto it = d.captions.rbegin(); it != d.captions.rend(); ++it) {
    const double scale = 0.7 * k;
    const int w = TextArrowsWidth(*it, scale, th);
    const int x = img.cols / 2 - w / 2;
    Shade(img, {x - px(12), cy, w + px(24), l.caption_box.height}, 0.6);
    PutTextArrows(img, *it, {x, cy + px(26)}, scale, kAccent, th);
    cy += l.caption_box.height + px(4);
  }
}

std::vector<std::string> CaptionsAt(const std::vector<ExerciseEvent>& events, double t, size_t max) {
  std::vector<std::string> out;
  for (const ExerciseEvent& e : events) {
    if (e.sim_time_s <= t && e.sim_time_s > t - kCaptionS) out.push_back(e.caption);
  }
  if (out.size() > max) out.erase(out.begin(), out.end() - static_cast<long>(max));
  return out;
}

}  // namespace cox::debrief

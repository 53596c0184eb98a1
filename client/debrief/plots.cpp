#include "debrief/plots.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "plot/plot.h"

namespace cox::debrief {
namespace {

using plot::Panel;

const cv::Scalar kSpeed(240, 201, 76), kRpm(0, 127, 247), kThrottle(109, 190, 144),
    kHelm(68, 65, 249), kHeading(79, 199, 249), kRoll(158, 23, 181), kPitch(139, 170, 67),
    kEvent(150, 150, 150);

// Buoys in the map's colours washed out towards white, so a port (red) buoy
// never reads as the red boat's track.
cv::Scalar BuoyColour(channel::BuoySide s) {
  static const cv::Scalar port(59, 56, 229), stbd(115, 182, 43), mark(24, 197, 245);
  const cv::Scalar& c = s == channel::BuoySide::kPort ? port : s == channel::BuoySide::kStarboard ? stbd : mark;
  return 0.45 * c + 0.55 * plot::kWhite;
}

// The rows of `s` up to time t, over the window before it.
std::pair<size_t, size_t> Window(const std::vector<double>& t, double from, double to) {
  const size_t a = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), from) - t.begin());
  const size_t b = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), to) - t.begin());
  return {a, std::max(a, b)};
}

std::vector<double> Slice(const std::vector<double>& v, std::pair<size_t, size_t> w) {
  return {v.begin() + static_cast<long>(w.first), v.begin() + static_cast<long>(w.second)};
}

void EventLines(cv::Mat& img, const Panel& p, const std::vector<ExerciseEvent>& events,
                bool labels) {
  for (const ExerciseEvent& e : events) {
    if (e.sim_time_s < p.x0 || e.sim_time_s > p.x1) continue;
    const cv::Point top = p.Map(e.sim_time_s, p.y1), bottom = p.Map(e.sim_time_s, p.y0);
    cv::line(img, top, bottom, kEvent, 1, cv::LINE_4);
    if (labels) {
      cv::putText(img, e.what, top + cv::Point(3, 12), cv::FONT_HERSHEY_SIMPLEX, 0.35, kEvent, 1,
                  cv::LINE_AA);
    }
  }
}

}  // namespace

BoatSeries SeriesOf(const Exercise& ex, uint32_t id, double from_s, double to_s) {
  BoatSeries s;
  s.id = id;
  for (const BoatInfo& b : ex.boats) {
    if (b.id == id) s.name = b.name;
  }
  for (const StateSample& st : ex.states) {
    if (st.sim_time_s < from_s || st.sim_time_s > to_s) continue;
    const BoatSample* b = st.Find(id);
    if (!b) continue;
    s.t.push_back(st.sim_time_s);
    s.x.push_back(b->position_m.x());
    s.y.push_back(b->position_m.y());
    s.speed_kn.push_back(b->speed_kn);
    s.rpm.push_back(b->rpm);
    s.throttle_pct.push_back(100.0 * b->throttle);
    s.helm_deg.push_back(b->helm_deg);
    s.heading_deg.push_back(b->heading_deg);
    s.roll_deg.push_back(b->roll_deg);
    s.pitch_deg.push_back(b->pitch_deg);
  }
  return s;
}

void WriteTrackPlot(const Exercise& ex, uint32_t focus, double from_s, double to_s,
                    const std::string& path) {
  cv::Mat img(1000, 1100, CV_8UC3, plot::kWhite);
  std::vector<BoatSeries> all;
  std::vector<double> xs, ys;
  for (const BoatInfo& b : ex.boats) {
    all.push_back(SeriesOf(ex, b.id, from_s, to_s));
    xs.insert(xs.end(), all.back().x.begin(), all.back().x.end());
    ys.insert(ys.end(), all.back().y.begin(), all.back().y.end());
  }
  for (const channel::Buoy& b : ex.buoys) {
    xs.push_back(b.position_m.x());
    ys.push_back(b.position_m.y());
  }
  // Equal scales on both axes, the larger span, 6 % margin.
  double x0, x1, y0, y1;
  plot::Range(xs, 20.0, 0.0, &x0, &x1);
  plot::Range(ys, 20.0, 0.0, &y0, &y1);
  const double span = std::max(x1 - x0, y1 - y0) * 1.12;
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const Panel p{{110, 90, 860, 860}, cx - span / 2, cx + span / 2, cy - span / 2, cy + span / 2};
  char title[160];
  std::snprintf(title, sizeof title, "%s: tracks %.1f-%.1f s sim time, marker every 0.25 s",
                ex.header.name.c_str(), from_s, to_s);
  plot::DrawAxes(img, p, "x east (m)", "y north (m)", title);
  for (const channel::Buoy& b : ex.buoys) {
    const cv::Point at = p.Map(b.position_m.x(), b.position_m.y());
    cv::circle(img, at, 5, BuoyColour(b.side), cv::FILLED, cv::LINE_AA);
    cv::circle(img, at, 5, cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
  }
  std::vector<std::string> names;
  std::vector<cv::Scalar> colours;
  for (const BoatSeries& s : all) {
    if (s.size() == 0) continue;
    const cv::Scalar c = plot::BoatColour(s.id);
    // seed 000 Fig. 3-4: a marker every 0.25 s shows the speed along the
    // track (darker, under the line, which stays the boat's colour).
    double next = s.t.front();
    for (size_t i = 0; i < s.size(); ++i) {
      if (s.t[i] + 1e-6 < next) continue;
      cv::circle(img, p.Map(s.x[i], s.y[i]), 3, 0.55 * c, cv::FILLED, cv::LINE_AA);
      next += 0.25;
    }
    plot::DrawSeries(img, p, s.x, s.y, c, s.id == focus ? 2 : 1);
    cv::circle(img, p.Map(s.x.back(), s.y.back()), 6, c, cv::FILLED, cv::LINE_AA);
    names.push_back(s.name);
    colours.push_back(c);
  }
  plot::DrawLegend(img, {p.box.x + 10, p.box.y + 22}, names, colours, 0.55);
  plot::WritePng(img, path);
}

void WriteTelemetryPlot(const Exercise& ex, const BoatSeries& s, double from_s, double to_s,
                        const std::string& path) {
  const int w = 1400, h = 1300, ph = 190, gap = 60;
  cv::Mat img(h, w, CV_8UC3, plot::kWhite);
  double t1 = std::max(to_s, from_s + 1.0);
  struct Row {
    std::string title, unit;
    std::vector<const std::vector<double>*> y;
    std::vector<std::string> labels;
    std::vector<cv::Scalar> colours;
    double break_jump{0};
  };
  const std::vector<Row> rows = {
      {"speed over ground", "kn", {&s.speed_kn}, {"speed"}, {kSpeed}},
      {"engine", "rpm", {&s.rpm}, {"rpm"}, {kRpm}},
      {"controls", "% / deg", {&s.throttle_pct, &s.helm_deg}, {"throttle %", "helm deg"}, {kThrottle, kHelm}},
      {"heading", "deg", {&s.heading_deg}, {"heading"}, {kHeading}, 180.0},
      {"attitude", "deg", {&s.roll_deg, &s.pitch_deg}, {"roll (stbd down)", "pitch (bow up)"}, {kRoll, kPitch}},
  };
  int top = 70;
  for (const Row& r : rows) {
    std::vector<double> all;
    for (const auto* v : r.y) all.insert(all.end(), v->begin(), v->end());
    double lo, hi;
    plot::Range(all, 1.0, 0.08, &lo, &hi);
    if (r.break_jump > 0) { lo = 0; hi = 360; }
    const Panel p{{110, top, w - 160, ph}, from_s, t1, lo, hi};
    plot::DrawAxes(img, p, &r == &rows.back() ? "sim time (s)" : "", r.unit,
                   (&r == &rows.front() ? s.name + ": " : std::string()) + r.title);
    EventLines(img, p, ex.events, &r == &rows.front());
    for (size_t i = 0; i < r.y.size(); ++i) {
      plot::DrawSeries(img, p, s.t, *r.y[i], r.colours[i], 2, r.break_jump);
    }
    plot::DrawLegend(img, {p.box.x + p.box.width - 330, p.box.y - 8}, r.labels, r.colours);
    top += ph + gap;
  }
  plot::WritePng(img, path);
}

void DrawLivePlots(cv::Mat& img, const BoatSeries& s, double t_s, double window_s) {
  img.setTo(cv::Scalar(30, 26, 22));
  const double k = img.rows / 360.0;
  plot::AxesStyle st;
  st.ink = cv::Scalar(210, 210, 210);
  st.grid = cv::Scalar(60, 60, 60);
  st.font_scale = 0.33 * k;
  const auto win = Window(s.t, t_s - window_s, t_s);
  const std::vector<double> t = Slice(s.t, win);
  const double t0 = t_s - window_s, t1 = t_s;
  const int left = static_cast<int>(48 * k), right = static_cast<int>(14 * k);
  // Three panels, each with its title above and its tick labels below.
  const int ph = (img.rows - static_cast<int>(140 * k)) / 3;
  struct Row {
    const char* title;
    std::vector<const std::vector<double>*> y;
    std::vector<cv::Scalar> c;
    double min_span;
  };
  const Row rows[3] = {{"speed kn (last minute)", {&s.speed_kn}, {kSpeed}, 5.0},
                       {"rpm", {&s.rpm}, {kRpm}, 500.0},
                       {"throttle % / helm deg", {&s.throttle_pct, &s.helm_deg}, {kThrottle, kHelm}, 20.0}};
  int top = static_cast<int>(30 * k);
  for (const Row& r : rows) {
    std::vector<double> all;
    std::vector<std::vector<double>> ys;
    for (const auto* v : r.y) {
      ys.push_back(Slice(*v, win));
      all.insert(all.end(), ys.back().begin(), ys.back().end());
    }
    double lo, hi;
    plot::Range(all, r.min_span, 0.1, &lo, &hi);
    const Panel p{{left, top, img.cols - left - right, ph}, t0, t1, lo, hi};
    plot::DrawAxes(img, p, "", "", r.title, st);
    for (size_t i = 0; i < ys.size(); ++i) plot::DrawSeries(img, p, t, ys[i], r.c[i], 2);
    top += ph + static_cast<int>(46 * k);
  }
}

}  // namespace cox::debrief

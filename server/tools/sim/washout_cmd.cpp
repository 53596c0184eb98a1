#include "sim/washout_cmd.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "motion/motion_config.h"
#include "motion/motion_cueing.h"

// The manoeuvre path needs the physics; built without it, --manoeuvre says so.
#if __has_include("physics/manoeuvre.h")
#include "physics/manoeuvre.h"
#include "math/units.h"
#define COX_WASHOUT_HAVE_MANOEUVRES 1
#else
#define COX_WASHOUT_HAVE_MANOEUVRES 0
#endif

namespace cox::tools {
namespace {

using motion::kNumAxes;
constexpr double kG = 9.80665;
constexpr double kPi = cox::kPi;
constexpr double kRadToDeg = 180.0 / kPi;

struct Args {
  std::string input;
  std::string manoeuvre;
  std::string config;
  double rate_hz{100.0};
  double tail_s{0.0};
  std::string csv;
  std::string plot;
};

/// A synthetic input: "step:AXIS:AMP:DURATION" or "sine:AXIS:AMP:FREQ_HZ:DURATION".
struct Synthetic {
  bool sine{false};
  int axis{0};
  double amp{0}, freq_hz{0}, duration_s{0};
};

/// The input of one step at the driver's head.
struct InputSample {
  double t_s{0};
  motion::WashoutInput in{};
};

/// One output row (the CSV line) plus the input for the plot.
struct Row {
  double t_s{0};
  motion::PlatformCommand cmd{};
  Eigen::Vector3d f_in{0, 0, kG};
};

double ParseNumber(const std::string& s, const char* what) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(std::string("--input: ") + what + " '" + s + "' is not a number");
}

Synthetic ParseSynthetic(const std::string& spec) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  Synthetic s;
  if (parts.empty() || (parts[0] != "step" && parts[0] != "sine")) {
    throw std::invalid_argument(
        "--input: expected step:AXIS:AMP:DURATION or "
        "sine:AXIS:AMP:FREQ_HZ:DURATION, got '" +
        spec + "'");
  }
  s.sine = parts[0] == "sine";
  if (parts.size() != (s.sine ? 5u : 4u)) {
    throw std::invalid_argument("--input: '" + spec + "' needs " + (s.sine ? "5" : "4") +
                                " fields separated by ':'");
  }
  const auto it = std::find(motion::kAxisNames.begin(), motion::kAxisNames.end(), parts[1]);
  if (it == motion::kAxisNames.end()) {
    throw std::invalid_argument("--input: axis '" + parts[1] +
                                "' is not one of surge|sway|heave|roll|pitch|yaw");
  }
  s.axis = static_cast<int>(it - motion::kAxisNames.begin());
  s.amp = ParseNumber(parts[2], "amplitude");
  if (s.sine) s.freq_hz = ParseNumber(parts[3], "frequency");
  s.duration_s = ParseNumber(parts.back(), "duration");
  if (!(s.duration_s > 0) || s.duration_s > 3600) {
    throw std::invalid_argument("--input: duration must be in (0, 3600] s");
  }
  if (s.sine && !(s.freq_hz > 0)) throw std::invalid_argument("--input: frequency must be > 0");
  return s;
}

// Translational amplitudes are m/s^2 added to the rest specific force (0,0,g);
// rotational ones deg/s in the attitude convention (roll starboard down, pitch
// bow up, yaw bow to starboard), i.e. omega = (roll, -pitch, -yaw) rates.
std::vector<InputSample> SyntheticSamples(const Synthetic& s, double rate_hz, double tail_s) {
  const int n = static_cast<int>(std::lround((s.duration_s + tail_s) * rate_hz));
  std::vector<InputSample> out(n);
  for (int k = 0; k < n; ++k) {
    const double t = (k + 1) / rate_hz;  // the step ending at t
    double u = 0.0;
    if (t <= s.duration_s + 1e-9) {
      // Sine sampled mid-step: the held value that best represents the step.
      u = s.sine ? s.amp * std::sin(2 * kPi * s.freq_hz * (t - 0.5 / rate_hz)) : s.amp;
    }
    out[k].t_s = t;
    if (s.axis < 3) {
      out[k].in.specific_force_mps2[s.axis] += u;
    } else {
      const double sign = s.axis == motion::kRoll ? 1.0 : -1.0;
      out[k].in.angular_velocity_radps[s.axis - 3] = sign * u / kRadToDeg;
    }
  }
  return out;
}

std::vector<InputSample> ManoeuvreSamples(const std::string& name, double rate_hz) {
#if COX_WASHOUT_HAVE_MANOEUVRES
  physics::ManoeuvreResult r;
  try {
    r = physics::RunManoeuvre(name, physics::ManoeuvreOptions{});
  } catch (const std::exception& e) {
    throw std::runtime_error("--manoeuvre " + name + ": " + e.what());
  }
  if (r.samples.size() < 2) throw std::runtime_error("--manoeuvre " + name + ": no samples");
  // Resample the 60 Hz physics samples to the washout rate, linearly.
  std::vector<InputSample> out;
  const double t0 = r.samples.front().t_s, t1 = r.samples.back().t_s;
  size_t j = 0;
  for (int k = 1; t0 + k / rate_hz <= t1 + 1e-9; ++k) {
    const double t = t0 + k / rate_hz;
    while (j + 2 < r.samples.size() && r.samples[j + 1].t_s < t) ++j;
    const auto& a = r.samples[j];
    const auto& b = r.samples[j + 1];
    const double span = b.t_s - a.t_s;
    const double w = span > 0 ? std::clamp((t - a.t_s) / span, 0.0, 1.0) : 0.0;
    InputSample s;
    s.t_s = t - t0;
    s.in.specific_force_mps2 =
        (1 - w) * a.specific_force_helm_mps2 + w * b.specific_force_helm_mps2;
    s.in.angular_velocity_radps = (1 - w) * a.angular_velocity_radps + w * b.angular_velocity_radps;
    out.push_back(s);
  }
  return out;
#else
  (void)rate_hz;
  throw std::runtime_error("--manoeuvre " + name + ": this build has no physics");
#endif
}

std::vector<Row> RunCueing(const motion::MotionConfig& cfg, const std::vector<InputSample>& in,
                           double rate_hz) {
  motion::MotionCueing mc(cfg.washout, cfg.geometry, cfg.limits);
  motion::MotionCueingState state;
  std::vector<Row> rows;
  rows.reserve(in.size() + 1);
  rows.push_back(Row{0.0, mc.Neutral(), {0, 0, kG}});
  for (const InputSample& s : in) {
    rows.push_back(Row{s.t_s, mc.Step(s.in, 1.0 / rate_hz, state), s.in.specific_force_mps2});
  }
  return rows;
}

void WriteCsv(const std::vector<Row>& rows, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("--csv: cannot write '" + path + "'");
  f << "t,x,y,z,roll,pitch,yaw,l1,l2,l3,l4,l5,l6,fx_felt,fy_felt,fz_felt\n";
  char line[512];
  for (const Row& r : rows) {
    const motion::PlatformPose& p = r.cmd.pose;
    const auto& l = r.cmd.lengths_m;
    const Eigen::Vector3d& ff = r.cmd.felt_specific_force_mps2;
    std::snprintf(
        line, sizeof line,
        "%.4f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f\n", r.t_s,
        p.x_m, p.y_m, p.z_m, p.roll_rad * kRadToDeg, p.pitch_rad * kRadToDeg, p.yaw_rad * kRadToDeg,
        l[0], l[1], l[2], l[3], l[4], l[5], ff.x(), ff.y(), ff.z());
    f << line;
  }
  if (!f) throw std::runtime_error("--csv: error writing '" + path + "'");
}

// ---- plot ----------------------------------------------------------------

struct Series {
  std::string name;
  std::vector<double> y;
  cv::Scalar color;
  bool dashed{false};
};

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about n ticks.
double NiceStep(double range, int n) {
  const double raw = range / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

std::string TickLabel(double v, double step) {
  char buf[32];
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return buf;
}

void DrawPanel(cv::Mat& img, const cv::Rect& box, const std::vector<double>& t,
               const std::vector<Series>& series, const std::string& title) {
  const int left = box.x + 70, right = box.x + box.width - 150;
  const int top = box.y + 24, bottom = box.y + box.height - 28;
  const cv::Scalar axis_col(0, 0, 0), grid_col(220, 220, 220);
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Value range over all series, padded, never empty.
  double lo = 1e300, hi = -1e300;
  for (const Series& s : series) {
    for (double v : s.y) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double t0 = t.front(), t1 = std::max(t.back(), t0 + 1e-9);
  auto px = [&](double tv) { return left + (tv - t0) / (t1 - t0) * (right - left); };
  auto py = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };

  // Grid and tick labels.
  const double ys = NiceStep(hi - lo, 5);
  for (double v = std::ceil(lo / ys) * ys; v <= hi; v += ys) {
    const int y = static_cast<int>(py(v));
    cv::line(img, {left, y}, {right, y}, grid_col, 1);
    cv::putText(img, TickLabel(v, ys), {box.x + 5, y + 5}, font, 0.4, axis_col, 1, cv::LINE_AA);
  }
  const double xs = NiceStep(t1 - t0, 10);
  for (double v = std::ceil(t0 / xs) * xs; v <= t1 + 1e-9; v += xs) {
    const int x = static_cast<int>(px(v));
    cv::line(img, {x, top}, {x, bottom}, grid_col, 1);
    cv::putText(img, TickLabel(v, xs), {x - 10, bottom + 16}, font, 0.4, axis_col, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {right, bottom}, axis_col, 1);
  cv::putText(img, title, {left, box.y + 17}, font, 0.5, axis_col, 1, cv::LINE_AA);
  cv::putText(img, "t [s]", {right + 10, bottom + 16}, font, 0.4, axis_col, 1, cv::LINE_AA);

  // Curves and legend.
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    for (size_t i = 1; i < s.y.size(); ++i) {
      if (s.dashed && (i / 4) % 2) continue;
      cv::line(img, cv::Point2d(px(t[i - 1]), py(s.y[i - 1])), cv::Point2d(px(t[i]), py(s.y[i])),
               s.color, 1, cv::LINE_AA);
    }
    const int ly = top + 14 + 18 * static_cast<int>(k);
    if (s.dashed) {
      cv::line(img, {right + 10, ly - 4}, {right + 19, ly - 4}, s.color, 2);
      cv::line(img, {right + 26, ly - 4}, {right + 35, ly - 4}, s.color, 2);
    } else {
      cv::line(img, {right + 10, ly - 4}, {right + 35, ly - 4}, s.color, 2);
    }
    cv::putText(img, s.name, {right + 40, ly}, font, 0.45, axis_col, 1, cv::LINE_AA);
  }
}

void WritePlot(const std::vector<Row>& rows, const std::string& path, const std::string& what) {
  const int w = 1200, ph = 240, panels = 4;
  cv::Mat img(ph * panels + 30, w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, "coxswain-sim washout: " + what, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.6,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<double> t;
  for (const Row& r : rows) t.push_back(r.t_s);
  auto col = [&](auto f) {
    std::vector<double> v;
    for (const Row& r : rows) v.push_back(f(r));
    return v;
  };
  const cv::Scalar red(40, 40, 220), green(40, 160, 40), blue(200, 80, 30);
  const std::vector<cv::Scalar> six = {red,
                                       green,
                                       blue,
                                       cv::Scalar(0, 160, 220),
                                       cv::Scalar(160, 40, 160),
                                       cv::Scalar(120, 120, 120)};
  int y0 = 30;
  DrawPanel(img, {0, y0, w, ph}, t,
            {{"surge", col([](const Row& r) { return r.cmd.pose.x_m * 1e3; }), red},
             {"sway", col([](const Row& r) { return r.cmd.pose.y_m * 1e3; }), green},
             {"heave", col([](const Row& r) { return r.cmd.pose.z_m * 1e3; }), blue}},
            "platform translation [mm]");
  y0 += ph;
  DrawPanel(img, {0, y0, w, ph}, t,
            {{"roll", col([](const Row& r) { return r.cmd.pose.roll_rad * kRadToDeg; }), red},
             {"pitch", col([](const Row& r) { return r.cmd.pose.pitch_rad * kRadToDeg; }), green},
             {"yaw", col([](const Row& r) { return r.cmd.pose.yaw_rad * kRadToDeg; }), blue}},
            "platform attitude [deg] (roll stbd down, pitch bow up, yaw bow to stbd)");
  y0 += ph;
  std::vector<Series> legs;
  for (int i = 0; i < 6; ++i) {
    legs.push_back({"l" + std::to_string(i + 1),
                    col([i](const Row& r) { return r.cmd.lengths_m[i]; }), six[i]});
  }
  DrawPanel(img, {0, y0, w, ph}, t, legs, "actuator lengths [m]");
  y0 += ph;
  std::vector<Series> felt;
  const char* names[3] = {"x", "y", "z-g"};
  for (int i = 0; i < 3; ++i) {
    const double off = i == 2 ? kG : 0.0;
    felt.push_back({std::string("f") + names[i] + " felt",
                    col([i, off](const Row& r) { return r.cmd.felt_specific_force_mps2[i] - off; }),
                    six[i]});
    felt.push_back({std::string("f") + names[i] + " input",
                    col([i, off](const Row& r) { return r.f_in[i] - off; }), six[i], true});
  }
  DrawPanel(img, {0, y0, w, ph}, t, felt, "specific force: felt (solid) vs input (dashed) [m/s^2]");
  if (!cv::imwrite(path, img)) throw std::runtime_error("--plot: cannot write '" + path + "'");
}

// ---- summary ---------------------------------------------------------------

void PrintSummary(const std::vector<Row>& rows, const std::string& what) {
  std::printf("washout: %s, %zu steps, %.2f s\n", what.c_str(), rows.size() - 1, rows.back().t_s);
  std::printf("  %-6s %12s %8s %12s %8s %12s\n", "axis", "max", "at [s]", "min", "at [s]", "final");
  for (int a = 0; a < kNumAxes; ++a) {
    const double scale = a < 3 ? 1e3 : kRadToDeg;
    double mx = -1e300, mn = 1e300, tmx = 0, tmn = 0;
    for (const Row& r : rows) {
      const double v = motion::ToVector(r.cmd.pose)[a] * scale;
      // First time at the extreme: later equal values (a held tilt) do not move it.
      if (v > mx + 1e-9) {
        mx = v;
        tmx = r.t_s;
      }
      if (v < mn - 1e-9) {
        mn = v;
        tmn = r.t_s;
      }
    }
    const double fin = motion::ToVector(rows.back().cmd.pose)[a] * scale;
    std::printf("  %-6s %9.2f %-3s %7.2f %9.2f %-3s %7.2f %9.2f %s\n", motion::kAxisNames[a], mx,
                a < 3 ? "mm" : "deg", tmx, mn, a < 3 ? "mm" : "deg", tmn, fin,
                a < 3 ? "mm" : "deg");
  }
  double lmin = 1e300, lmax = -1e300;
  for (const Row& r : rows) {
    for (double l : r.cmd.lengths_m) {
      lmin = std::min(lmin, l);
      lmax = std::max(lmax, l);
    }
  }
  std::printf("  actuators: %.4f .. %.4f m\n", lmin, lmax);
  const Eigen::Vector3d& ff = rows.back().cmd.felt_specific_force_mps2;
  const Eigen::Vector3d& fi = rows.back().f_in;
  std::printf(
      "  specific force at the end: felt (%.3f, %.3f, %.3f), input (%.3f, %.3f, %.3f) m/s^2\n",
      ff.x(), ff.y(), ff.z(), fi.x(), fi.y(), fi.z());
  // How many steps each saturation flag was set.
  std::printf("  flags (steps):");
  bool any = false;
  for (int b = 0; b < 16; ++b) {
    int n = 0;
    for (const Row& r : rows) n += (r.cmd.flags >> b) & 1u;
    if (n) {
      std::printf(" %s=%d", motion::FlagNames(1u << b).c_str(), n);
      any = true;
    }
  }
  std::printf("%s\n", any ? "" : " none");
}

int Run(const Args& a) {
  try {
    if (a.input.empty() == a.manoeuvre.empty()) {
      throw std::invalid_argument("give exactly one of --input or --manoeuvre");
    }
    if (!(a.rate_hz >= 10.0 && a.rate_hz <= 10000.0)) {
      throw std::invalid_argument("--rate must be in [10, 10000] Hz");
    }
    const motion::MotionConfig cfg =
        a.config.empty() ? motion::MotionConfig{} : motion::LoadMotionConfig(a.config);
    std::vector<InputSample> in;
    std::string what;
    if (!a.input.empty()) {
      in = SyntheticSamples(ParseSynthetic(a.input), a.rate_hz, a.tail_s);
      what = a.input;
    } else {
      in = ManoeuvreSamples(a.manoeuvre, a.rate_hz);
      what = "manoeuvre " + a.manoeuvre;
    }
    char rate[32];
    std::snprintf(rate, sizeof rate, " at %.0f Hz", a.rate_hz);
    what += rate;
    const std::vector<Row> rows = RunCueing(cfg, in, a.rate_hz);
    if (!a.csv.empty()) WriteCsv(rows, a.csv);
    if (!a.plot.empty()) WritePlot(rows, a.plot, what);
    PrintSummary(rows, what);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "coxswain-sim washout: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void AddWashoutCommand(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "washout", "run a synthetic input or a manoeuvre through washout, limits and kinematics");
  sub->add_option("--input", args->input,
                  "step:AXIS:AMP:DURATION or sine:AXIS:AMP:FREQ_HZ:DURATION; AXIS surge|sway|heave "
                  "(AMP m/s^2) or roll|pitch|yaw (AMP deg/s)");
  sub->add_option("--manoeuvre", args->manoeuvre, "a physics manoeuvre (accel, turn, ...)");
  sub->add_option("--config", args->config, "motion config JSON (docs/motion.md)");
  sub->add_option("--rate", args->rate_hz, "washout step rate [Hz]")->capture_default_str();
  sub->add_option("--tail", args->tail_s, "seconds of rest input after a synthetic input")
      ->capture_default_str();
  sub->add_option("--csv", args->csv,
                  "write t,x,y,z,roll,pitch,yaw,l1..l6,fx_felt,fy_felt,fz_felt");
  sub->add_option("--plot", args->plot, "write a PNG plot");
  sub->callback([args] {
    const int rc = Run(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cox::tools

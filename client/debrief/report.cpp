#include "debrief/report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace cox::debrief {
namespace {

const char* GearName(int g) { return g == 1 ? "forward" : g == 2 ? "reverse" : "neutral"; }

}  // namespace

DebriefSummary Summarise(const Exercise& ex, uint32_t id, double from_s, double to_s) {
  DebriefSummary s;
  s.recording = ex.header.name;
  s.boat_id = id;
  for (const BoatInfo& b : ex.boats) {
    if (b.id == id) s.boat = b.name;
  }
  s.from_s = from_s;
  s.to_s = to_s;
  s.time_s = to_s - from_s;
  s.truncated = !ex.problem.empty();
  s.problem = ex.problem;
  const BoatSample* prev = nullptr;
  double prev_t = 0, speed_time = 0, speed_integral = 0;
  for (const StateSample& st : ex.states) {
    if (st.sim_time_s < from_s || st.sim_time_s > to_s) continue;
    const BoatSample* b = st.Find(id);
    if (!b) {
      prev = nullptr;
      continue;
    }
    ++s.states;
    s.max_speed_kn = std::max(s.max_speed_kn, b->speed_kn);
    s.max_rpm = std::max(s.max_rpm, b->rpm);
    if (prev) {
      const double dt = st.sim_time_s - prev_t;
      s.distance_m += (b->position_m - prev->position_m).head<2>().norm();
      // Trapezoids: the mean over time, whatever the State spacing.
      speed_integral += 0.5 * (b->speed_kn + prev->speed_kn) * dt;
      speed_time += dt;
    }
    prev = b;
    prev_t = st.sim_time_s;
  }
  s.mean_speed_kn = speed_time > 0 ? speed_integral / speed_time : s.max_speed_kn;
  for (const ExerciseEvent& e : ex.events) {
    if (e.sim_time_s >= from_s && e.sim_time_s <= to_s) s.events.push_back(e);
  }
  return s;
}

nlohmann::json SummaryJson(const DebriefSummary& s) {
  nlohmann::json ev = nlohmann::json::array();
  for (const ExerciseEvent& e : s.events) {
    ev.push_back({{"sim_time_s", e.sim_time_s}, {"what", e.what}, {"who", e.who},
                  {"old_value", e.old_value}, {"new_value", e.new_value},
                  {"boat_id", e.boat_id}, {"caption", e.caption}});
  }
  return {{"recording", s.recording}, {"boat", s.boat},
          {"boat_id", s.boat_id},     {"camera", s.camera},
          {"from_s", s.from_s},       {"to_s", s.to_s},
          {"time_s", s.time_s},       {"distance_m", s.distance_m},
          {"max_speed_kn", s.max_speed_kn}, {"mean_speed_kn", s.mean_speed_kn},
          {"max_rpm", s.max_rpm},     {"states", s.states},
          {"events", ev},             {"truncated", s.truncated},
          {"problem", s.problem},     {"files", s.files}};
}

std::string SummaryTable(const DebriefSummary& s) {
  char buf[512];
  std::string out;
  const auto row = [&](const char* k, const std::string& v) {
    std::snprintf(buf, sizeof buf, "  %-14s %s\n", k, v.c_str());
    out += buf;
  };
  const auto num = [&](const char* f, double v) {
    std::snprintf(buf, sizeof buf, f, v);
    return std::string(buf);
  };
  out += "debrief of " + s.recording + ", boat " + s.boat + "\n";
  row("time", num("%.1f s", s.time_s) + " (sim " + num("%.1f", s.from_s) + " to " + num("%.1f s)", s.to_s));
  row("distance", num("%.1f m", s.distance_m) + num(" (%.3f nm)", s.distance_m / 1852.0));
  row("max speed", num("%.1f kn", s.max_speed_kn));
  row("mean speed", num("%.1f kn", s.mean_speed_kn));
  row("max rpm", num("%.0f", s.max_rpm));
  row("states", std::to_string(s.states));
  row("events", std::to_string(s.events.size()));
  for (const ExerciseEvent& e : s.events) {
    std::snprintf(buf, sizeof buf, "    %8.1f s  %s\n", e.sim_time_s, e.caption.c_str());
    out += buf;
  }
  if (s.truncated) out += "  WARNING: " + s.problem + "\n";
  return out;
}

void WriteStatesCsv(const Exercise& ex, uint32_t id, double from_s, double to_s,
                    const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the CSV");
  out << "sim_time_s,x_m,y_m,z_m,heading_deg,roll_deg,pitch_deg,speed_kn,engine_rpm,throttle,"
         "helm_deg,gear,wind_mps,wind_from_deg,platform_x_m,platform_y_m,platform_z_m,"
         "platform_roll_deg,platform_pitch_deg,platform_yaw_deg\n";
  char buf[512];
  for (const StateSample& st : ex.states) {
    if (st.sim_time_s < from_s || st.sim_time_s > to_s) continue;
    const BoatSample* b = st.Find(id);
    if (!b) continue;
    std::snprintf(buf, sizeof buf,
                  "%.4f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%.3f,%.0f,%.3f,%.2f,%s,%.2f,%.1f,",
                  st.sim_time_s, b->position_m.x(), b->position_m.y(), b->position_m.z(),
                  b->heading_deg, b->roll_deg, b->pitch_deg, b->speed_kn, b->rpm, b->throttle,
                  b->helm_deg, GearName(b->gear), st.wind_mps, st.wind_from_deg);
    out << buf;
    if (b->has_platform) {
      std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.3f,%.3f,%.3f\n", b->platform_x_m,
                    b->platform_y_m, b->platform_z_m, b->platform_roll_deg, b->platform_pitch_deg,
                    b->platform_yaw_deg);
      out << buf;
    } else {
      out << ",,,,,\n";
    }
  }
  if (!out) throw std::runtime_error(path + ": cannot write the CSV");
}

}  // namespace cox::debrief

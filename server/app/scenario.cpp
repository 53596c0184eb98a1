#include "app/scenario.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "boat/boat_config.h"

namespace cox::app {

namespace {

using nlohmann::json;

[[noreturn]] void Fail(const std::string& src, const std::string& field, const std::string& why) {
  throw ScenarioError(src + ": " + field + ": " + why);
}

void OnlyKeys(const json& j, const std::string& src, const std::string& where,
              std::initializer_list<const char*> known) {
  if (!j.is_object()) Fail(src, where.empty() ? "(root)" : where, "must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) Fail(src, (where.empty() ? "" : where + ".") + it.key(), "unknown field");
  }
}

double Number(const json& j, const std::string& src, const std::string& where, const char* key,
              double fallback) {
  auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (!it->is_number()) Fail(src, where + "." + key, "must be a number");
  return it->get<double>();
}

std::string Text(const json& j, const std::string& src, const std::string& where, const char* key,
                 const std::string& fallback) {
  auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (!it->is_string()) Fail(src, where + "." + key, "must be a string");
  return it->get<std::string>();
}

physics::Pose2 ParsePose(const json& j, const std::string& src, const std::string& where) {
  OnlyKeys(j, src, where, {"x_m", "y_m", "heading_deg"});
  physics::Pose2 p;
  p.x_m = Number(j, src, where, "x_m", 0.0);
  p.y_m = Number(j, src, where, "y_m", 0.0);
  p.heading_deg = Number(j, src, where, "heading_deg", 0.0);
  return p;
}

void ParseEnvironment(const json& e, const std::string& src, Scenario* s) {
  OnlyKeys(e, src, "environment", {"wind", "sea", "shadow", "time_scale"});
  if (auto it = e.find("wind"); it != e.end()) {
    OnlyKeys(*it, src, "environment.wind",
             {"speed_mps", "from_deg", "gust_mps", "gust_period_s", "seed"});
    physics::WindParams w;
    w.speed_mps = Number(*it, src, "environment.wind", "speed_mps", w.speed_mps);
    w.from_deg = Number(*it, src, "environment.wind", "from_deg", w.from_deg);
    w.gust_mps = Number(*it, src, "environment.wind", "gust_mps", w.gust_mps);
    w.gust_period_s = Number(*it, src, "environment.wind", "gust_period_s", w.gust_period_s);
    if (auto sd = it->find("seed"); sd != it->end()) {
      if (!sd->is_number_unsigned()) Fail(src, "environment.wind.seed", "must be an unsigned integer");
      w.seed = sd->get<uint64_t>();
    }
    s->wind = w;
  }
  if (auto it = e.find("sea"); it != e.end()) {
    try {
      s->sea = it->get<sea::SeaParams>();
    } catch (const std::exception& ex) {
      Fail(src, "environment.sea", ex.what());
    }
  }
  if (auto it = e.find("shadow"); it != e.end()) {
    OnlyKeys(*it, src, "environment.shadow", {"enabled", "reach_m"});
    physics::ShadowParams sh;
    if (auto en = it->find("enabled"); en != it->end()) {
      if (!en->is_boolean()) Fail(src, "environment.shadow.enabled", "must be true or false");
      sh.enabled = en->get<bool>();
    }
    sh.reach_m = Number(*it, src, "environment.shadow", "reach_m", sh.reach_m);
    s->shadow = sh;
  }
  if (e.contains("time_scale")) s->time_scale = Number(e, src, "environment", "time_scale", 1.0);
}

ScenarioBoat ParseBoat(const json& b, const std::string& src, const std::string& where,
                       const std::string& base_dir) {
  OnlyKeys(b, src, where, {"name", "boat_file", "spawn"});
  ScenarioBoat out;
  out.def.name = Text(b, src, where, "name", "boat");
  out.boat_file = Text(b, src, where, "boat_file", "");
  if (!out.boat_file.empty()) {
    // Boat files are relative to the scenario file.
    std::filesystem::path p(out.boat_file);
    if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
    try {
      out.def.config = boat::LoadBoatConfig(p.string());
      // Its hull too (a mesh that is missing or not closed, a helix point
      // outside it), so a bad boat type is refused before any boat is replaced.
      (void)boat::BuildHull(out.def.config);
    } catch (const std::exception& ex) {
      Fail(src, where + ".boat_file", ex.what());
    }
  }
  if (auto it = b.find("spawn"); it != b.end()) out.def.spawn = ParsePose(*it, src, where + ".spawn");
  return out;
}

physics::TrafficDef ParseTraffic(const json& t, const std::string& src, const std::string& where) {
  OnlyKeys(t, src, where,
           {"name", "length_m", "beam_m", "height_m", "speed_mps", "loop", "waypoints"});
  physics::TrafficDef d;
  d.name = Text(t, src, where, "name", d.name);
  d.length_m = Number(t, src, where, "length_m", d.length_m);
  d.beam_m = Number(t, src, where, "beam_m", d.beam_m);
  d.height_m = Number(t, src, where, "height_m", d.height_m);
  d.speed_mps = Number(t, src, where, "speed_mps", d.speed_mps);
  if (auto it = t.find("loop"); it != t.end()) {
    if (!it->is_boolean()) Fail(src, where + ".loop", "must be true or false");
    d.loop = it->get<bool>();
  }
  auto wp = t.find("waypoints");
  if (wp == t.end() || !wp->is_array() || wp->empty()) {
    Fail(src, where + ".waypoints", "needs an array of at least one {x_m, y_m}");
  }
  for (size_t i = 0; i < wp->size(); ++i) {
    d.waypoints.push_back(ParsePose((*wp)[i], src, where + ".waypoints[" + std::to_string(i) + "]"));
  }
  return d;
}

}  // namespace

Scenario ParseScenario(const json& j, const std::string& src, const std::string& base_dir) {
  OnlyKeys(j, src, "", {"name", "environment", "boats", "traffic", "course", "exercise"});
  Scenario s;
  s.name = Text(j, src, "", "name", s.name);
  if (auto it = j.find("environment"); it != j.end()) ParseEnvironment(*it, src, &s);
  if (auto it = j.find("boats"); it != j.end()) {
    if (!it->is_array()) Fail(src, "boats", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      s.boats.push_back(ParseBoat((*it)[i], src, "boats[" + std::to_string(i) + "]", base_dir));
    }
  }
  if (auto it = j.find("traffic"); it != j.end()) {
    if (!it->is_array()) Fail(src, "traffic", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      s.traffic.push_back(ParseTraffic((*it)[i], src, "traffic[" + std::to_string(i) + "]"));
    }
  }
  if (auto it = j.find("course"); it != j.end()) {
    try {
      s.course = course::ParseCourse(*it, src, "course");
    } catch (const course::CourseError& e) {
      throw ScenarioError(e.what());
    }
    if (s.course.name.empty()) s.course.name = s.name;
  }
  // After the course: gates name its buoys.
  if (auto it = j.find("exercise"); it != j.end()) {
    try {
      s.exercise = exercise::ParseExercise(*it, s.course, src, "exercise");
    } catch (const exercise::ExerciseError& e) {
      throw ScenarioError(e.what());
    }
  }
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ScenarioError(path + ": not valid JSON: " + e.what());
  }
  return ParseScenario(j, path, std::filesystem::path(path).parent_path().string());
}

Scenario ParseScenarioText(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw ScenarioError(source + ": not valid JSON: " + e.what());
  }
  return ParseScenario(j, source, "");
}

}  // namespace cox::app

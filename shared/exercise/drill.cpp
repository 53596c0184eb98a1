#include "exercise/drill.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace cox::exercise {

namespace {

using nlohmann::json;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kMaxCoordinate_m = 1e6;
/// A direction closer than this to the gate line itself is a typo: the boat
/// would slide along the line instead of across it.
constexpr double kMinCrossingAngle_deg = 20.0;

[[noreturn]] void Fail(const std::string& src, const std::string& field, const std::string& why) {
  throw ExerciseError(src + ": " + field + ": " + why);
}

void OnlyKeys(const json& j, const std::string& src, const std::string& where,
              std::initializer_list<const char*> known) {
  if (!j.is_object()) Fail(src, where, "must be a JSON object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) Fail(src, where + "." + it.key(), "unknown field");
  }
}

std::string Range(double lo, double hi) {
  auto s = [](double v) {
    std::string t = std::to_string(v);
    t.erase(t.find_last_not_of('0') + 1);
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
  };
  return "must be a number in [" + s(lo) + ", " + s(hi) + "]";
}

double Number(const json& j, const std::string& src, const std::string& where, const char* key,
              double fallback, double lo, double hi) {
  auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (!it->is_number()) Fail(src, where + "." + key, Range(lo, hi));
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) Fail(src, where + "." + key, Range(lo, hi));
  return v;
}

std::string Text(const json& j, const std::string& src, const std::string& where, const char* key) {
  auto it = j.find(key);
  if (it == j.end()) return "";
  if (!it->is_string()) Fail(src, where + "." + key, "must be a string");
  return it->get<std::string>();
}

/// A buoy name of the course, or an {x_m, y_m} point.
Point ParsePoint(const json& j, const course::Course& c, const std::string& src,
                 const std::string& where) {
  if (j.is_string()) {
    const std::string name = j.get<std::string>();
    for (const course::Buoy& b : c.buoys) {
      if (b.name == name) return {b.x_m, b.y_m};
    }
    Fail(src, where, "no buoy named \"" + name + "\" on the course");
  }
  if (!j.is_object()) Fail(src, where, "must be a buoy name or {\"x_m\", \"y_m\"}");
  OnlyKeys(j, src, where, {"x_m", "y_m"});
  if (!j.contains("x_m") || !j.contains("y_m")) Fail(src, where, "needs x_m and y_m");
  return {Number(j, src, where, "x_m", 0, -kMaxCoordinate_m, kMaxCoordinate_m),
          Number(j, src, where, "y_m", 0, -kMaxCoordinate_m, kMaxCoordinate_m)};
}

Gate ParseGate(const json& j, const course::Course& c, const std::string& src,
               const std::string& where, size_t index) {
  OnlyKeys(j, src, where,
           {"name", "between", "a", "b", "direction_deg", "min_speed_kn", "max_speed_kn"});
  Gate g;
  g.name = Text(j, src, where, "name");
  if (g.name.empty()) g.name = "gate " + std::to_string(index + 1);
  if (auto it = j.find("between"); it != j.end()) {
    if (j.contains("a") || j.contains("b")) Fail(src, where, "give \"between\" or \"a\" and \"b\", not both");
    if (!it->is_array() || it->size() != 2) {
      Fail(src, where + ".between", "must be two buoy names or points");
    }
    g.a = ParsePoint((*it)[0], c, src, where + ".between[0]");
    g.b = ParsePoint((*it)[1], c, src, where + ".between[1]");
  } else {
    if (!j.contains("a") || !j.contains("b")) Fail(src, where, "needs \"between\" or \"a\" and \"b\"");
    g.a = ParsePoint(j.at("a"), c, src, where + ".a");
    g.b = ParsePoint(j.at("b"), c, src, where + ".b");
  }
  const double len = std::hypot(g.b.x_m - g.a.x_m, g.b.y_m - g.a.y_m);
  if (len < 0.5) Fail(src, where, "its ends are less than 0.5 m apart");
  if (!j.contains("direction_deg")) Fail(src, where + ".direction_deg", "missing: the direction of passage");
  g.direction_deg = Number(j, src, where, "direction_deg", 0, 0.0, 360.0);
  // The direction must cross the line, not run along it.
  const double dx = std::sin(g.direction_deg * kDegToRad), dy = std::cos(g.direction_deg * kDegToRad);
  const double across = std::abs(dx * (g.b.y_m - g.a.y_m) - dy * (g.b.x_m - g.a.x_m)) / len;
  if (across < std::sin(kMinCrossingAngle_deg * kDegToRad)) {
    Fail(src, where + ".direction_deg",
         "runs along the gate line; it must cross it (at least 20 degrees off the line)");
  }
  g.min_speed_kn = Number(j, src, where, "min_speed_kn", 0.0, 0.0, 60.0);
  g.max_speed_kn = Number(j, src, where, "max_speed_kn", 0.0, 0.0, 60.0);
  if (g.max_speed_kn > 0 && g.max_speed_kn < g.min_speed_kn) {
    Fail(src, where + ".max_speed_kn", "is below min_speed_kn");
  }
  return g;
}

size_t GateRef(const json& j, const Drill& d, const std::string& src, const std::string& where) {
  if (j.is_number_unsigned()) {
    const size_t i = j.get<size_t>();
    if (i >= 1 && i <= d.gates.size()) return i - 1;
  } else if (j.is_string()) {
    for (size_t i = 0; i < d.gates.size(); ++i) {
      if (d.gates[i].name == j.get<std::string>()) return i;
    }
    Fail(src, where, "no gate named \"" + j.get<std::string>() + "\" in this drill");
  }
  Fail(src, where, "must be a gate name or number 1.." + std::to_string(d.gates.size()));
}

Drill ParseDrill(const json& j, const course::Course& c, const std::string& src,
                 const std::string& where) {
  OnlyKeys(j, src, where,
           {"name", "description", "time_limit_s", "par_time_s", "gates", "speed_windows", "inside"});
  Drill d;
  d.name = Text(j, src, where, "name");
  if (d.name.empty() || d.name.size() > 64) Fail(src, where + ".name", "needs a name of 1..64 characters");
  d.description = Text(j, src, where, "description");
  d.time_limit_s = Number(j, src, where, "time_limit_s", 0.0, 0.0, 36000.0);
  d.par_time_s = Number(j, src, where, "par_time_s", 0.0, 0.0, 36000.0);
  auto gates = j.find("gates");
  if (gates == j.end() || !gates->is_array() || gates->empty()) {
    Fail(src, where + ".gates", "needs an array of at least one gate");
  }
  if (gates->size() > kMaxGates) Fail(src, where + ".gates", "at most " + std::to_string(kMaxGates) + " gates");
  for (size_t i = 0; i < gates->size(); ++i) {
    d.gates.push_back(ParseGate((*gates)[i], c, src, where + ".gates[" + std::to_string(i) + "]", i));
  }
  if (auto it = j.find("speed_windows"); it != j.end()) {
    if (!it->is_array()) Fail(src, where + ".speed_windows", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string w = where + ".speed_windows[" + std::to_string(i) + "]";
      const json& sw = (*it)[i];
      OnlyKeys(sw, src, w, {"from", "to", "target_kn", "tolerance_kn"});
      if (!sw.contains("from") || !sw.contains("to") || !sw.contains("target_kn")) {
        Fail(src, w, "needs from, to and target_kn");
      }
      SpeedWindow win;
      win.from = GateRef(sw.at("from"), d, src, w + ".from");
      win.to = GateRef(sw.at("to"), d, src, w + ".to");
      if (win.to <= win.from) Fail(src, w + ".to", "must be a gate after \"from\"");
      win.target_kn = Number(sw, src, w, "target_kn", 0.0, 0.0, 60.0);
      win.tolerance_kn = Number(sw, src, w, "tolerance_kn", win.tolerance_kn, 0.0, 30.0);
      d.windows.push_back(win);
    }
  }
  if (auto it = j.find("inside"); it != j.end()) {
    if (!it->is_array() || it->size() < 3) Fail(src, where + ".inside", "must be a polygon of at least 3 buoys or points");
    for (size_t i = 0; i < it->size(); ++i) {
      d.inside.push_back(ParsePoint((*it)[i], c, src, where + ".inside[" + std::to_string(i) + "]"));
    }
  }
  return d;
}

Weights ParseWeights(const json& j, const std::string& src, const std::string& where) {
  OnlyKeys(j, src, where,
           {"gate_missed", "wrong_way", "speed_fault", "buoy_contact", "boat_contact",
            "corridor_exit", "time_over_s", "speed_rms_kn", "reversal"});
  Weights w;
  auto n = [&](const char* key, double fallback) { return Number(j, src, where, key, fallback, 0.0, 100.0); };
  w.gate_missed = n("gate_missed", w.gate_missed);
  w.wrong_way = n("wrong_way", w.wrong_way);
  w.speed_fault = n("speed_fault", w.speed_fault);
  w.buoy_contact = n("buoy_contact", w.buoy_contact);
  w.boat_contact = n("boat_contact", w.boat_contact);
  w.corridor_exit = n("corridor_exit", w.corridor_exit);
  w.time_over_s = n("time_over_s", w.time_over_s);
  w.speed_rms_kn = n("speed_rms_kn", w.speed_rms_kn);
  w.reversal = n("reversal", w.reversal);
  return w;
}

}  // namespace

const Drill* Exercise::Find(const std::string& name) const {
  for (const Drill& d : drills) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

Exercise ParseExercise(const json& j, const course::Course& c, const std::string& src,
                       const std::string& where) {
  OnlyKeys(j, src, where, {"weights", "buoy_radius_m", "start", "drills"});
  Exercise e;
  if (auto it = j.find("weights"); it != j.end()) e.weights = ParseWeights(*it, src, where + ".weights");
  e.buoy_radius_m = Number(j, src, where, "buoy_radius_m", e.buoy_radius_m, 0.05, 10.0);
  auto drills = j.find("drills");
  if (drills == j.end() || !drills->is_array() || drills->empty()) {
    Fail(src, where + ".drills", "needs an array of at least one drill");
  }
  if (drills->size() > kMaxDrills) Fail(src, where + ".drills", "at most " + std::to_string(kMaxDrills) + " drills");
  for (size_t i = 0; i < drills->size(); ++i) {
    const std::string w = where + ".drills[" + std::to_string(i) + "]";
    Drill d = ParseDrill((*drills)[i], c, src, w);
    if (e.Find(d.name)) Fail(src, w + ".name", "two drills named \"" + d.name + "\"");
    e.drills.push_back(std::move(d));
  }
  e.start = Text(j, src, where, "start");
  if (!e.start.empty() && !e.Find(e.start)) {
    Fail(src, where + ".start", "no drill named \"" + e.start + "\"");
  }
  return e;
}

}  // namespace cox::exercise

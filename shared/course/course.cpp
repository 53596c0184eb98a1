#include "course/course.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace cox::course {

namespace {

using nlohmann::json;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kMaxCoordinate_m = 1e6;

[[noreturn]] void Fail(const std::string& src, const std::string& field, const std::string& why) {
  throw CourseError(src + ": " + field + ": " + why);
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

double Number(const json& j, const std::string& src, const std::string& where, const char* key,
              double fallback, double lo, double hi) {
  auto it = j.find(key);
  if (it == j.end()) return fallback;
  if (!it->is_number()) Fail(src, where + "." + key, "must be a number");
  const double v = it->get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    Fail(src, where + "." + key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

BuoySide ParseSide(const json& j, const std::string& src, const std::string& where) {
  auto it = j.find("side");
  if (it == j.end()) return BuoySide::kMark;
  if (it->is_string()) {
    const std::string s = it->get<std::string>();
    if (s == "port") return BuoySide::kPort;
    if (s == "starboard") return BuoySide::kStarboard;
    if (s == "mark") return BuoySide::kMark;
  }
  Fail(src, where + ".side", "must be \"port\", \"starboard\" or \"mark\"");
}

}  // namespace

const char* SideName(BuoySide s) {
  switch (s) {
    case BuoySide::kPort: return "port";
    case BuoySide::kStarboard: return "starboard";
    default: return "mark";
  }
}

std::vector<Buoy> CorridorBuoys(const CorridorDef& def) {
  // Along- and across-corridor unit vectors (world east, north).
  const double h = def.heading_deg * kDegToRad;
  const double ax = std::sin(h), ay = std::cos(h);
  const double sx = ay, sy = -ax;  // to starboard of the direction along
  std::vector<Buoy> out;
  out.reserve(2 * static_cast<size_t>(std::max(def.buoys_per_line, 0)));
  for (BuoySide side : {BuoySide::kPort, BuoySide::kStarboard}) {
    const double s = side == BuoySide::kPort ? -0.5 : 0.5;
    for (int i = 0; i < def.buoys_per_line; ++i) {
      Buoy b;
      // Built with append: GCC 12 warns falsely (-Wrestrict) on char* + std::string.
      b.name.assign(1, side == BuoySide::kPort ? 'P' : 'S').append(std::to_string(i + 1));
      b.x_m = def.x_m + ax * (i * def.buoy_spacing_m) + sx * (s * def.line_spacing_m);
      b.y_m = def.y_m + ay * (i * def.buoy_spacing_m) + sy * (s * def.line_spacing_m);
      b.side = side;
      out.push_back(std::move(b));
    }
  }
  return out;
}

Course ParseCourse(const json& j, const std::string& src, const std::string& where) {
  OnlyKeys(j, src, where, {"name", "buoys", "corridor"});
  Course c;
  if (auto it = j.find("name"); it != j.end()) {
    if (!it->is_string()) Fail(src, where + ".name", "must be a string");
    c.name = it->get<std::string>();
  }
  if (auto it = j.find("buoys"); it != j.end()) {
    if (!it->is_array()) Fail(src, where + ".buoys", "must be an array");
    for (size_t i = 0; i < it->size(); ++i) {
      const std::string w = where + ".buoys[" + std::to_string(i) + "]";
      const json& b = (*it)[i];
      OnlyKeys(b, src, w, {"name", "x_m", "y_m", "side"});
      Buoy buoy;
      if (auto n = b.find("name"); n != b.end()) {
        if (!n->is_string()) Fail(src, w + ".name", "must be a string");
        buoy.name = n->get<std::string>();
      }
      if (!b.contains("x_m") || !b.contains("y_m")) Fail(src, w, "needs x_m and y_m");
      buoy.x_m = Number(b, src, w, "x_m", 0.0, -kMaxCoordinate_m, kMaxCoordinate_m);
      buoy.y_m = Number(b, src, w, "y_m", 0.0, -kMaxCoordinate_m, kMaxCoordinate_m);
      buoy.side = ParseSide(b, src, w);
      c.buoys.push_back(std::move(buoy));
    }
  }
  if (auto it = j.find("corridor"); it != j.end()) {
    const std::string w = where + ".corridor";
    OnlyKeys(*it, src, w,
             {"x_m", "y_m", "heading_deg", "buoys_per_line", "line_spacing_m", "buoy_spacing_m"});
    CorridorDef d;
    d.x_m = Number(*it, src, w, "x_m", d.x_m, -kMaxCoordinate_m, kMaxCoordinate_m);
    d.y_m = Number(*it, src, w, "y_m", d.y_m, -kMaxCoordinate_m, kMaxCoordinate_m);
    d.heading_deg = Number(*it, src, w, "heading_deg", d.heading_deg, -720.0, 720.0);
    d.buoys_per_line =
        static_cast<int>(Number(*it, src, w, "buoys_per_line", d.buoys_per_line, 0, 1000));
    d.line_spacing_m = Number(*it, src, w, "line_spacing_m", d.line_spacing_m, 0.1, 10000.0);
    d.buoy_spacing_m = Number(*it, src, w, "buoy_spacing_m", d.buoy_spacing_m, 0.1, 10000.0);
    for (Buoy& b : CorridorBuoys(d)) c.buoys.push_back(std::move(b));
  }
  if (c.buoys.size() > kMaxBuoys) {
    Fail(src, where, "at most " + std::to_string(kMaxBuoys) + " buoys (got " +
                         std::to_string(c.buoys.size()) + ")");
  }
  return c;
}

}  // namespace cox::course

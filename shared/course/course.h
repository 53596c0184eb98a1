#pragma once
/// A course: the buoys of an exercise, fixed in the world (seed 000 §4.2:
/// two parallel lines of 20 buoys, 20 m apart, 30 m between buoys). Part of
/// a scenario; the server streams it to every client (wire::Course), the
/// console draws it on the map and the channels render it.
///
/// JSON (every key optional; unknown keys refused):
///   { "name": "seed 000 corridor",
///     "buoys": [ {"name", "x_m", "y_m", "side": "port" | "starboard" | "mark"} ],
///     "corridor": {"x_m", "y_m", "heading_deg", "buoys_per_line", "line_spacing_m",
///                  "buoy_spacing_m"} }
/// A corridor adds its 2 x buoys_per_line buoys after the listed ones.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace cox::course {

enum class BuoySide : uint8_t { kPort = 0, kStarboard = 1, kMark = 2 };

struct Buoy {
  std::string name;
  double x_m{0.0};  ///< world east
  double y_m{0.0};  ///< world north
  BuoySide side{BuoySide::kPort};
};

/// The seed 000 test course: two parallel lines of buoys.
struct CorridorDef {
  double x_m{0.0}, y_m{40.0};   ///< centre of the corridor's entrance (world)
  double heading_deg{0.0};      ///< direction along the corridor (nautical)
  int buoys_per_line{20};       ///< seed 000: 20
  double line_spacing_m{20.0};  ///< seed 000: 20 m between the lines
  double buoy_spacing_m{30.0};  ///< seed 000: 30 m between buoys
};

struct Course {
  std::string name;
  std::vector<Buoy> buoys;
};

inline constexpr size_t kMaxBuoys = 2000;

/// The 2 x buoys_per_line buoys of a corridor, port line first, named
/// "P1".."Pn" and "S1".."Sn" from the entrance.
std::vector<Buoy> CorridorBuoys(const CorridorDef& def);

/// A bad course: "SOURCE: FIELD: REASON".
class CourseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a course object (`where` is its field path for errors, e.g. "course").
/// Throws CourseError naming source, field and reason.
Course ParseCourse(const nlohmann::json& j, const std::string& source, const std::string& where);

/// "port", "starboard", "mark".
const char* SideName(BuoySide s);

}  // namespace cox::course

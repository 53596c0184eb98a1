#pragma once
/// Drills: a scenario's `exercise` section (docs/exercise.md). Each drill is
/// a list of ordered gates on the course (a line between two buoys or two
/// points, passed in a given direction), speed windows between gates, a time
/// limit and a par time; the exercise gives the penalty weights of the score
/// (100 % - sum of weight x penalty). Parsed once when the scenario loads;
/// buoy names are resolved to points here, so scoring never looks them up.
///
/// JSON (docs/exercise.md has every field and default):
///   "exercise": {
///     "weights": {"gate_missed": 10, "wrong_way": 5, ...},
///     "buoy_radius_m": 0.5, "start": "slalom",
///     "drills": [ {"name", "description", "time_limit_s", "par_time_s",
///                  "gates": [ {"name", "between": ["P2", "P3"] | "a": {"x_m","y_m"}, "b": {...},
///                              "direction_deg", "min_speed_kn", "max_speed_kn"} ],
///                  "speed_windows": [ {"from", "to", "target_kn", "tolerance_kn"} ],
///                  "inside": ["P1", "P20", "S20", "S1"] } ] }

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "course/course.h"

namespace cox::exercise {

struct Point {
  double x_m{0.0};  ///< world east
  double y_m{0.0};  ///< world north
};

/// A line to pass, from a to b, in the direction `direction_deg` (nautical:
/// the way the boat must be heading across it, within 90°).
struct Gate {
  std::string name;
  Point a, b;
  double direction_deg{0.0};
  double min_speed_kn{0.0};  ///< 0 = no minimum; slower at the line is a speed fault
  double max_speed_kn{0.0};  ///< 0 = no maximum; faster at the line is a speed fault
};

/// Hold target_kn ± tolerance_kn from passing gate `from` until gate `to`.
struct SpeedWindow {
  size_t from{0}, to{0};  ///< gate indices, from < to
  double target_kn{0.0};
  double tolerance_kn{2.0};
};

struct Drill {
  std::string name;
  std::string description;
  std::vector<Gate> gates;            ///< in the order they must be passed, at least one
  std::vector<SpeedWindow> windows;
  double time_limit_s{0.0};           ///< from the first gate; 0 = none
  double par_time_s{0.0};             ///< seconds over it are penalised; 0 = none
  std::vector<Point> inside;          ///< polygon to stay in while running (empty = none)
};

/// Penalty weights: points off 100 % per unit of each penalty.
struct Weights {
  double gate_missed{10.0};     ///< per gate missed (skipped, or left when the drill ended)
  double wrong_way{5.0};        ///< per crossing of the next gate the wrong way
  double speed_fault{5.0};      ///< per gate passed outside its min/max speed
  double buoy_contact{5.0};     ///< per buoy touched
  double boat_contact{20.0};    ///< per boat or vessel touched
  double corridor_exit{5.0};    ///< per exit from the drill's `inside` polygon
  double time_over_s{0.5};      ///< per second over the par time
  double speed_rms_kn{2.0};     ///< per knot of RMS speed error beyond the tolerance
  double reversal{0.2};         ///< per throttle or helm reversal
};

struct Exercise {
  Weights weights;
  double buoy_radius_m{0.5};    ///< buoys touch a hull within this of its outline
  std::string start;            ///< drill started for every boat when the scenario loads ("" = none)
  std::vector<Drill> drills;

  /// The drill called `name`, or null.
  const Drill* Find(const std::string& name) const;
};

inline constexpr size_t kMaxDrills = 64;
inline constexpr size_t kMaxGates = 200;

/// A bad exercise section: "SOURCE: FIELD: REASON".
class ExerciseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses an exercise object (`where` is its field path, e.g. "exercise");
/// buoy names refer to `course`. Throws ExerciseError naming source, field and reason.
Exercise ParseExercise(const nlohmann::json& j, const course::Course& course,
                       const std::string& source, const std::string& where);

}  // namespace cox::exercise

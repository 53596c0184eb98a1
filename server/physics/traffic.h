#pragma once
/// Scripted traffic vessels: large box hulls moving at constant speed along
/// legs between waypoints. Kinematic (not on Simbody): they shadow the wind.

#include <map>
#include <vector>

#include "physics/wind_shadow.h"
#include "physics/world_types.h"

namespace cox::physics {

class TrafficSet {
 public:
  /// Throws std::invalid_argument for a def without waypoints or bad sizes.
  TrafficId Add(const TrafficDef& def);
  bool Remove(TrafficId id);
  bool Replace(TrafficId id, const TrafficDef& def);
  /// Moves every vessel along its legs by dt.
  void Advance(double dt);
  std::vector<TrafficState> States() const;
  /// Appends each vessel's hull box (waterline up) for wind shadowing; no allocation
  /// beyond the vector's growth.
  void AppendOccluders(std::vector<Occluder>* out) const;
  bool empty() const { return vessels_.empty(); }
  /// Every vessel's route and progress (replay take-over).
  std::vector<TrafficRestart> Restarts() const;
  /// Replaces all vessels by these, ids and progress kept. Throws
  /// std::invalid_argument for a bad def before changing anything.
  void Restore(const std::vector<TrafficRestart>& traffic);

 private:
  struct Vessel {
    TrafficDef def;
    int leg{0};            // heading from waypoint leg to leg+1
    double along_m{0};     // distance travelled along the current leg
    bool stopped{false};
  };
  static void Validate(const TrafficDef& def);
  static Pose2 PoseOf(const Vessel& v);
  static TrafficState StateOf(TrafficId id, const Vessel& v);
  std::map<TrafficId, Vessel> vessels_;
  TrafficId next_{1};
};

}  // namespace cox::physics

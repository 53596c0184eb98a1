#pragma once
/// A recording loaded for a debrief: every State reduced to what the video,
/// the HUD, the plots and the CSV need (poses, telemetry, wind, traffic, the
/// sea's parameters by index), every Event, the boats and the course. A
/// one-hour two-boat recording (108 k States) takes about 60 MB this way
/// instead of ~400 MB of parsed protobufs. No GL, no sockets.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "channel/scene.h"
#include "coxswain.pb.h"
#include "recording/format.h"

namespace cox::debrief {

/// One boat at one recorded State.
struct BoatSample {
  uint32_t id{0};
  Eigen::Vector3d position_m{0, 0, 0};  ///< world, hull-frame origin
  Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};  ///< hull -> world
  double heading_deg{0}, roll_deg{0}, pitch_deg{0};
  double speed_kn{0};
  double rpm{0};
  double throttle{0};  ///< 0..1
  double helm_deg{0};  ///< > 0 to starboard
  int gear{0};         ///< wire::Gear
  bool has_platform{false};
  double platform_x_m{0}, platform_y_m{0}, platform_z_m{0};
  double platform_roll_deg{0}, platform_pitch_deg{0}, platform_yaw_deg{0};
};

/// One recorded State.
struct StateSample {
  double sim_time_s{0};
  std::vector<BoatSample> boats;
  std::vector<channel::TrafficBox> traffic;
  int sea{0};  ///< index into Exercise::seas
  double wind_mps{0}, wind_from_deg{0};
  const BoatSample* Find(uint32_t id) const;
};

struct ExerciseEvent {
  double sim_time_s{0};
  std::string who, what, old_value, new_value;
  uint32_t boat_id{0};
  /// "wind 12 → 25 kn by ines", "boat reset: red by ines" (EventCaption).
  std::string caption;
};

struct BoatInfo {
  uint32_t id{0};
  std::string name;
};

struct Exercise {
  std::string path;
  recording::RecordingHeader header;
  std::vector<StateSample> states;  ///< in sim-time order (a State not after its predecessor is skipped)
  std::vector<wire::SeaParams> seas;  ///< distinct sea parameters, in order of appearance
  std::vector<channel::Buoy> buoys;   ///< the newest course recorded
  std::vector<BoatInfo> boats;        ///< every boat seen, in order of appearance
  std::vector<ExerciseEvent> events;
  bool complete{false};  ///< the file ended with its end marker
  std::string problem;   ///< "" or the reader's truncation message

  double start_s() const { return states.empty() ? 0.0 : states.front().sim_time_s; }
  double end_s() const { return states.empty() ? 0.0 : states.back().sim_time_s; }
  /// A boat by name or by id ("2"); nullptr if none.
  const BoatInfo* FindBoat(const std::string& name_or_id) const;
};

/// Reads the whole recording. `progress(fraction)` is called now and then.
/// Throws recording::RecordingError ("FILE: not a coxswain recording", ...)
/// as the reader does; a truncated file loads up to its last whole record
/// with `problem` set.
Exercise LoadExercise(const std::string& path,
                      const std::function<void(double)>& progress = nullptr);

/// The caption shown in the video when `e` happens: "wind 12 → 25 kn by
/// ines", "time scale 1 → 4 by ines", "boat reset: red".
std::string EventCaption(const wire::Event& e, const std::vector<BoatInfo>& boats);

}  // namespace cox::debrief

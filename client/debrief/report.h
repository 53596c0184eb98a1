#pragma once
/// The debrief's numbers: a CSV of the boat's recorded States in the range
/// and a summary (distance, max and mean speed, time, events) as JSON and as
/// the table coxswain-debrief prints. Pure but for the file writes.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "debrief/exercise.h"

namespace cox::debrief {

struct DebriefSummary {
  std::string recording;
  std::string boat;
  uint32_t boat_id{0};
  std::string camera;
  double from_s{0}, to_s{0};  ///< sim time range
  double time_s{0};           ///< to - from
  double distance_m{0};       ///< along the horizontal track
  double max_speed_kn{0};
  double mean_speed_kn{0};  ///< time-weighted over the range
  double max_rpm{0};
  long states{0};  ///< of the boat in the range
  std::vector<ExerciseEvent> events;  ///< in the range
  bool truncated{false};
  std::string problem;
  std::vector<std::string> files;  ///< outputs written (names in the folder)
};

/// The boat's States with from <= t <= to and the events in that range.
DebriefSummary Summarise(const Exercise& ex, uint32_t boat_id, double from_s, double to_s);

nlohmann::json SummaryJson(const DebriefSummary& s);
/// The printed table (one line per figure, then the events).
std::string SummaryTable(const DebriefSummary& s);

/// CSV: sim_time_s, x_m, y_m, z_m, heading_deg, roll_deg, pitch_deg,
/// speed_kn, engine_rpm, throttle, helm_deg, gear, wind_mps, wind_from_deg,
/// platform_x_m .. platform_yaw_deg (empty without a platform). Throws
/// std::runtime_error if the file cannot be written.
void WriteStatesCsv(const Exercise& ex, uint32_t boat_id, double from_s, double to_s,
                    const std::string& path);

}  // namespace cox::debrief

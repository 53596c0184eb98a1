#pragma once
/// One boat's run of one drill, scored as it goes (docs/exercise.md).
/// Pure: the caller feeds samples of the boat (sim time, position, speed,
/// controls) and contacts; the run says what happened (news) and keeps the
/// score. No clock, no I/O.
///
/// A run is ready until the boat passes a gate the right way, running from
/// that crossing (the drill's clock starts there) and over when the last gate
/// is resolved (finished), the time limit runs out (timed out, the gates left
/// are missed) or the instructor stops it (stopped, likewise).
/// Score = 100 % - sum of weight x penalty, clamped to 0..100 (Weights).

#include <cstdint>
#include <string>
#include <vector>

#include "exercise/drill.h"

namespace cox::exercise {

/// What the run reads of its boat each sample.
struct BoatSample {
  double t_s{0};           ///< sim time
  double x_m{0}, y_m{0};   ///< world position of the boat's centre (its footprint's middle)
  double speed_kn{0};      ///< horizontal speed over ground
  double throttle{0};      ///< 0..1
  double helm_deg{0};      ///< -60..60
};

enum class RunStatus : uint8_t { kReady, kRunning, kFinished, kTimedOut, kStopped };
enum class GateStatus : uint8_t { kPending, kPassed, kMissed };

struct GateResult {
  GateStatus status{GateStatus::kPending};
  int wrong_way{0};          ///< crossings the wrong way while it was the next gate
  bool speed_fault{false};   ///< passed outside its min/max speed
  double time_s{0};          ///< drill time when passed
  double speed_kn{0};        ///< speed when passed
};

/// One term of the score: `amount` of a penalty, times its weight.
struct PenaltyLine {
  std::string what;          ///< "gates missed", "buoy contacts", ...
  double amount{0};          ///< count, seconds or knots
  double weight{0};          ///< points per unit
  double points{0};          ///< amount x weight, taken off 100
};

struct Score {
  int gates_passed{0}, gates_missed{0}, wrong_way{0}, speed_faults{0};
  int buoy_contacts{0}, boat_contacts{0}, corridor_exits{0};
  int throttle_reversals{0}, helm_reversals{0};
  double elapsed_s{0};       ///< drill time (from the first gate)
  double time_over_s{0};     ///< beyond the par time
  double speed_rms_kn{0};    ///< RMS of the speed error beyond the tolerance, over the windows
  double speed_window_s{0};  ///< time spent inside speed windows
  std::vector<PenaltyLine> breakdown;
  double total_pct{100};
};

/// Something that happened in the run, for the event log.
struct DrillNews {
  enum class Kind { kStarted, kGatePassed, kGateMissed, kWrongWay, kSpeedFault, kCorridorExit, kEnded };
  Kind kind{Kind::kStarted};
  double t_s{0};             ///< sim time
  size_t gate{0};            ///< for the gate kinds
  double speed_kn{0};
};

/// Counts reversals of a control: a move of at least `band` one way after a
/// move of at least `band` the other way (hysteresis, so noise is not counted).
class ReversalCounter {
 public:
  explicit ReversalCounter(double band) : band_(band) {}
  /// Returns true when `v` completes a reversal.
  bool Add(double v);
  int count() const { return count_; }

 private:
  double band_;
  bool started_{false};
  int dir_{0};        ///< -1 falling, 0 unknown, +1 rising
  double extreme_{0}; ///< the value where the current move started or peaked
  int count_{0};
};

class DrillRun {
 public:
  /// A run of `drill` (copied) scored with `weights`, ready from sim time t_s.
  DrillRun(const Drill& drill, const Weights& weights, double t_s);

  /// One sample; appends what happened to *news. Samples must come in time order.
  void Sample(const BoatSample& s, std::vector<DrillNews>* news);
  /// A contact with a buoy (boat = false) or a boat or vessel (boat = true);
  /// counted while running.
  void Contact(bool boat);
  /// The boat was put somewhere else (a reset): the next sample starts a new
  /// track, so the jump crosses no gate.
  void Jump() { have_last_ = false; }
  /// Ends the run (instructor): the gates left are missed.
  void Stop(double t_s, std::vector<DrillNews>* news);

  RunStatus status() const { return status_; }
  bool over() const { return status_ >= RunStatus::kFinished; }
  const Drill& drill() const { return drill_; }
  const std::vector<GateResult>& gates() const { return gates_; }
  size_t next_gate() const { return next_; }
  double ready_since_s() const { return ready_s_; }
  /// The score so far (final once over()).
  Score score() const;

 private:
  void Pass(size_t gate, double t_s, double speed_kn, std::vector<DrillNews>* news);
  void End(RunStatus status, double t_s, std::vector<DrillNews>* news);

  Drill drill_;
  Weights w_;
  RunStatus status_{RunStatus::kReady};
  std::vector<GateResult> gates_;
  size_t next_{0};           ///< first gate not yet resolved
  double ready_s_{0}, start_s_{0}, end_s_{0};
  bool have_last_{false};
  BoatSample last_{};
  bool was_inside_{false};
  Score counts_;             ///< counters; score() adds the derived terms
  double speed_err2_s_{0};   ///< integral of the squared speed error beyond tolerance [kn^2 s]
  ReversalCounter throttle_rev_, helm_rev_;
};

/// Does the segment p0 -> p1 cross the segment a -> b? If so *u is where along p0 -> p1 (0..1).
bool SegmentsCross(const Point& p0, const Point& p1, const Point& a, const Point& b, double* u);
/// Is p inside the polygon (even-odd rule)?
bool InsidePolygon(const std::vector<Point>& poly, const Point& p);

const char* StatusName(RunStatus s);

}  // namespace cox::exercise

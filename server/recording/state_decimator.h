#pragma once
/// Which States of the live stream go into a recording: `rate_hz` per second
/// of SIM time, on a fixed grid (so 60 Hz live -> 30 Hz recorded is exactly
/// every other frame), with no State recorded while the sim time stands
/// still (paused) and every State kept when the stream is sparser than the
/// rate (fast-forward).

namespace cox::recording {

class StateDecimator {
 public:
  explicit StateDecimator(double rate_hz) : period_s_(rate_hz > 0 ? 1.0 / rate_hz : 0.0) {}

  /// True if the State at `sim_time_s` is to be recorded.
  bool Take(double sim_time_s) {
    if (started_ && !(sim_time_s >= due_s_ - 0.25 * period_s_)) return false;
    if (started_ && sim_time_s <= last_s_) return false;  // paused: the same instant again
    // Stay on the grid unless the stream fell a whole period behind it.
    due_s_ =
        started_ && due_s_ + period_s_ > sim_time_s ? due_s_ + period_s_ : sim_time_s + period_s_;
    last_s_ = sim_time_s;
    started_ = true;
    return true;
  }
  /// Forget the grid (a new recording starts with its first State).
  void Reset() { started_ = false; }

 private:
  double period_s_;
  double due_s_{0};
  double last_s_{0};
  bool started_{false};
};

}  // namespace cox::recording

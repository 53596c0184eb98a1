#include "exercise/scoring.h"

#include <algorithm>
#include <cmath>

namespace cox::exercise {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
/// Reversal bands: a throttle move of 10 % and a helm move of 10 degrees.
/// Why: smaller moves are the corrections any steady driver makes (the
/// autopilot's speed loop moves the throttle a few per cent); a reversal
/// beyond these is a change of mind the trainee feels in the boat.
constexpr double kThrottleBand = 0.10;
constexpr double kHelmBand_deg = 10.0;

}  // namespace

bool ReversalCounter::Add(double v) {
  if (!started_) {
    started_ = true;
    extreme_ = v;
    return false;
  }
  if (dir_ >= 0 && v > extreme_) {
    if (dir_ == 0 && v - extreme_ < band_) return false;
    dir_ = 1;
    extreme_ = v;
    return false;
  }
  if (dir_ <= 0 && v < extreme_) {
    if (dir_ == 0 && extreme_ - v < band_) return false;
    dir_ = -1;
    extreme_ = v;
    return false;
  }
  // Moving against the current direction: a reversal once it exceeds the band.
  if (dir_ == 1 && extreme_ - v >= band_) {
    dir_ = -1;
    extreme_ = v;
    ++count_;
    return true;
  }
  if (dir_ == -1 && v - extreme_ >= band_) {
    dir_ = 1;
    extreme_ = v;
    ++count_;
    return true;
  }
  return false;
}

bool SegmentsCross(const Point& p0, const Point& p1, const Point& a, const Point& b, double* u) {
  const double rx = p1.x_m - p0.x_m, ry = p1.y_m - p0.y_m;
  const double sx = b.x_m - a.x_m, sy = b.y_m - a.y_m;
  const double den = rx * sy - ry * sx;
  if (std::abs(den) < 1e-12) return false;  // parallel: sliding along is not crossing
  const double qx = a.x_m - p0.x_m, qy = a.y_m - p0.y_m;
  const double t = (qx * sy - qy * sx) / den;  // along the track
  const double s = (qx * ry - qy * rx) / den;  // along the gate
  // Half-open on the track [0, 1): a crossing exactly at a sample counts once.
  if (t < 0.0 || t >= 1.0 || s < 0.0 || s > 1.0) return false;
  if (u) *u = t;
  return true;
}

bool InsidePolygon(const std::vector<Point>& poly, const Point& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point& a = poly[i];
    const Point& b = poly[j];
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
        p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) {
      in = !in;
    }
  }
  return in;
}

const char* StatusName(RunStatus s) {
  switch (s) {
    case RunStatus::kReady: return "ready";
    case RunStatus::kRunning: return "running";
    case RunStatus::kFinished: return "finished";
    case RunStatus::kTimedOut: return "timed out";
    default: return "stopped";
  }
}

DrillRun::DrillRun(const Drill& drill, const Weights& weights, double t_s)
    : drill_(drill),
      w_(weights),
      gates_(drill.gates.size()),
      ready_s_(t_s),
      throttle_rev_(kThrottleBand),
      helm_rev_(kHelmBand_deg) {}

void DrillRun::Sample(const BoatSample& s, std::vector<DrillNews>* news) {
  if (over()) return;
  // Never started within the time limit (it counts from being made ready then).
  if (status_ == RunStatus::kReady && drill_.time_limit_s > 0 && s.t_s - ready_s_ > drill_.time_limit_s) {
    start_s_ = ready_s_;
    End(RunStatus::kTimedOut, ready_s_ + drill_.time_limit_s, news);
    return;
  }
  if (!have_last_) {
    have_last_ = true;
    last_ = s;
    was_inside_ = !drill_.inside.empty() && InsidePolygon(drill_.inside, {s.x_m, s.y_m});
    return;
  }
  const BoatSample prev = last_;
  last_ = s;
  const double dt = std::max(0.0, s.t_s - prev.t_s);
  const Point p0{prev.x_m, prev.y_m}, p1{s.x_m, s.y_m};
  const double mx = p1.x_m - p0.x_m, my = p1.y_m - p0.y_m;

  // Gates: the earliest unresolved gate crossed the right way is passed (any
  // before it are missed); the next gate crossed the wrong way is a fault.
  for (size_t i = next_; i < gates_.size() && !over(); ++i) {
    const Gate& g = drill_.gates[i];
    double u = 0;
    if (!SegmentsCross(p0, p1, g.a, g.b, &u)) continue;
    const double along = mx * std::sin(g.direction_deg * kDegToRad) + my * std::cos(g.direction_deg * kDegToRad);
    const double t_cross = prev.t_s + u * (s.t_s - prev.t_s);
    const double v_cross = prev.speed_kn + u * (s.speed_kn - prev.speed_kn);
    if (along > 0) {
      Pass(i, t_cross, v_cross, news);
      break;  // one gate per sample segment: the track is short at any sample rate used
    }
    if (i == next_) {
      ++gates_[i].wrong_way;
      ++counts_.wrong_way;
      news->push_back({DrillNews::Kind::kWrongWay, t_cross, i, v_cross});
    }
  }
  // Inside the corridor or not, known before the clock starts (an exit is a transition).
  const bool in = !drill_.inside.empty() && InsidePolygon(drill_.inside, p1);
  const bool left = was_inside_ && !in;
  was_inside_ = in;
  if (status_ != RunStatus::kRunning) return;

  // Time limit: the gates left are missed.
  if (drill_.time_limit_s > 0 && s.t_s - start_s_ > drill_.time_limit_s) {
    End(RunStatus::kTimedOut, start_s_ + drill_.time_limit_s, news);
    return;
  }
  // Speed windows: between passing `from` and resolving `to`.
  for (const SpeedWindow& w : drill_.windows) {
    if (gates_[w.from].status != GateStatus::kPassed || next_ > w.to) continue;
    const double e = std::max(0.0, std::abs(s.speed_kn - w.target_kn) - w.tolerance_kn);
    speed_err2_s_ += e * e * dt;
    counts_.speed_window_s += dt;
  }
  // Corridor: an exit each time the boat leaves the polygon.
  if (left) {
    ++counts_.corridor_exits;
    news->push_back({DrillNews::Kind::kCorridorExit, s.t_s, next_, s.speed_kn});
  }
  // Smoothness.
  throttle_rev_.Add(s.throttle);
  helm_rev_.Add(s.helm_deg);
}

void DrillRun::Pass(size_t gate, double t_s, double speed_kn, std::vector<DrillNews>* news) {
  if (status_ == RunStatus::kReady) {
    status_ = RunStatus::kRunning;
    start_s_ = t_s;
    news->push_back({DrillNews::Kind::kStarted, t_s, gate, speed_kn});
  }
  for (size_t k = next_; k < gate; ++k) {
    gates_[k].status = GateStatus::kMissed;
    news->push_back({DrillNews::Kind::kGateMissed, t_s, k, speed_kn});
  }
  GateResult& r = gates_[gate];
  r.status = GateStatus::kPassed;
  r.time_s = t_s - start_s_;
  r.speed_kn = speed_kn;
  const Gate& g = drill_.gates[gate];
  r.speed_fault = (g.min_speed_kn > 0 && speed_kn < g.min_speed_kn) ||
                  (g.max_speed_kn > 0 && speed_kn > g.max_speed_kn);
  news->push_back({DrillNews::Kind::kGatePassed, t_s, gate, speed_kn});
  if (r.speed_fault) news->push_back({DrillNews::Kind::kSpeedFault, t_s, gate, speed_kn});
  next_ = gate + 1;
  if (next_ == gates_.size()) End(RunStatus::kFinished, t_s, news);
}

void DrillRun::Contact(bool boat) {
  if (status_ != RunStatus::kRunning) return;
  ++(boat ? counts_.boat_contacts : counts_.buoy_contacts);
}

void DrillRun::Stop(double t_s, std::vector<DrillNews>* news) {
  if (over()) return;
  if (status_ == RunStatus::kReady) start_s_ = t_s;  // never started: no drill time
  End(RunStatus::kStopped, t_s, news);
}

void DrillRun::End(RunStatus status, double t_s, std::vector<DrillNews>* news) {
  for (size_t k = next_; k < gates_.size(); ++k) {
    gates_[k].status = GateStatus::kMissed;
    news->push_back({DrillNews::Kind::kGateMissed, t_s, k, last_.speed_kn});
  }
  next_ = gates_.size();
  status_ = status;
  end_s_ = t_s;
  news->push_back({DrillNews::Kind::kEnded, t_s, 0, last_.speed_kn});
}

Score DrillRun::score() const {
  Score s = counts_;
  for (const GateResult& g : gates_) {
    s.gates_passed += g.status == GateStatus::kPassed ? 1 : 0;
    s.gates_missed += g.status == GateStatus::kMissed ? 1 : 0;
    s.speed_faults += g.speed_fault ? 1 : 0;
  }
  s.throttle_reversals = throttle_rev_.count();
  s.helm_reversals = helm_rev_.count();
  if (status_ == RunStatus::kRunning) {
    s.elapsed_s = last_.t_s - start_s_;
  } else if (over()) {
    s.elapsed_s = end_s_ - start_s_;
  }
  s.time_over_s = drill_.par_time_s > 0 ? std::max(0.0, s.elapsed_s - drill_.par_time_s) : 0.0;
  s.speed_rms_kn = s.speed_window_s > 0 ? std::sqrt(speed_err2_s_ / s.speed_window_s) : 0.0;
  // 100 % - sum of weight x penalty (docs/exercise.md).
  auto line = [&](const char* what, double amount, double weight) {
    s.breakdown.push_back({what, amount, weight, amount * weight});
  };
  line("gates missed", s.gates_missed, w_.gate_missed);
  line("wrong way", s.wrong_way, w_.wrong_way);
  line("speed faults", s.speed_faults, w_.speed_fault);
  line("buoy contacts", s.buoy_contacts, w_.buoy_contact);
  line("boat contacts", s.boat_contacts, w_.boat_contact);
  line("corridor exits", s.corridor_exits, w_.corridor_exit);
  line("seconds over par", s.time_over_s, w_.time_over_s);
  line("speed RMS error [kn]", s.speed_rms_kn, w_.speed_rms_kn);
  line("reversals", s.throttle_reversals + s.helm_reversals, w_.reversal);
  double off = 0;
  for (const PenaltyLine& l : s.breakdown) off += l.points;
  s.total_pct = std::clamp(100.0 - off, 0.0, 100.0);
  return s;
}

}  // namespace cox::exercise

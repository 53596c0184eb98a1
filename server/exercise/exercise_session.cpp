#include "exercise/exercise_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cox::exercise {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kMpsToKn = 3600.0 / 1852.0;

std::string Format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

/// The outline's forward and starboard unit vectors (world east, north).
void Axes(const Outline& o, double* fx, double* fy, double* sx, double* sy) {
  const double h = o.heading_deg * kDegToRad;
  *fx = std::sin(h);
  *fy = std::cos(h);
  *sx = *fy;
  *sy = -*fx;
}

}  // namespace

double DistanceToOutline(const Outline& o, double x_m, double y_m) {
  double fx, fy, sx, sy;
  Axes(o, &fx, &fy, &sx, &sy);
  const double dx = x_m - o.cx_m, dy = y_m - o.cy_m;
  const double along = std::abs(dx * fx + dy * fy) - o.half_length_m;
  const double across = std::abs(dx * sx + dy * sy) - o.half_beam_m;
  return std::hypot(std::max(along, 0.0), std::max(across, 0.0));
}

bool OutlinesOverlap(const Outline& a, const Outline& b, double margin_m) {
  // Broad phase: bounding circles.
  const double ra = std::hypot(a.half_length_m, a.half_beam_m) + margin_m;
  const double rb = std::hypot(b.half_length_m, b.half_beam_m) + margin_m;
  const double dx = b.cx_m - a.cx_m, dy = b.cy_m - a.cy_m;
  if (dx * dx + dy * dy > (ra + rb) * (ra + rb)) return false;
  // Separating axes: the two axes of each rectangle.
  double ax[2][2], bx[2][2];
  Axes(a, &ax[0][0], &ax[0][1], &ax[1][0], &ax[1][1]);
  Axes(b, &bx[0][0], &bx[0][1], &bx[1][0], &bx[1][1]);
  const double ah[2] = {a.half_length_m + margin_m, a.half_beam_m + margin_m};
  const double bh[2] = {b.half_length_m + margin_m, b.half_beam_m + margin_m};
  auto separated = [&](const double* n) {
    const double d = std::abs(dx * n[0] + dy * n[1]);
    double pa = 0, pb = 0;
    for (int k = 0; k < 2; ++k) {
      pa += ah[k] * std::abs(ax[k][0] * n[0] + ax[k][1] * n[1]);
      pb += bh[k] * std::abs(bx[k][0] * n[0] + bx[k][1] * n[1]);
    }
    return d > pa + pb;
  };
  for (int k = 0; k < 2; ++k) {
    if (separated(ax[k]) || separated(bx[k])) return false;
  }
  return true;
}

void ExerciseSession::Load(std::optional<Exercise> exercise, const course::Course& course) {
  exercise_ = std::move(exercise);
  course_ = course;
  board_.clear();
  touches_.clear();
  ++revision_;
}

int ExerciseSession::ActiveEntry(uint32_t boat) const {
  for (size_t i = 0; i < board_.size(); ++i) {
    if (board_[i].boat == boat && !board_[i].run.over()) return static_cast<int>(i);
  }
  return -1;
}

std::string ExerciseSession::Start(const std::string& drill, const std::vector<BoatInput>& boats,
                                   double t_s, std::vector<ExerciseNews>* news) {
  if (!exercise_) return "the scenario has no exercise section (no drills)";
  const Drill* d = exercise_->Find(drill);
  if (!d) {
    std::string names;
    for (const Drill& x : exercise_->drills) names += (names.empty() ? "" : ", ") + x.name;
    return "no drill named '" + drill + "' (the scenario has: " + names + ")";
  }
  for (const BoatInput& b : boats) {
    std::vector<uint32_t> one{b.id};
    Stop(one, t_s, news);
    // The latest attempt replaces an earlier entry of the same boat and drill.
    uint32_t attempt = 1;
    auto it = std::find_if(board_.begin(), board_.end(),
                           [&](const BoardEntry& e) { return e.boat == b.id && e.run.drill().name == drill; });
    if (it != board_.end()) {
      attempt = it->attempt + 1;
      board_.erase(it);
    }
    board_.push_back({b.id, b.name, b.trainee, attempt, DrillRun(*d, exercise_->weights, t_s)});
    ExerciseNews n;
    n.boat = b.id;
    n.what = "drill ready";
    n.text = Format("%s: drill '%s' (attempt %u): %zu gates, the clock starts at the first", b.name.c_str(),
                    drill.c_str(), attempt, d->gates.size());
    n.t_s = t_s;
    n.entry = static_cast<int>(board_.size() - 1);
    news->push_back(std::move(n));
  }
  ++revision_;
  return "";
}

int ExerciseSession::Stop(const std::vector<uint32_t>& boats, double t_s,
                          std::vector<ExerciseNews>* news) {
  int stopped = 0;
  for (size_t i = 0; i < board_.size(); ++i) {
    BoardEntry& e = board_[i];
    if (e.run.over()) continue;
    if (!boats.empty() && std::find(boats.begin(), boats.end(), e.boat) == boats.end()) continue;
    scratch_.clear();
    e.run.Stop(t_s, &scratch_);
    RunNews(static_cast<int>(i), scratch_, news);
    ++stopped;
  }
  return stopped;
}

void ExerciseSession::BoatReset(uint32_t boat) {
  const int i = ActiveEntry(boat);
  if (i >= 0) board_[static_cast<size_t>(i)].run.Jump();
}

void ExerciseSession::BoatRemoved(uint32_t boat, double t_s, std::vector<ExerciseNews>* news) {
  Stop({boat}, t_s, news);
  touches_.erase(std::remove_if(touches_.begin(), touches_.end(),
                                [&](const Touch& t) { return t.boat == boat || (t.kind == 1 && t.other == boat); }),
                 touches_.end());
}

void ExerciseSession::Update(double t_s, const std::vector<BoatInput>& boats,
                             const std::vector<VesselInput>& vessels, std::vector<ExerciseNews>* news) {
  Touches(t_s, boats, vessels, news);
  for (const BoatInput& b : boats) {
    const int i = ActiveEntry(b.id);
    if (i < 0) continue;
    BoatSample s;
    s.t_s = t_s;
    s.x_m = b.outline.cx_m;
    s.y_m = b.outline.cy_m;
    s.speed_kn = b.speed_kn;
    s.throttle = b.throttle;
    s.helm_deg = b.helm_deg;
    // The trainee is whoever holds the helm before the clock starts (or first takes it after).
    BoardEntry& e = board_[static_cast<size_t>(i)];
    if (!b.trainee.empty() && (e.run.status() == RunStatus::kReady || e.trainee.empty())) e.trainee = b.trainee;
    scratch_.clear();
    e.run.Sample(s, &scratch_);
    RunNews(i, scratch_, news);
  }
}

void ExerciseSession::RunNews(int entry, const std::vector<DrillNews>& dn, std::vector<ExerciseNews>* news) {
  const BoardEntry& e = board_[static_cast<size_t>(entry)];
  const Drill& d = e.run.drill();
  for (const DrillNews& x : dn) {
    ExerciseNews n;
    n.boat = e.boat;
    n.t_s = x.t_s;
    n.entry = entry;
    const char* b = e.boat_name.c_str();
    const char* gate = x.gate < d.gates.size() ? d.gates[x.gate].name.c_str() : "";
    switch (x.kind) {
      case DrillNews::Kind::kStarted:
        n.what = "drill started";
        n.text = Format("%s: drill '%s' started at %s, %.1f kn", b, d.name.c_str(), gate, x.speed_kn);
        break;
      case DrillNews::Kind::kGatePassed:
        n.what = "gate passed";
        n.text = Format("%s: %s passed (%zu of %zu) at %.1f kn, %.1f s", b, gate, x.gate + 1, d.gates.size(),
                        x.speed_kn, e.run.gates()[x.gate].time_s);
        break;
      case DrillNews::Kind::kGateMissed:
        n.what = "gate missed";
        n.text = Format("%s: %s missed (%zu of %zu)", b, gate, x.gate + 1, d.gates.size());
        break;
      case DrillNews::Kind::kWrongWay:
        n.what = "wrong way";
        n.text = Format("%s: %s crossed the wrong way at %.1f kn", b, gate, x.speed_kn);
        break;
      case DrillNews::Kind::kSpeedFault: {
        const Gate& g = d.gates[x.gate];
        n.what = "gate speed";
        n.text = Format("%s: %s at %.1f kn, outside %.0f..%.0f kn", b, gate, x.speed_kn, g.min_speed_kn,
                        g.max_speed_kn > 0 ? g.max_speed_kn : 60.0);
        break;
      }
      case DrillNews::Kind::kCorridorExit:
        n.what = "corridor exit";
        n.text = Format("%s: left the corridor at %.1f kn", b, x.speed_kn);
        break;
      case DrillNews::Kind::kEnded: {
        const Score s = e.run.score();
        n.ended = e;
        n.what = "drill " + std::string(StatusName(e.run.status()));
        n.text = Format("%s: drill '%s' %s: %.1f %% (%d of %zu gates, %d missed, %d wrong way, "
                        "%d buoy and %d boat contacts, %.1f s)",
                        b, d.name.c_str(), StatusName(e.run.status()), s.total_pct, s.gates_passed,
                        d.gates.size(), s.gates_missed, s.wrong_way, s.buoy_contacts, s.boat_contacts,
                        s.elapsed_s);
        break;
      }
    }
    news->push_back(std::move(n));
  }
}

void ExerciseSession::Touched(const BoatInput& b, int kind, uint32_t other, const std::string& other_name,
                              double rel_mps, double t_s, std::vector<ExerciseNews>* news) {
  for (Touch& t : touches_) {
    if (t.boat == b.id && t.kind == kind && t.other == other) {
      t.seen = true;
      return;  // still in the same touch
    }
  }
  touches_.push_back({b.id, kind, other, true});
  static const char* const kWhat[] = {"buoy contact", "boat contact", "vessel contact"};
  ExerciseNews n;
  n.boat = b.id;
  n.what = kWhat[kind];
  n.other = other_name;
  n.relative_speed_mps = rel_mps;
  n.t_s = t_s;
  n.text = Format("%s touched %s%s at %.1f kn", b.name.c_str(), kind == 0 ? "buoy " : "", other_name.c_str(),
                  rel_mps * kMpsToKn);
  const int i = ActiveEntry(b.id);
  if (i >= 0) board_[static_cast<size_t>(i)].run.Contact(kind != 0);
  n.entry = i;
  news->push_back(std::move(n));
}

void ExerciseSession::Touches(double t_s, const std::vector<BoatInput>& boats,
                              const std::vector<VesselInput>& vessels, std::vector<ExerciseNews>* news) {
  for (Touch& t : touches_) t.seen = false;
  const double r = exercise_ ? exercise_->buoy_radius_m : 0.5;
  // A touch starts inside the radius and lasts until apart by kTouchRelease_m
  // more (so a hull rubbing along a buoy is one contact, not dozens).
  auto held = [&](uint32_t boat, int kind, uint32_t other) {
    for (Touch& t : touches_) {
      if (t.boat == boat && t.kind == kind && t.other == other) return &t;
    }
    return static_cast<Touch*>(nullptr);
  };
  for (const BoatInput& b : boats) {
    const double reach = std::hypot(b.outline.half_length_m, b.outline.half_beam_m) + r + kTouchRelease_m;
    for (size_t k = 0; k < course_.buoys.size(); ++k) {
      const course::Buoy& buoy = course_.buoys[k];
      // Broad phase: the hull's bounding circle.
      const double dx = buoy.x_m - b.outline.cx_m, dy = buoy.y_m - b.outline.cy_m;
      if (dx * dx + dy * dy > reach * reach) continue;
      const double d = DistanceToOutline(b.outline, buoy.x_m, buoy.y_m);
      Touch* t = held(b.id, 0, static_cast<uint32_t>(k));
      if (d < r || (t && d < r + kTouchRelease_m)) {
        Touched(b, 0, static_cast<uint32_t>(k), buoy.name, std::hypot(b.vx_mps, b.vy_mps), t_s, news);
      }
    }
    for (const BoatInput& o : boats) {
      if (o.id == b.id) continue;
      const bool was = held(b.id, 1, o.id) != nullptr;
      if (OutlinesOverlap(b.outline, o.outline, was ? kTouchRelease_m / 2 : 0.0)) {
        Touched(b, 1, o.id, o.name, std::hypot(b.vx_mps - o.vx_mps, b.vy_mps - o.vy_mps), t_s, news);
      }
    }
    for (const VesselInput& v : vessels) {
      const bool was = held(b.id, 2, v.id) != nullptr;
      if (OutlinesOverlap(b.outline, v.outline, was ? kTouchRelease_m / 2 : 0.0)) {
        Touched(b, 2, v.id, v.name, std::hypot(b.vx_mps - v.vx_mps, b.vy_mps - v.vy_mps), t_s, news);
      }
    }
  }
  touches_.erase(std::remove_if(touches_.begin(), touches_.end(), [](const Touch& t) { return !t.seen; }),
                 touches_.end());
}

}  // namespace cox::exercise

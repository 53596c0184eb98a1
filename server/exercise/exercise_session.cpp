#include "exercise/exercise_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cox::exercise {

namespace {

constexpr double kMpsToKn = 3600.0 / 1852.0;

template <class... Args>
std::string Format(const char* fmt, Args... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

/// The outline's forward and starboard unit vectors (world east, north).
}  // namespace

void ExerciseSession::Load(std::optional<Exercise> exercise, const course::Course& course) {
  exercise_ = std::move(exercise);
  course_ = course;
  board_.clear();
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
}

void ExerciseSession::Update(double t_s, const std::vector<BoatInput>& boats, std::vector<ExerciseNews>* news) {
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

void ExerciseSession::Contact(const ContactInput& c, std::vector<ExerciseNews>* news) {
  static const char* const kWhat[] = {"buoy contact", "boat contact", "vessel contact"};
  const int kind = std::clamp(c.kind, 0, 2);
  ExerciseNews n;
  n.boat = c.boat;
  n.what = kWhat[kind];
  n.other = c.other_name;
  n.relative_speed_mps = c.relative_speed_mps;
  n.impulse_ns = c.impulse_ns;
  n.peak_force_n = c.peak_force_n;
  n.t_s = c.t_s;
  n.text = Format("%s touched %s%s at %.1f kn (impulse %.0f N s)", c.boat_name.c_str(), kind == 0 ? "buoy " : "",
                  c.other_name.c_str(), c.relative_speed_mps * kMpsToKn, c.impulse_ns);
  const int i = ActiveEntry(c.boat);
  if (i >= 0) board_[static_cast<size_t>(i)].run.Contact(kind != 0);
  n.entry = i;
  news->push_back(std::move(n));
}

}  // namespace cox::exercise

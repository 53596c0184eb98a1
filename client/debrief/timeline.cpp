#include "debrief/timeline.h"

#include <algorithm>
#include <cmath>

namespace cox::debrief {
namespace {

double L(double a, double b, double f) { return a + (b - a) * f; }

// The two States around t and the fraction between them.
struct Bracket {
  size_t i{0}, j{0};
  double f{0};
};

Bracket Around(const std::vector<StateSample>& st, double t) {
  Bracket b;
  if (st.empty()) return b;
  const auto it = std::upper_bound(st.begin(), st.end(), t,
                                   [](double v, const StateSample& s) { return v < s.sim_time_s; });
  if (it == st.begin()) return b;  // before the first: the first
  b.i = static_cast<size_t>(it - st.begin()) - 1;
  b.j = std::min(b.i + 1, st.size() - 1);
  const double dt = st[b.j].sim_time_s - st[b.i].sim_time_s;
  b.f = dt > 0 ? std::clamp((t - st[b.i].sim_time_s) / dt, 0.0, 1.0) : 0.0;
  return b;
}

}  // namespace

double LerpHeadingDeg(double a, double b, double f) {
  const double d = std::remainder(b - a, 360.0);  // in [-180, 180]
  double h = std::fmod(a + d * f, 360.0);
  if (h < 0) h += 360.0;
  return h;
}

BoatSample Lerp(const BoatSample& a, const BoatSample& b, double f) {
  BoatSample o = f < 0.5 ? a : b;  // gear, platform presence: the nearer State
  o.position_m = a.position_m + (b.position_m - a.position_m) * f;
  o.orientation = a.orientation.slerp(f, b.orientation);
  o.heading_deg = LerpHeadingDeg(a.heading_deg, b.heading_deg, f);
  o.roll_deg = L(a.roll_deg, b.roll_deg, f);
  o.pitch_deg = L(a.pitch_deg, b.pitch_deg, f);
  o.speed_kn = L(a.speed_kn, b.speed_kn, f);
  o.rpm = L(a.rpm, b.rpm, f);
  o.throttle = L(a.throttle, b.throttle, f);
  o.helm_deg = L(a.helm_deg, b.helm_deg, f);
  if (a.has_platform && b.has_platform) {
    o.platform_x_m = L(a.platform_x_m, b.platform_x_m, f);
    o.platform_y_m = L(a.platform_y_m, b.platform_y_m, f);
    o.platform_z_m = L(a.platform_z_m, b.platform_z_m, f);
    o.platform_roll_deg = L(a.platform_roll_deg, b.platform_roll_deg, f);
    o.platform_pitch_deg = L(a.platform_pitch_deg, b.platform_pitch_deg, f);
    o.platform_yaw_deg = L(a.platform_yaw_deg, b.platform_yaw_deg, f);
  }
  return o;
}

size_t Timeline::IndexAt(double t_s) const { return Around(ex_.states, t_s).i; }

std::optional<BoatSample> Timeline::BoatAt(uint32_t id, double t_s) const {
  if (ex_.states.empty()) return std::nullopt;
  const Bracket br = Around(ex_.states, t_s);
  const BoatSample* a = ex_.states[br.i].Find(id);
  const BoatSample* b = ex_.states[br.j].Find(id);
  if (a && b) return Lerp(*a, *b, br.f);
  if (a) return *a;
  if (b) return *b;
  return std::nullopt;
}

void Timeline::WindAt(double t_s, double* speed_mps, double* from_deg) const {
  *speed_mps = 0;
  *from_deg = 0;
  if (ex_.states.empty()) return;
  const Bracket br = Around(ex_.states, t_s);
  const StateSample &a = ex_.states[br.i], &b = ex_.states[br.j];
  *speed_mps = L(a.wind_mps, b.wind_mps, br.f);
  *from_deg = LerpHeadingDeg(a.wind_from_deg, b.wind_from_deg, br.f);
}

channel::Scene Timeline::SceneAt(double t_s) {
  channel::Scene s;
  s.sim_time_s = t_s;
  s.buoys = ex_.buoys;
  if (ex_.states.empty()) return s;
  const Bracket br = Around(ex_.states, t_s);
  const StateSample &a = ex_.states[br.i], &b = ex_.states[br.j];
  if (!ex_.seas.empty()) s.sea = seas_.Get(ex_.seas[static_cast<size_t>(a.sea)]);
  for (const BoatSample& ba : a.boats) {
    const BoatSample* bb = b.Find(ba.id);
    const BoatSample p = bb ? Lerp(ba, *bb, br.f) : ba;
    s.boats.push_back({p.id, p.position_m, p.orientation, {}});  // the default hull (debrief: no boat types yet)
  }
  for (const channel::TrafficBox& ta : a.traffic) {
    channel::TrafficBox t = ta;
    for (const channel::TrafficBox& tb : b.traffic) {
      if (tb.id != ta.id) continue;
      t.x_m = L(ta.x_m, tb.x_m, br.f);
      t.y_m = L(ta.y_m, tb.y_m, br.f);
      t.heading_deg = LerpHeadingDeg(ta.heading_deg, tb.heading_deg, br.f);
    }
    s.traffic.push_back(t);
  }
  return s;
}

}  // namespace cox::debrief

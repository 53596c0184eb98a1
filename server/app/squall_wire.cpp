#include "app/squall_wire.h"

namespace cox::app {

void WindToWire(const physics::WindParams& w, wire::Wind* out) {
  out->set_speed_mps(w.speed_mps);
  out->set_from_deg(w.from_deg);
  out->set_gust_mps(w.gust_mps);
  out->set_gust_period_s(w.gust_period_s);
  out->set_seed(w.seed);
}

physics::WindParams WindFromWire(const wire::Wind& w) {
  physics::WindParams p;
  p.speed_mps = w.speed_mps();
  p.from_deg = w.from_deg();
  p.gust_mps = w.gust_mps();
  p.gust_period_s = w.gust_period_s();
  p.seed = w.seed();
  return p;
}

void SquallToWire(const physics::SquallFront& f, wire::SquallFront* out) {
  out->set_from_deg(f.from_deg);
  out->set_speed_mps(f.speed_mps);
  out->set_x_m(f.x_m);
  out->set_y_m(f.y_m);
  out->set_pass_s(f.pass_s);
  out->set_ramp_m(f.ramp_m);
  WindToWire(f.behind, out->mutable_wind());
}

physics::SquallFront SquallFromWire(const wire::SquallFront& f) {
  physics::SquallFront s;
  s.from_deg = f.from_deg();
  s.speed_mps = f.speed_mps();
  s.x_m = f.x_m();
  s.y_m = f.y_m();
  s.pass_s = f.pass_s();
  s.ramp_m = f.ramp_m();
  s.behind = WindFromWire(f.wind());
  return s;
}

}  // namespace cox::app
